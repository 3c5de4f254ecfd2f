// Goodness of fit of Bsdf::sample() against Bsdf::pdf() by Pearson's chi-square test, the method
// of pbrt-v4 (src/pbrt/bsdfs_test.cpp, after Mitsuba's chi2test; Jakob's "hypothesis" code):
// the sphere is cut into 10 x 20 (theta, phi) cells of the shading frame, the pdf is integrated
// over each cell by nested adaptive Simpson quadrature, sample() fills the same cells, cells with
// an expected count < 5 are pooled, and the null hypothesis "sample() draws from pdf()" is
// rejected at significance 0.01 with the Sidak correction over all the tests of this file.
// Samples that sample() loses (below the horizon) form one more cell, expected N (1 - int pdf),
// so the test also checks that pdf() integrates to the probability of not losing the sample.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "candela/core/rng.h"
#include "candela/materials/bsdf.h"

namespace candela {
namespace {

// ---------------------------------------------------------------------------------------------
// Statistics: the regularised upper incomplete gamma function Q(a, x) = Gamma(a, x) / Gamma(a)
// (Numerical Recipes 3rd ed., section 6.2: series for x < a + 1, Lentz's continued fraction
// otherwise). The chi-square survival function is Q(dof / 2, chi2 / 2).
double gamma_q(double a, double x) {
  if (x <= 0.0) return 1.0;
  const double log_prefactor = a * std::log(x) - x - std::lgamma(a);
  if (x < a + 1.0) {  // P(a, x) = e^-x x^a / Gamma(a + 1) sum_n x^n / ((a+1)...(a+n))
    double term = 1.0 / a, sum = term;
    for (int n = 1; n < 10000; ++n) {
      term *= x / (a + n);
      sum += term;
      if (std::abs(term) < std::abs(sum) * 1e-16) break;
    }
    return 1.0 - sum * std::exp(log_prefactor);
  }
  // Q(a, x) = e^-x x^a / Gamma(a) * 1/(x+1-a- 1(1-a)/(x+3-a- 2(2-a)/(x+5-a- ...))) (Lentz).
  const double tiny = 1e-300;
  double b = x + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
  for (int i = 1; i < 10000; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::abs(del - 1.0) < 1e-16) break;
  }
  return std::exp(log_prefactor) * h;
}

double chi2_survival(double chi2, int dof) {
  return gamma_q(0.5 * dof, 0.5 * chi2);
}

TEST(Chi2Machinery, IncompleteGammaMatchesClosedForms) {
  // Q(1, x) = e^-x; Q(1/2, x) = erfc(sqrt x); Q(k, x) = e^-x sum_{j<k} x^j / j! (integer k).
  for (double x : {0.01, 0.5, 1.0, 2.0, 7.5, 30.0, 200.0}) {
    EXPECT_NEAR(gamma_q(1.0, x), std::exp(-x), 1e-14 * std::max(1.0, std::exp(-x))) << x;
    EXPECT_NEAR(gamma_q(0.5, x), std::erfc(std::sqrt(x)), 1e-13) << x;
    for (int k : {2, 5, 40, 99}) {
      double sum = 0.0, term = 1.0;
      for (int j = 0; j < k; ++j) {
        sum += term;
        term *= x / (j + 1);
      }
      const double expected = std::exp(-x) * sum;
      EXPECT_NEAR(gamma_q(k, x), expected, 1e-12 + 1e-10 * expected) << k << " " << x;
    }
  }
  // chi^2 with 2 degrees of freedom: survival e^(-x/2).
  EXPECT_NEAR(chi2_survival(9.21034, 2), 0.01, 1e-6);
}

// ---------------------------------------------------------------------------------------------
// Quadrature: adaptive Simpson with the stopping rule of Lyness (1969) and a Richardson step,
// as in pbrt-v4 bsdfs_test.cpp; `min_depth` levels are always refined so that a narrow lobe
// cannot hide between the first nodes.
template <class F>
double simpson_step(const F& f, double a, double b, double fa, double fm, double fb, double whole,
                    double eps, int depth, int min_depth) {
  const double m = 0.5 * (a + b), lm = 0.5 * (a + m), rm = 0.5 * (m + b);
  const double flm = f(lm), frm = f(rm);
  const double left = (m - a) / 6.0 * (fa + 4.0 * flm + fm);
  const double right = (b - m) / 6.0 * (fm + 4.0 * frm + fb);
  const double delta = left + right - whole;
  if (min_depth <= 0 && (depth <= 0 || std::abs(delta) <= 15.0 * eps))
    return left + right + delta / 15.0;
  return simpson_step(f, a, m, fa, flm, fm, left, 0.5 * eps, depth - 1, min_depth - 1) +
         simpson_step(f, m, b, fm, frm, fb, right, 0.5 * eps, depth - 1, min_depth - 1);
}

template <class F>
double adaptive_simpson(const F& f, double a, double b, double eps) {
  const double fa = f(a), fm = f(0.5 * (a + b)), fb = f(b);
  const double whole = (b - a) / 6.0 * (fa + 4.0 * fm + fb);
  return simpson_step(f, a, b, fa, fm, fb, whole, eps, 20, 3);
}

// Integral over [a, b] split at s when s lies inside (the peak of a lobe sits on a node).
template <class F>
double integrate_split(const F& f, double a, double b, double s, double eps) {
  if (s > a && s < b) return adaptive_simpson(f, a, s, eps) + adaptive_simpson(f, s, b, eps);
  return adaptive_simpson(f, a, b, eps);
}

// ---------------------------------------------------------------------------------------------
// The chi-square test of one sampler against one pdf.
constexpr int kThetaRes = 10, kPhiRes = 20;
constexpr int kSamples = 200000;
constexpr double kSignificance = 0.01;

struct Chi2Outcome {
  double chi2 = 0.0;
  int dof = 0;
  double p_value = 0.0;
  double pdf_integral = 0.0;   // sum of the cell integrals of pdf
  double lost_fraction = 0.0;  // samples sample() returned nullopt for
  std::string error;           // a sample in an impossible cell, too few cells, a delta sample, ...
};

using PdfFn = std::function<double(const Vec3&)>;
using SampleFn = std::function<std::optional<Vec3>(Pcg32&)>;

// frame: the (theta, phi) coordinates; peak: a direction at which pdf may peak (a split point
// of the quadrature).
Chi2Outcome chi2_test(const Frame& frame, const PdfFn& pdf, const SampleFn& sample,
                      const Vec3& peak, uint64_t seed) {
  Chi2Outcome out;
  const int n_cells = kThetaRes * kPhiRes;
  const double d_theta = kPi / kThetaRes, d_phi = 2.0 * kPi / kPhiRes;
  const auto direction = [&](double theta, double phi) {
    const double st = std::sin(theta);
    return frame.to_world(Vec3(st * std::cos(phi), st * std::sin(phi), std::cos(theta)));
  };

  // Observed frequencies; the last cell holds the lost samples.
  std::vector<double> observed(n_cells + 1, 0.0), expected(n_cells + 1, 0.0);
  Pcg32 rng(seed, 0x5eedULL);
  for (int i = 0; i < kSamples; ++i) {
    const std::optional<Vec3> wi = sample(rng);
    if (!wi) {
      observed[n_cells] += 1.0;
      continue;
    }
    const Vec3 l = frame.to_local(*wi);
    const double theta = std::acos(std::clamp(l.z, -1.0, 1.0));
    double phi = std::atan2(l.y, l.x);
    if (phi < 0.0) phi += 2.0 * kPi;
    const int it = std::clamp(static_cast<int>(theta / d_theta), 0, kThetaRes - 1);
    const int ip = std::clamp(static_cast<int>(phi / d_phi), 0, kPhiRes - 1);
    observed[it * kPhiRes + ip] += 1.0;
  }
  out.lost_fraction = observed[n_cells] / kSamples;

  // Expected frequencies: N times the integral of pdf over each cell.
  const Vec3 pl = frame.to_local(peak);
  const double theta_peak = std::acos(std::clamp(pl.z, -1.0, 1.0));
  double phi_peak = std::atan2(pl.y, pl.x);
  if (phi_peak < 0.0) phi_peak += 2.0 * kPi;
  const double eps = 1e-9;
  double total = 0.0;
  for (int it = 0; it < kThetaRes; ++it)
    for (int ip = 0; ip < kPhiRes; ++ip) {
      const double t0 = it * d_theta, t1 = t0 + d_theta;
      const double p0 = ip * d_phi, p1 = p0 + d_phi;
      const auto over_theta = [&](double phi) {
        return integrate_split(
            [&](double theta) { return pdf(direction(theta, phi)) * std::sin(theta); }, t0, t1,
            theta_peak, eps);
      };
      const double p = integrate_split(over_theta, p0, p1, phi_peak, eps);
      expected[it * kPhiRes + ip] = p * kSamples;
      total += p;
    }
  out.pdf_integral = total;
  expected[n_cells] = std::max(0.0, 1.0 - total) * kSamples;

  // Pearson's statistic with pooling of the cells of low expected count (pbrt-v4 Chi2Test).
  std::vector<int> order(n_cells + 1);
  for (int i = 0; i <= n_cells; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return expected[a] < expected[b]; });
  double pooled_obs = 0.0, pooled_exp = 0.0;
  const double min_expected = 5.0;
  for (int c : order) {
    if (expected[c] <= 1e-9 * kSamples) {
      // No sample may land where the pdf integrates to zero (a little slack for rounding at
      // cell borders, as pbrt allows 1e-5 N).
      if (observed[c] > kSamples * 1e-5) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "%g samples in cell %d of expected count %g", observed[c], c,
                      expected[c]);
        out.error = buf;
        return out;
      }
    } else if (expected[c] < min_expected || (pooled_exp > 0.0 && pooled_exp < min_expected)) {
      pooled_obs += observed[c];
      pooled_exp += expected[c];
    } else {
      const double diff = observed[c] - expected[c];
      out.chi2 += diff * diff / expected[c];
      ++out.dof;
    }
  }
  if (pooled_exp > 0.0 || pooled_obs > 0.0) {
    const double diff = pooled_obs - pooled_exp;
    out.chi2 += pooled_exp > 0.0 ? diff * diff / pooled_exp : kInfinity;
    ++out.dof;
  }
  out.dof -= 1;  // the counts sum to N; no parameters are fitted
  if (out.dof < 1) {
    out.error = "too few degrees of freedom";
    return out;
  }
  out.p_value = chi2_survival(out.chi2, out.dof);
  return out;
}

