// Distribution1D / Distribution2D (core/distribution.h): pmf and pdf against the tabulated
// function, sample/pdf consistency, zero cells, the all-zero fallback, and chi-square tests of
// the sampled histograms (fixed seeds).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "candela/core/distribution.h"
#include "candela/core/rng.h"

namespace candela {
namespace {

// Pearson's chi-square statistic of `counts` against probabilities `p` (n samples): bins with
// expected count under 5 are pooled into one, and a bin of probability 0 must stay empty.
// Returns the statistic and its degrees of freedom.
struct ChiSquare {
  double stat = 0.0;
  int dof = 0;
  // 5 standard deviations above the mean of the chi-square distribution (mean k, var 2k).
  double limit() const { return dof + 5.0 * std::sqrt(2.0 * dof); }
};
ChiSquare chi_square(const std::vector<long>& counts, const std::vector<double>& p, long n) {
  ChiSquare c;
  double pooled_expected = 0.0, pooled_observed = 0.0;
  int bins = 0;
  for (size_t i = 0; i < counts.size(); ++i) {
    if (p[i] == 0.0) {
      EXPECT_EQ(counts[i], 0) << "bin " << i << " has probability 0";
      continue;
    }
    const double expected = p[i] * static_cast<double>(n);
    if (expected < 5.0) {
      pooled_expected += expected;
      pooled_observed += static_cast<double>(counts[i]);
      continue;
    }
    c.stat += (counts[i] - expected) * (counts[i] - expected) / expected;
    ++bins;
  }
  if (pooled_expected > 0.0) {
    c.stat +=
        (pooled_observed - pooled_expected) * (pooled_observed - pooled_expected) / pooled_expected;
    ++bins;
  }
  c.dof = bins - 1;
  return c;
}

const std::vector<double> kF = {1.0, 0.0, 3.0, 0.0, 0.0, 2.0, 0.5, 1e-3, 0.0, 7.0};

TEST(Distribution1D, PmfIsTheNormalisedFunctionAndSumsToOne) {
  const Distribution1D d(kF);
  const double sum = std::accumulate(kF.begin(), kF.end(), 0.0);
  ASSERT_EQ(d.size(), kF.size());
  EXPECT_NEAR(d.integral(), sum / kF.size(), 1e-15);
  double total = 0.0;
  for (size_t i = 0; i < kF.size(); ++i) {
    EXPECT_NEAR(d.pmf(i), kF[i] / sum, 1e-15) << i;
    EXPECT_NEAR(d.pdf((i + 0.5) / kF.size()), kF[i] / d.integral(), 1e-13) << i;
    total += d.pmf(i);
  }
  EXPECT_NEAR(total, 1.0, 1e-15);
  EXPECT_EQ(d.pmf(kF.size()), 0.0);
  EXPECT_EQ(d.pdf(-0.1), 0.0);
  EXPECT_EQ(d.pdf(1.1), 0.0);
}

TEST(Distribution1D, ZeroCellsAreNeverSampledAndPdfsAgreeExactly) {
  const Distribution1D d(kF);
  const double sum = std::accumulate(kF.begin(), kF.end(), 0.0);
  std::vector<double> us;
  for (int i = 0; i < 100000; ++i) us.push_back(i / 100000.0);
  // The cdf's own breakpoints and their neighbours, and the ends of [0, 1).
  double running = 0.0;
  for (double f : kF) {
    running += f;
    const double c = running / sum;
    for (double u : {std::nextafter(c, 0.0), c, std::nextafter(c, 1.0)})
      if (u >= 0.0 && u < 1.0) us.push_back(u);
  }
  us.push_back(0.0);
  us.push_back(std::nextafter(1.0, 0.0));
  us.push_back(1.0);   // clamped below 1
  us.push_back(-0.5);  // clamped to 0
  for (double u : us) {
    double pdf = 0.0, pmf = 0.0, remapped = -1.0;
    size_t cell = 99;
    const double x = d.sample_continuous(u, &pdf, &cell);
    ASSERT_GE(x, 0.0);
    ASSERT_LT(x, 1.0);
    ASSERT_GT(kF[cell], 0.0) << "u = " << u;
    ASSERT_EQ(d.cell(x), cell) << "u = " << u;
    ASSERT_EQ(pdf, d.pdf(x)) << "u = " << u;
    const size_t k = d.sample_discrete(u, &pmf, &remapped);
    ASSERT_EQ(k, cell);
    ASSERT_EQ(pmf, d.pmf(k));
    ASSERT_GE(remapped, 0.0);
    ASSERT_LT(remapped, 1.0);
  }
}

TEST(Distribution1D, AllZeroIsUniform) {
  const std::vector<double> zeros(8, 0.0);
  const Distribution1D d(zeros);
  EXPECT_EQ(d.integral(), 0.0);
  for (size_t i = 0; i < 8; ++i) EXPECT_NEAR(d.pmf(i), 0.125, 1e-15);
  Pcg32 rng(3, 4);
  for (int i = 0; i < 1000; ++i) {
    const double u = rng.next_double();
    double pdf = 0.0;
    const double x = d.sample_continuous(u, &pdf);
    ASSERT_NEAR(x, u, 1e-15);
    ASSERT_NEAR(pdf, 1.0, 1e-15);
    ASSERT_EQ(pdf, d.pdf(x));
  }
  // Negative and non-finite entries count as 0.
  const std::vector<double> bad = {-1.0, std::nan(""), 0.0, 2.0};
  const Distribution1D b(bad);
  EXPECT_EQ(b.pmf(0), 0.0);
  EXPECT_EQ(b.pmf(1), 0.0);
  EXPECT_EQ(b.pmf(3), 1.0);
  const Distribution1D empty;
  double pdf = 1.0;
  EXPECT_EQ(empty.sample_continuous(0.5, &pdf), 0.0);
  EXPECT_EQ(pdf, 0.0);
}

TEST(Distribution1D, HistogramsMatchPmfAndPdf) {
  const Distribution1D d(kF);
  const long n = 200000;
  const size_t cells = kF.size(), sub = 4;  // 4 sub-bins per cell test uniformity within cells
  std::vector<long> discrete(cells, 0), fine(cells * sub, 0), remap(10, 0);
  Pcg32 rng(7, 11);
  for (long i = 0; i < n; ++i) {
    const double u = rng.next_double();
    double remapped = 0.0;
    ++discrete[d.sample_discrete(u, nullptr, &remapped)];
    ++remap[static_cast<size_t>(remapped * 10)];
    ++fine[static_cast<size_t>(d.sample_continuous(rng.next_double(), nullptr) * cells * sub)];
  }
  std::vector<double> p(cells), pf(cells * sub), pr(10, 0.1);
  for (size_t i = 0; i < cells; ++i) p[i] = d.pmf(i);
  for (size_t i = 0; i < cells * sub; ++i) pf[i] = d.pdf((i + 0.5) / (cells * sub)) / (cells * sub);
  const ChiSquare c1 = chi_square(discrete, p, n), c2 = chi_square(fine, pf, n),
                  c3 = chi_square(remap, pr, n);
  EXPECT_LT(c1.stat, c1.limit()) << "discrete, dof " << c1.dof;
  EXPECT_LT(c2.stat, c2.limit()) << "continuous, dof " << c2.dof;
  EXPECT_LT(c3.stat, c3.limit()) << "remapped u, dof " << c3.dof;
  std::printf(
      "[ chi2     ] discrete %.2f (dof %d), continuous %.2f (dof %d), remap %.2f (dof %d)\n",
      c1.stat, c1.dof, c2.stat, c2.dof, c3.stat, c3.dof);
}

// A 7 x 5 function with a zero row, zero cells and a wide dynamic range.
std::vector<double> grid_function(int nu, int nv) {
  std::vector<double> f(static_cast<size_t>(nu) * nv);
  Pcg32 rng(5, 6);
  for (int v = 0; v < nv; ++v)
    for (int u = 0; u < nu; ++u) {
      const double r = rng.next_double();
      f[v * nu + u] = v == 2 || r < 0.25 ? 0.0 : std::exp(6.0 * r);
    }
  return f;
}

TEST(Distribution2D, PdfIntegratesToOneAndMatchesTheFunction) {
  const int nu = 7, nv = 5;
  const std::vector<double> f = grid_function(nu, nv);
  const Distribution2D d(f, nu, nv);
  EXPECT_EQ(d.nu(), nu);
  EXPECT_EQ(d.nv(), nv);
  const double mean = std::accumulate(f.begin(), f.end(), 0.0) / f.size();
  double integral = 0.0;
  for (int v = 0; v < nv; ++v)
    for (int u = 0; u < nu; ++u) {
      const double pdf = d.pdf(Vec2((u + 0.5) / nu, (v + 0.5) / nv));
      EXPECT_NEAR(pdf, f[v * nu + u] / mean, 1e-12 * (1.0 + pdf));
      integral += pdf / (nu * nv);
    }
  EXPECT_NEAR(integral, 1.0, 1e-13);
}

TEST(Distribution2D, SamplesFollowThePdfAndAvoidZeros) {
  const int nu = 7, nv = 5;
  const std::vector<double> f = grid_function(nu, nv);
  const Distribution2D d(f, nu, nv);
  const long n = 200000;
  std::vector<long> counts(f.size(), 0);
  Pcg32 rng(9, 10);
  for (long i = 0; i < n; ++i) {
    double pdf = 0.0;
    const Vec2 uv = d.sample_continuous(Vec2(rng.next_double(), rng.next_double()), &pdf);
    ASSERT_GE(uv.x, 0.0);
    ASSERT_LT(uv.x, 1.0);
    ASSERT_GE(uv.y, 0.0);
    ASSERT_LT(uv.y, 1.0);
    const int cu = static_cast<int>(uv.x * nu), cv = static_cast<int>(uv.y * nv);
    ASSERT_GT(f[cv * nu + cu], 0.0);
    ASSERT_EQ(pdf, d.pdf(uv));
    ++counts[cv * nu + cu];
  }
  std::vector<double> p(f.size());
  for (size_t i = 0; i < f.size(); ++i)
    p[i] = d.pdf(Vec2((i % nu + 0.5) / nu, (i / nu + 0.5) / nv)) / (nu * nv);
  const ChiSquare c = chi_square(counts, p, n);
  EXPECT_LT(c.stat, c.limit()) << "dof " << c.dof;
  std::printf("[ chi2     ] 2-D %.2f (dof %d, limit %.1f)\n", c.stat, c.dof, c.limit());
}

TEST(Distribution2D, AllZeroIsUniformAndSizesAreChecked) {
  const std::vector<double> zeros(12, 0.0);
  const Distribution2D d(zeros, 4, 3);
  Pcg32 rng(1, 2);
  for (int i = 0; i < 1000; ++i) {
    double pdf = 0.0;
    const Vec2 u(rng.next_double(), rng.next_double());
    const Vec2 uv = d.sample_continuous(u, &pdf);
    ASSERT_NEAR(uv.x, u.x, 1e-15);
    ASSERT_NEAR(uv.y, u.y, 1e-15);
    ASSERT_NEAR(pdf, 1.0, 1e-15);
  }
  EXPECT_THROW(Distribution2D(zeros, 5, 3), std::invalid_argument);
  EXPECT_THROW(Distribution2D(zeros, 0, 12), std::invalid_argument);
}

}  // namespace
}  // namespace candela
