#include "candela/scene/importers/pbrt/spectra.h"

#include <cmath>

namespace candela::pbrt {

namespace {

// Wyman et al. 2013, equation 2: a piecewise Gaussian with different widths left and right of mu.
double lobe(double lambda, double mu, double sigma_left, double sigma_right) {
  const double t = (lambda - mu) / (lambda < mu ? sigma_left : sigma_right);
  return std::exp(-0.5 * t * t);
}

// pbrt-v4 integrates spectra over [Lambda_min, Lambda_max] = [360, 830] nm at 1 nm
// (spectrum.h, InnerProduct).
constexpr double kLambdaMin = 360.0, kLambdaMax = 830.0;

template <class F>
Vec3 integrate_xyz(F&& spectrum) {
  Vec3 xyz(0.0);
  for (double l = kLambdaMin; l <= kLambdaMax; l += 1.0) xyz += spectrum(l) * cie1931_xyz(l);
  return xyz;
}

// Value of a piecewise-linear spectrum at lambda (constant beyond its ends, as pbrt-v4's
// PiecewiseLinearSpectrum::FromInterleaved extends it).
double sample_pairs(const std::vector<double>& pairs, double lambda) {
  const size_t n = pairs.size() / 2;
  if (n == 0) return 0.0;
  if (lambda <= pairs[0]) return pairs[1];
  for (size_t i = 0; i + 1 < n; ++i) {
    const double l0 = pairs[2 * i], l1 = pairs[2 * i + 2];
    if (lambda <= l1) {
      const double t = l1 > l0 ? (lambda - l0) / (l1 - l0) : 0.0;
      return pairs[2 * i + 1] + t * (pairs[2 * i + 3] - pairs[2 * i + 1]);
    }
  }
  return pairs[2 * n - 1];
}

}  // namespace

Vec3 cie1931_xyz(double l) {
  const double x = 1.056 * lobe(l, 599.8, 37.9, 31.0) + 0.362 * lobe(l, 442.0, 16.0, 26.7) -
                   0.065 * lobe(l, 501.1, 20.4, 26.2);
  const double y = 0.821 * lobe(l, 568.8, 46.9, 40.5) + 0.286 * lobe(l, 530.9, 16.3, 31.1);
  const double z = 1.217 * lobe(l, 437.0, 11.8, 36.0) + 0.681 * lobe(l, 459.0, 26.0, 13.8);
  return Vec3(x, y, z);
}

Color xyz_to_linear_srgb(const Vec3& v) {
  return Color(3.2404542 * v.x - 1.5371385 * v.y - 0.4985314 * v.z,
               -0.9692660 * v.x + 1.8760108 * v.y + 0.0415560 * v.z,
               0.0556434 * v.x - 0.2040259 * v.y + 1.0572252 * v.z);
}

double planck(double lambda_nm, double kelvin) {
  // pbrt-v4 util/spectrum.h, Blackbody(): c, h, k_B in SI units.
  const double c = 299792458.0, h = 6.62606957e-34, kb = 1.3806488e-23;
  const double l = lambda_nm * 1e-9;
  return (2 * h * c * c) / (std::pow(l, 5) * (std::exp((h * c) / (l * kb * kelvin)) - 1));
}

Color blackbody_rgb(double kelvin) {
  const Vec3 xyz = integrate_xyz([&](double l) { return planck(l, kelvin); });
  return xyz_to_linear_srgb(xyz / xyz.y);
}

Color sampled_illuminant_rgb(const std::vector<double>& pairs) {
  const Vec3 xyz = integrate_xyz([&](double l) { return sample_pairs(pairs, l); });
  return xyz.y > 0 ? xyz_to_linear_srgb(xyz / xyz.y) : Color(0.0);
}

Color sampled_reflectance_rgb(const std::vector<double>& pairs) {
  const Color white = xyz_to_linear_srgb(integrate_xyz([](double) { return 1.0; }));
  const Color c =
      xyz_to_linear_srgb(integrate_xyz([&](double l) { return sample_pairs(pairs, l); }));
  return glm::max(c / white, Color(0.0));
}

std::optional<NamedSpectrum> find_named_spectrum(const std::string& name) {
  using K = NamedSpectrum::Kind;
  // pbrt-v4 spectrum.cpp: the glass tables (Sellmeier data of the Schott catalogue), linearly
  // interpolated at 550 nm.
  static const std::vector<std::pair<const char*, double>> kGlass = {
      {"glass-BK7", 1.518537},   {"glass-BAF10", 1.673051}, {"glass-FK51A", 1.487796},
      {"glass-LASF9", 1.855809}, {"glass-F5", 1.677089},    {"glass-F10", 1.733574},
      {"glass-F11", 1.791119}};
  for (const auto& [n, ior] : kGlass)
    if (name == n) return NamedSpectrum{K::kGlass, "", ior};
  // metal-<symbol>-eta / -k for the metals candela has a preset of (conductor_presets.cpp).
  static const std::vector<std::pair<const char*, const char*>> kMetals = {
      {"Ag", "silver"}, {"Al", "aluminium"}, {"Au", "gold"}, {"Cu", "copper"}};
  for (const auto& [symbol, preset] : kMetals) {
    const std::string stem = std::string("metal-") + symbol + "-";
    if (name == stem + "eta") return NamedSpectrum{K::kMetalEta, preset, 0};
    if (name == stem + "k") return NamedSpectrum{K::kMetalK, preset, 0};
  }
  if (name == "stdillum-D65") return NamedSpectrum{K::kWhiteIlluminant, "", 0};
  return std::nullopt;
}

std::string named_spectrum_list() {
  return "glass-BK7, glass-BAF10, glass-FK51A, glass-LASF9, glass-F5, glass-F10, glass-F11, "
         "metal-{Ag,Al,Au,Cu}-{eta,k}, stdillum-D65";
}

}  // namespace candela::pbrt
