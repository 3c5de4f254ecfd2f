// Participating media (src/candela/media/): the Henyey-Greenstein phase function (pdf values,
// normalisation, chi-square of sampling, mean cosine), Beer-Lambert transmittance, ratio tracking
// through a grid against numerical integration of its density, and free-flight sampling's
// expected weights (../shared/verify/FORMULAS.md section 7). Monte Carlo bounds: 5 standard
// errors estimated from the samples.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "candela/core/rng.h"
#include "candela/media/medium.h"
#include "candela/media/phase.h"

namespace candela {
namespace {

// Mean and standard error of per-channel samples.
struct Stats {
  Color sum{0.0}, sum2{0.0};
  int n = 0;
  void add(const Color& x) {
    sum += x;
    sum2 += x * x;
    ++n;
  }
  Color mean() const { return sum / double(n); }
  Color se() const {
    const Color m = mean();
    return glm::sqrt(glm::max(sum2 / double(n) - m * m, Color(0.0)) / double(n - 1));
  }
};

TEST(MediumPhase, HenyeyGreensteinTable) {
  // FORMULAS.md section 7: p(1), p(0), p(-1) per g (cos of the scattering angle).
  const struct {
    double g, p1, p0, pm1;
  } rows[] = {
      {0.0, 0.0795775, 0.0795775, 0.0795775},
      {0.5, 0.477465, 0.0427058, 0.0176839},
      {0.9, 15.1197, 0.00620906, 0.00220436},
      {-0.3, 0.0329611, 0.0636344, 0.211124},
  };
  for (const auto& r : rows) {
    EXPECT_NEAR(henyey_greenstein(1.0, r.g) / r.p1, 1.0, 1e-5) << r.g;
    EXPECT_NEAR(henyey_greenstein(0.0, r.g) / r.p0, 1.0, 1e-5) << r.g;
    EXPECT_NEAR(henyey_greenstein(-1.0, r.g) / r.pm1, 1.0, 1e-5) << r.g;
    // The BSDF-style convention: wo points back along the incoming ray, so wi = -wo is forward.
    const HGPhase hg{r.g};
    const Vec3 wo(0.0, 0.0, -1.0);
    EXPECT_NEAR(hg.eval(wo, -wo) / r.p1, 1.0, 1e-5);
    EXPECT_NEAR(hg.eval(wo, wo) / r.pm1, 1.0, 1e-5);
  }
}

TEST(MediumPhase, NormalisedAndMeanCosine) {
  for (double g : {0.0, 0.5, 0.9, -0.3}) {
    // 2 pi int_{-1}^{1} p(mu) dmu = 1 and 2 pi int mu p dmu = g (midpoint rule, 2e5 nodes).
    const int n = 200000;
    double norm = 0.0, mean = 0.0;
    for (int i = 0; i < n; ++i) {
      const double mu = -1.0 + (i + 0.5) * 2.0 / n;
      const double w = 2.0 * kPi * henyey_greenstein(mu, g) * 2.0 / n;
      norm += w;
      mean += mu * w;
    }
    EXPECT_NEAR(norm, 1.0, 1e-6) << g;
    EXPECT_NEAR(mean, g, 1e-6) << g;
  }
}

// Chi-square of sample() against the pdf over 10 x 8 bins of (cos theta, phi) about the forward
// direction, and the sample mean of cos theta against g (5 SE).
TEST(MediumPhase, SamplingChiSquareAndMeanCosine) {
  const Vec3 wo = glm::normalize(Vec3(0.3, -0.5, 0.8));
  const Vec3 forward = -wo;
  Vec3 s, t;
  orthonormal_basis(forward, s, t);
  for (double g : {0.0, 0.5, 0.9, -0.3}) {
    const HGPhase hg{g};
    const int nc = 10, np = 8, n = 200000;
    std::vector<double> counts(nc * np, 0.0);
    // Bins equal in cos theta would be nearly empty backwards for g = 0.9: use the CDF's
    // inverse at equal probabilities as edges (the exact CDF of p, FORMULAS.md's p integrated).
    const auto cdf = [&](double mu) {
      if (std::abs(g) < 1e-3) return (mu + 1.0) / 2.0;
      return (1.0 - g * g) / (2.0 * g) *
             (1.0 / std::sqrt(1.0 + g * g - 2.0 * g * mu) - 1.0 / (1.0 + g));
    };
    std::vector<double> edges(nc + 1);
    edges[0] = -1.0;
    edges[nc] = 1.0;
    for (int k = 1; k < nc; ++k) {  // bisection on the CDF
      double lo = -1.0, hi = 1.0;
      for (int it = 0; it < 100; ++it)
        ((cdf(0.5 * (lo + hi)) < double(k) / nc) ? lo : hi) = 0.5 * (lo + hi);
      edges[k] = 0.5 * (lo + hi);
    }
    Pcg32 rng(7, 11);
    Stats cosines;
    for (int i = 0; i < n; ++i) {
      const PhaseSample ps = hg.sample(wo, rng.next_2d());
      ASSERT_NEAR(glm::length(ps.wi), 1.0, 1e-9);
      ASSERT_NEAR(ps.pdf, hg.pdf(wo, ps.wi), 1e-9 * ps.pdf);
      const double mu = glm::dot(ps.wi, forward);
      double phi = std::atan2(glm::dot(ps.wi, t), glm::dot(ps.wi, s));
      if (phi < 0.0) phi += 2.0 * kPi;
      int c = 0;
      while (c < nc - 1 && mu > edges[c + 1]) ++c;
      const int p = std::min(np - 1, int(phi / (2.0 * kPi) * np));
      counts[c * np + p] += 1.0;
      cosines.add(Color(mu));
    }
    double chi2 = 0.0;
    for (int c = 0; c < nc; ++c) {
      // Expected from numerical integration of the pdf over the bin (not from the CDF above).
      double prob = 0.0;
      const int m = 2000;
      for (int i = 0; i < m; ++i) {
        const double mu = edges[c] + (i + 0.5) * (edges[c + 1] - edges[c]) / m;
        prob += 2.0 * kPi * henyey_greenstein(mu, g) * (edges[c + 1] - edges[c]) / m;
      }
      for (int p = 0; p < np; ++p) {
        const double e = n * prob / np;
        chi2 += (counts[c * np + p] - e) * (counts[c * np + p] - e) / e;
      }
    }
    // 79 degrees of freedom: mean 79, sd 12.6; 150 is beyond p = 1e-6.
    EXPECT_LT(chi2, 150.0) << "g = " << g;
    EXPECT_NEAR(cosines.mean().x, g, 5.0 * cosines.se().x + 1e-12) << "g = " << g;
  }
}

Medium homogeneous(const Color& sigma_a, const Color& sigma_s, double g = 0.0) {
  Medium m;
  m.sigma_a = sigma_a;
  m.sigma_s = sigma_s;
  m.g = g;
  return m;
}

TEST(MediumTransmittance, BeerLambertHomogeneous) {
  // FORMULAS.md section 7: (sigma_t, d) -> T.
  const struct {
    double sigma_t, d, T;
  } rows[] = {{2, 0.5, 0.367879}, {1, 1, 0.367879}, {0.1, 10, 0.367879}, {1, 3, 0.0497871}};
  Pcg32 rng(1, 2);
  for (const auto& r : rows) {
    const Medium m = homogeneous(Color(0.25 * r.sigma_t), Color(0.75 * r.sigma_t));
    const PreparedMedium pm(m);
    const Ray ray{Vec3(1, 2, 3), glm::normalize(Vec3(1, -1, 2)), 0.0, kInfinity};
    const Color T = pm.transmittance(ray, r.d, rng);
    EXPECT_NEAR(T.x, r.T, 1e-6);
    EXPECT_EQ(T.x, T.y);
    EXPECT_EQ(T.x, T.z);
  }
  // Chromatic, and a channel that does not interact passes everything, even to infinity.
  const Medium ink_medium = homogeneous(Color(0.5, 1.0, 0.0), Color(0.0));
  const PreparedMedium ink(ink_medium);  // keeps a pointer to the medium
  const Ray ray{Vec3(0.0), Vec3(0, 0, 1), 0.0, kInfinity};
  const Color T = ink.transmittance(ray, 2.0, rng);
  EXPECT_NEAR(T.x, std::exp(-1.0), 1e-12);
  EXPECT_NEAR(T.y, std::exp(-2.0), 1e-12);
  EXPECT_EQ(T.z, 1.0);
  EXPECT_EQ(ink.transmittance(ray, kInfinity, rng), Color(0.0, 0.0, 1.0));
  const Medium vacuum = homogeneous(Color(0.0), Color(0.0));
  EXPECT_TRUE(PreparedMedium(vacuum).is_vacuum());
}

// Free-flight sampling: E[weight; no event] = T(t_max) and the scattering events' weighted
// density integrates to int_0^t_max sigma_s T dt (here: homogeneous, chromatic).
TEST(MediumFreeFlight, HomogeneousExpectations) {
  const Color sa(0.2, 0.5, 0.1), ss(0.8, 0.3, 1.5);
  const Medium m = homogeneous(sa, ss);
  const PreparedMedium pm(m);
  const double d = 1.3;
  const Ray ray{Vec3(0.0), Vec3(0, 1, 0), 0.0, kInfinity};
  Pcg32 rng(3, 4);
  Stats pass, scatter;
  for (int i = 0; i < 200000; ++i) {
    const FreeFlight f = pm.sample_free_flight(ray, d, rng);
    pass.add(f.scattered ? Color(0.0) : f.weight);
    scatter.add(f.scattered ? f.weight : Color(0.0));
  }
  const Color st = sa + ss;
  const Color T = glm::exp(-st * d);
  const Color S = ss / st * (Color(1.0) - T);  // int_0^d sigma_s e^{-sigma_t t} dt
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(pass.mean()[c], T[c], 5.0 * pass.se()[c]) << c;
    EXPECT_NEAR(scatter.mean()[c], S[c], 5.0 * scatter.se()[c]) << c;
  }
}

// A grid medium: ratio tracking's mean against exp(-sigma_t int density) by quadrature, and
// delta tracking's passing weight likewise.
TEST(MediumTransmittance, GridRatioTrackingMatchesQuadrature) {
  Medium m;
  m.type = Medium::Type::kGrid;
  m.sigma_a = Color(0.3, 0.6, 0.1);
  m.sigma_s = Color(0.9, 0.4, 1.6);
  DensityGrid& g = m.density;
  g.nx = 4, g.ny = 3, g.nz = 5;
  g.lo = Vec3(-1.0, -0.5, 0.0);
  g.hi = Vec3(1.0, 1.0, 2.0);
  for (int i = 0; i < g.nx * g.ny * g.nz; ++i)
    g.values.push_back(float(0.2 + 1.7 * ((i * 7) % 11) / 10.0));
  m.to_world = Mat4(1.0);
  m.to_world[3] = Vec4(0.5, 0.0, -1.0, 1.0);  // translate
  const PreparedMedium pm(m);
  const Vec3 o(-1.0, -0.7, -1.5);
  const Vec3 dir = glm::normalize(Vec3(1.5, 1.2, 2.3));
  const double t_max = 3.5;
  const Ray ray{o, dir, 0.0, kInfinity};
  // Quadrature of the density along the ray (medium space = world - translation).
  const int n = 200000;
  double tau = 0.0;
  for (int i = 0; i < n; ++i) {
    const Vec3 p = o + (i + 0.5) * t_max / n * dir - Vec3(0.5, 0.0, -1.0);
    tau += g.lookup(p) * t_max / n;
  }
  ASSERT_GT(tau, 0.5);  // the ray crosses a good part of the grid
  const Color T = glm::exp(-(m.sigma_a + m.sigma_s) * tau);
  Pcg32 rng(5, 6);
  Stats ratio, pass;
  for (int i = 0; i < 100000; ++i) {
    ratio.add(pm.transmittance(ray, t_max, rng));
    const FreeFlight f = pm.sample_free_flight(ray, t_max, rng);
    pass.add(f.scattered ? Color(0.0) : f.weight);
  }
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(ratio.mean()[c], T[c], 5.0 * ratio.se()[c]) << c;
    EXPECT_NEAR(pass.mean()[c], T[c], 5.0 * pass.se()[c]) << c;
  }
  EXPECT_NEAR(pm.at(Vec3(0.5, 0.25, 0.0)).sigma_s.x, m.sigma_s.x * g.lookup(Vec3(0.0, 0.25, 1.0)),
              1e-12);
}

}  // namespace
}  // namespace candela
