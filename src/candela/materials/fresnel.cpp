#include "candela/materials/fresnel.h"

#include <cmath>
#include <complex>

namespace candela {

double fresnel_dielectric(double cos_theta_i, double eta) {
  cos_theta_i = std::clamp(cos_theta_i, -1.0, 1.0);
  if (cos_theta_i < 0.0) {  // arriving from the inside: swap the media
    eta = 1.0 / eta;
    cos_theta_i = -cos_theta_i;
  }
  // Snell: sin_t = sin_i / eta.
  const double sin2_i = 1.0 - cos_theta_i * cos_theta_i;
  const double sin2_t = sin2_i / (eta * eta);
  if (sin2_t >= 1.0) return 1.0;
  const double cos_t = std::sqrt(1.0 - sin2_t);
  // r_s = (n_i c_i - n_t c_t)/(n_i c_i + n_t c_t), r_p = (n_t c_i - n_i c_t)/(n_t c_i + n_i c_t)
  // with n_i = 1, n_t = eta (FORMULAS.md section 2).
  const double r_parl = (eta * cos_theta_i - cos_t) / (eta * cos_theta_i + cos_t);
  const double r_perp = (cos_theta_i - eta * cos_t) / (cos_theta_i + eta * cos_t);
  return 0.5 * (r_parl * r_parl + r_perp * r_perp);
}

double fresnel_schlick(double cos_theta_i, double eta) {
  cos_theta_i = std::clamp(cos_theta_i, -1.0, 1.0);
  if (cos_theta_i < 0.0) {
    eta = 1.0 / eta;
    cos_theta_i = -cos_theta_i;
  }
  const double f0 = ((eta - 1.0) / (eta + 1.0)) * ((eta - 1.0) / (eta + 1.0));
  double c = cos_theta_i;
  if (eta < 1.0) {  // leaving the dense medium: use cos of the transmitted angle
    const double sin2_t = (1.0 - c * c) / (eta * eta);
    if (sin2_t >= 1.0) return 1.0;
    c = std::sqrt(1.0 - sin2_t);
  }
  const double m = 1.0 - c;
  return f0 + (1.0 - f0) * m * m * m * m * m;
}

bool refract(const Vec3& wi, const Vec3& n, double eta, Vec3* wt) {
  const double cos_i = glm::dot(n, wi);
  const double sin2_i = std::max(0.0, 1.0 - cos_i * cos_i);
  const double sin2_t = sin2_i / (eta * eta);
  if (sin2_t >= 1.0) return false;
  const double cos_t = std::sqrt(1.0 - sin2_t);
  *wt = glm::normalize(-wi / eta + (cos_i / eta - cos_t) * n);
  return true;
}

namespace {
double fr_complex(double cos_theta_i, std::complex<double> eta) {
  // pbrt-v4 FrComplex (section 9.3.6).
  cos_theta_i = std::clamp(cos_theta_i, 0.0, 1.0);
  const double sin2_i = 1.0 - cos_theta_i * cos_theta_i;
  const std::complex<double> sin2_t = sin2_i / (eta * eta);
  const std::complex<double> cos_t = std::sqrt(1.0 - sin2_t);
  const std::complex<double> r_parl = (eta * cos_theta_i - cos_t) / (eta * cos_theta_i + cos_t);
  const std::complex<double> r_perp = (cos_theta_i - eta * cos_t) / (cos_theta_i + eta * cos_t);
  return 0.5 * (std::norm(r_parl) + std::norm(r_perp));
}
}  // namespace

Color fresnel_conductor(double cos_theta_i, const Color& eta, const Color& k) {
  return Color(fr_complex(cos_theta_i, {eta.r, k.r}), fr_complex(cos_theta_i, {eta.g, k.g}),
               fr_complex(cos_theta_i, {eta.b, k.b}));
}

}  // namespace candela