// ---------------------------------------------------------------------------------------------
// The cases: every non-delta BSDF at several incident angles.
struct Chi2Case {
  std::string name;
  Material material;
  double theta_o_deg;
  bool back_side = false;  // wo below the front side (two-sided reflection)
};

Material make(const MaterialModel& model) {
  return Material{"m", model, Color(0.0), false};
}

std::string angle_name(double deg) {
  return std::to_string(static_cast<int>(deg));
}

std::vector<Chi2Case> chi2_cases() {
  std::vector<Chi2Case> cases;
  const double angles[] = {0.0, 30.0, 60.0, 85.0};
  for (double a : angles)
    cases.push_back({"Diffuse_o" + angle_name(a), make(DiffuseMaterial{Color(0.5)}), a});
  cases.push_back({"Diffuse_back_o30", make(DiffuseMaterial{Color(0.5)}), 30.0, true});
  struct Mix {
    const char* name;
    Color kd, ks;
  };
  // The last mix has k_d + k_s = 1.3 and is scaled down by phong_energy_scale.
  const Mix mixes[] = {{"spec", Color(0.0), Color(1.0)},
                       {"half", Color(0.5), Color(0.5)},
                       {"scaled", Color(0.7, 0.5, 0.3), Color(0.6)}};
  for (double n : {1.0, 10.0, 100.0})
    for (const Mix& m : mixes)
      for (double a : angles)
        cases.push_back({"Phong_n" + angle_name(n) + "_" + m.name + "_o" + angle_name(a),
                         make(PhongMaterial{Color(0.0), m.kd, m.ks, n, Color(0.0)}), a});
  cases.push_back({"Phong_n10_half_back_o30",
                   make(PhongMaterial{Color(0.0), Color(0.5), Color(0.5), 10.0, Color(0.0)}), 30.0,
                   true});
  const std::pair<const char*, double> roughness[] = {
      {"r0.1", 0.1}, {"r0.3", 0.3}, {"r0.6", 0.6}, {"r1.0", 1.0}};
  for (const auto& [rn, r] : roughness)
    for (double a : angles) {
      ConductorMaterial c;  // copper
      c.roughness = r;
      cases.push_back({std::string("Conductor_") + rn + "_o" + angle_name(a), make(c), a});
    }
  for (const auto& [rn, r] : roughness)
    for (double metallic : {0.0, 0.5, 1.0})
      for (double a : angles)
        cases.push_back(
            {std::string("Rough_") + rn + "_m" + angle_name(metallic * 10) + "_o" + angle_name(a),
             make(RoughMaterial{Color(0.8, 0.5, 0.2), r, metallic}), a});
  cases.push_back(
      {"Rough_r0.3_m5_back_o60", make(RoughMaterial{Color(0.8, 0.5, 0.2), 0.3, 0.5}), 60.0, true});
  return cases;
}

