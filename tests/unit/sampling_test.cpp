#include <gtest/gtest.h>

#include <set>
#include <vector>

#include "candela/core/rng.h"
#include "candela/core/sampling.h"

namespace candela {
namespace {

TEST(Pcg32, ReferenceSequence) {
  // pcg32 reference output of pcg32-demo (O'Neill): seed 42, sequence 54.
  Pcg32 rng(54u, 42u);
  const uint32_t expected[] = {0xa15c02b7, 0x7b47f409, 0xba1d3330,
                               0x83d2f293, 0xbfa4784b, 0xcbed606e};
  for (uint32_t e : expected) EXPECT_EQ(rng.next_u32(), e);
}

TEST(Pcg32, UnitDoublesInRange) {
  Pcg32 rng(1, 2);
  double sum = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = rng.next_double();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  // Mean of U(0,1) is 1/2 with standard error 1/sqrt(12 n); 5 standard errors.
  EXPECT_NEAR(sum / n, 0.5, 5.0 / std::sqrt(12.0 * n));
}

TEST(Cmj, EveryOneDimensionalStratumHoldsOneSample) {
  for (uint32_t n : {1u, 2u, 5u, 12u, 16u, 64u, 100u}) {
    for (uint32_t pattern : {0u, 7u, 12345u}) {
      std::set<uint32_t> ys, xs;
      for (uint32_t s = 0; s < n; ++s) {
        const Vec2 u = cmj_sample(s, n, pattern);
        ASSERT_GE(u.x, 0.0);
        ASSERT_LT(u.x, 1.0);
        ASSERT_GE(u.y, 0.0);
        ASSERT_LT(u.y, 1.0);
        ys.insert(static_cast<uint32_t>(u.y * n));
        xs.insert(static_cast<uint32_t>(u.x * n));
      }
      EXPECT_EQ(ys.size(), n);
      const auto m = static_cast<uint32_t>(std::sqrt(static_cast<double>(n)));
      if (m * ((n + m - 1) / m) == n) {  // an m x n grid fills every x stratum
        EXPECT_EQ(xs.size(), n);
      }
    }
  }
}

TEST(Cmj, PermutationIsABijection) {
  for (uint32_t len : {1u, 3u, 10u, 33u, 256u}) {
    std::set<uint32_t> seen;
    for (uint32_t i = 0; i < len; ++i) seen.insert(permute_index(i, len, 0xdeadbeef));
    EXPECT_EQ(seen.size(), len);
    EXPECT_LT(*seen.rbegin(), len);
  }
}

TEST(Warps, CosineHemisphereIsOnUnitHemisphere) {
  Pcg32 rng(3, 3);
  double mean_z = 0.0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const Vec3 w = sample_cosine_hemisphere(Vec2(rng.next_double(), rng.next_double()));
    ASSERT_NEAR(glm::length(w), 1.0, 1e-12);
    ASSERT_GE(w.z, 0.0);
    mean_z += w.z;
  }
  // E[cos] under pdf cos/pi is 2/3; Var = 1/2 - 4/9 = 1/18; 5 standard errors.
  EXPECT_NEAR(mean_z / n, 2.0 / 3.0, 5.0 * std::sqrt(1.0 / 18.0 / n));
}

}  // namespace
}  // namespace candela

namespace candela {
namespace {

// Every prefix of 2^k points of an Owen-scrambled (0,2)-sequence puts exactly one point in
// each elementary interval [i/2^a, (i+1)/2^a) x [j/2^b, (j+1)/2^b) with a + b = k (the (0,m,2)-net
// property, Niederreiter 1992), and scrambling keeps it (Owen 1995).
TEST(SobolOwen, EveryPowerOfTwoPrefixIsA02Net) {
  for (uint32_t seed : {0u, 1u, 0xdeadbeefu}) {
    for (int k = 0; k <= 8; ++k) {
      const uint32_t n = 1u << k;
      for (int a = 0; a <= k; ++a) {
        const int b = k - a;
        std::vector<int> count(n, 0);
        for (uint32_t i = 0; i < n; ++i) {
          const Vec2 p = sobol_owen_2d(i, seed);
          ASSERT_GE(p.x, 0.0);
          ASSERT_LT(p.x, 1.0);
          ASSERT_GE(p.y, 0.0);
          ASSERT_LT(p.y, 1.0);
          const auto cx = static_cast<uint32_t>(p.x * (1u << a));
          const auto cy = static_cast<uint32_t>(p.y * (1u << b));
          ++count[(cy << a) | cx];
        }
        for (uint32_t c = 0; c < n; ++c)
          ASSERT_EQ(count[c], 1) << "seed " << seed << " k " << k << " a " << a << " cell " << c;
      }
    }
  }
}

TEST(SobolOwen, DifferentSeedsGiveDifferentPoints) {
  int same = 0;
  for (uint32_t i = 0; i < 256; ++i) same += sobol_owen_2d(i, 1) == sobol_owen_2d(i, 2) ? 1 : 0;
  EXPECT_EQ(same, 0);
  // The mean of many points is 1/2 in each dimension (uniformity).
  Vec2 sum(0.0);
  for (uint32_t i = 0; i < 4096; ++i) sum += sobol_owen_2d(i, 12345);
  EXPECT_NEAR(sum.x / 4096, 0.5, 1e-3);
  EXPECT_NEAR(sum.y / 4096, 0.5, 1e-3);
}

}  // namespace
}  // namespace candela

namespace candela {
namespace {

// The concentric map with its polynomial sine and cosine equals Shirley & Chiu's formula
// evaluated with libm's std::cos / std::sin to 1e-14.
TEST(Warps, ConcentricDiskMatchesTheLibmFormula) {
  Pcg32 rng(3, 9);
  for (int i = 0; i < 100000; ++i) {
    const Vec2 u(rng.next_double(), rng.next_double());
    const Vec2 o = 2.0 * u - Vec2(1.0);
    double r, theta;
    if (std::abs(o.x) > std::abs(o.y)) {
      r = o.x;
      theta = (kPi / 4.0) * (o.y / o.x);
    } else {
      r = o.y;
      theta = kPi / 2.0 - (kPi / 4.0) * (o.x / o.y);
    }
    const Vec2 expected = r * Vec2(std::cos(theta), std::sin(theta));
    const Vec2 got = sample_disk_concentric(u);
    ASSERT_NEAR(got.x, expected.x, 1e-14) << u.x << " " << u.y;
    ASSERT_NEAR(got.y, expected.y, 1e-14) << u.x << " " << u.y;
  }
}

}  // namespace
}  // namespace candela