// The number of hypothesis tests of this file (the cases plus the rejection checks below),
// for the Sidak correction alpha = 1 - (1 - 0.01)^(1/M).
int number_of_tests() {
  return static_cast<int>(chi2_cases().size()) + 3;
}

double sidak_alpha() {
  return 1.0 - std::pow(1.0 - kSignificance, 1.0 / number_of_tests());
}

// A tilted shading normal and an azimuth, so nothing relies on n = z.
const Vec3 kNormal = glm::normalize(Vec3(0.3, -0.2, 1.0));
constexpr double kPhiO = 1.1;

Vec3 outgoing(const Frame& frame, double theta_deg, bool back) {
  const double t = radians(theta_deg);
  return frame.to_world(Vec3(std::sin(t) * std::cos(kPhiO), std::sin(t) * std::sin(kPhiO),
                             (back ? -1.0 : 1.0) * std::cos(t)));
}

void print_outcome(const std::string& name, const Chi2Outcome& o) {
  std::printf("chi2 %-28s chi2 %9.2f dof %3d p %.4f int_pdf %.8f lost %.6f\n", name.c_str(), o.chi2,
              o.dof, o.p_value, o.pdf_integral, o.lost_fraction);
}

class BsdfChi2 : public testing::TestWithParam<Chi2Case> {};

TEST_P(BsdfChi2, SampleMatchesPdf) {
  const Chi2Case& c = GetParam();
  const Scene scene;
  const Bsdf bsdf(c.material, scene, Vec2(0.0), kNormal, true);
  ASSERT_FALSE(bsdf.is_delta_only());
  const Frame frame(kNormal);
  const Vec3 wo = outgoing(frame, c.theta_o_deg, c.back_side);
  int mismatches = 0;
  const SampleFn sample = [&](Pcg32& rng) -> std::optional<Vec3> {
    const double u_lobe = rng.next_double();
    const Vec2 u(rng.next_double(), rng.next_double());
    const std::optional<BsdfSample> s = bsdf.sample(wo, u_lobe, u);
    if (!s) return std::nullopt;
    // sample() must report exactly what eval() and pdf() say at its direction.
    if (s->is_delta() || s->pdf != bsdf.pdf(wo, s->wi) || s->f != bsdf.eval(wo, s->wi) ||
        s->pdf <= 0.0)
      ++mismatches;
    return s->wi;
  };
  const PdfFn pdf = [&](const Vec3& wi) { return bsdf.pdf(wo, wi); };
  const Vec3 mirror = reflect_about(wo, kNormal);
  const uint64_t seed = std::hash<std::string>{}(c.name) & 0xffffffffULL;
  const Chi2Outcome o = chi2_test(frame, pdf, sample, mirror, seed);
  print_outcome(c.name, o);
  EXPECT_EQ(mismatches, 0);
  ASSERT_TRUE(o.error.empty()) << o.error;
  EXPECT_GE(o.p_value, sidak_alpha()) << "chi2 " << o.chi2 << " dof " << o.dof;

  // pdf integrates to the probability that sample() returns a direction: 1 where no sample can
  // be lost (the cosine lobe, and the Phong lobe about the normal itself at normal incidence),
  // <= 1 where the specular lobe reaches below the horizon (Phong at oblique incidence, GGX
  // VNDF reflection), and then equal to the observed fraction of kept samples (binomial 5
  // standard errors). The quadrature error of the sum is below 1e-6 (the Lambert cases).
  const double quad_tol = 1e-6;
  EXPECT_LE(o.pdf_integral, 1.0 + quad_tol);
  const bool lossless =
      std::holds_alternative<DiffuseMaterial>(c.material.model) ||
      (std::holds_alternative<PhongMaterial>(c.material.model) && c.theta_o_deg == 0.0);
  if (lossless) {
    EXPECT_NEAR(o.pdf_integral, 1.0, quad_tol);
    EXPECT_EQ(o.lost_fraction, 0.0);
  } else {
    const double p = std::clamp(1.0 - o.pdf_integral, 0.0, 1.0);
    const double sigma = std::sqrt(std::max(p * (1.0 - p), 1.0 / kSamples) / kSamples);
    EXPECT_NEAR(o.lost_fraction, p, 5.0 * sigma + quad_tol);
  }
}

INSTANTIATE_TEST_SUITE_P(AllNonDelta, BsdfChi2, testing::ValuesIn(chi2_cases()),
                         [](const testing::TestParamInfo<Chi2Case>& info) {
                           std::string s = info.param.name;
                           std::replace(s.begin(), s.end(), '.', 'p');
                           return s;
                         });

// ---------------------------------------------------------------------------------------------
// The machinery must reject wrong pdfs (otherwise the tests above could never fail).
Chi2Outcome wrong_pdf_outcome(
    const Material& material, double theta_o_deg,
    const std::function<double(const Bsdf&, const Vec3&, const Vec3&, const Frame&)>& wrong_pdf) {
  const Scene scene;
  const Bsdf bsdf(material, scene, Vec2(0.0), kNormal, true);
  const Frame frame(kNormal);
  const Vec3 wo = outgoing(frame, theta_o_deg, false);
  const SampleFn sample = [&](Pcg32& rng) -> std::optional<Vec3> {
    const double u_lobe = rng.next_double();
    const Vec2 u(rng.next_double(), rng.next_double());
    const std::optional<BsdfSample> s = bsdf.sample(wo, u_lobe, u);
    if (!s) return std::nullopt;
    return s->wi;
  };
  const PdfFn pdf = [&](const Vec3& wi) { return wrong_pdf(bsdf, wo, wi, frame); };
  return chi2_test(frame, pdf, sample, reflect_about(wo, kNormal), 12345);
}

TEST(Chi2Machinery, RejectsCosineScaledLambertPdf) {
  // Cosine samples against the normalised pdf "scaled by cos": 3 cos^2 / (2 pi).
  const Chi2Outcome o =
      wrong_pdf_outcome(make(DiffuseMaterial{Color(0.5)}), 30.0,
                        [](const Bsdf&, const Vec3&, const Vec3& wi, const Frame& frame) {
                          const double c = frame.to_local(wi).z;
                          return c > 0.0 ? 3.0 * c * c / (2.0 * kPi) : 0.0;
                        });
  print_outcome("wrong: Lambert cos-scaled", o);
  EXPECT_TRUE(!o.error.empty() || o.p_value < sidak_alpha());
}

TEST(Chi2Machinery, RejectsPhongPdfOfANeighbouringExponent) {
  // Samples of the n = 10 specular lobe against the (normalised) pdf of n = 11.
  const Material phong10 = make(PhongMaterial{Color(0.0), Color(0.0), Color(1.0), 10.0, Color(0)});
  const Material phong11 = make(PhongMaterial{Color(0.0), Color(0.0), Color(1.0), 11.0, Color(0)});
  const Scene scene;
  const Bsdf b11(phong11, scene, Vec2(0.0), kNormal, true);
  const Chi2Outcome o = wrong_pdf_outcome(
      phong10, 0.0,
      [&](const Bsdf&, const Vec3& wo, const Vec3& wi, const Frame&) { return b11.pdf(wo, wi); });
  print_outcome("wrong: Phong n=11 pdf", o);
  EXPECT_TRUE(!o.error.empty() || o.p_value < sidak_alpha());
}

TEST(Chi2Machinery, RejectsGgxPdfOfTenPercentWiderAlpha) {
  // VNDF samples of roughness 0.5 (alpha 0.25) against the pdf of alpha 0.275.
  ConductorMaterial c;
  c.roughness = 0.5;
  const Chi2Outcome o = wrong_pdf_outcome(
      make(c), 30.0, [](const Bsdf&, const Vec3& wo, const Vec3& wi, const Frame& frame) {
        return ggx_reflection_pdf(frame.to_local(wo), frame.to_local(wi), 0.275);
      });
  print_outcome("wrong: GGX alpha*1.1 pdf", o);
  EXPECT_TRUE(!o.error.empty() || o.p_value < sidak_alpha());
}

}  // namespace
}  // namespace candela
