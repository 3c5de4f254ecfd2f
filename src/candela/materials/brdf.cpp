#include "candela/materials/brdf.h"

#include <cmath>

#include "candela/materials/bsdf.h"

namespace candela {

bool is_perfectly_specular(const Material& material) {
  if (std::holds_alternative<MirrorMaterial>(material.model)) return true;
  if (std::holds_alternative<DielectricMaterial>(material.model)) return true;
  if (const auto* c = std::get_if<ConductorMaterial>(&material.model)) return c->roughness <= 0.0;
  return false;
}

double ggx_d(double cos_theta_h, double alpha) {
  // D(h) = alpha^2 / (pi cos^4 (alpha^2 + tan^2)^2) = alpha^2 / (pi (cos^2 (alpha^2 - 1) + 1)^2)
  if (cos_theta_h <= 0.0) return 0.0;
  const double a2 = alpha * alpha;
  const double c2 = cos_theta_h * cos_theta_h;
  const double denom = c2 * (a2 - 1.0) + 1.0;
  return a2 / (kPi * denom * denom);
}

double ggx_lambda(double cos_theta, double alpha) {
  // Lambda = (-1 + sqrt(1 + alpha^2 tan^2 theta)) / 2
  const double c2 = cos_theta * cos_theta;
  if (c2 <= 0.0) return kInfinity;
  const double tan2 = (1.0 - c2) / c2;
  return 0.5 * (-1.0 + std::sqrt(1.0 + alpha * alpha * tan2));
}

double ggx_g2(double cos_o, double cos_i, double alpha) {
  return 1.0 / (1.0 + ggx_lambda(cos_o, alpha) + ggx_lambda(cos_i, alpha));
}

Color eval_brdf(const Material& material, const Scene& scene, const Vec2& uv, const Vec3& wo,
                const Vec3& wi, const Vec3& n) {
  // One definition of every BRDF: Bsdf::eval (materials/bsdf.h). n is on wo's side, so the
  // two-sided flip of Bsdf never applies; the explicit test keeps "0 below the surface".
  if (glm::dot(n, wo) <= 0.0 || glm::dot(n, wi) <= 0.0) return Color(0.0);
  return Bsdf(material, scene, uv, n, true).eval(wo, wi);
}

BsdfLobes eval_brdf_lobes(const Material& material, const Scene& scene, const Vec2& uv,
                          const Vec3& wo, const Vec3& wi, const Vec3& n) {
  if (glm::dot(n, wo) <= 0.0 || glm::dot(n, wi) <= 0.0) return {};
  return Bsdf(material, scene, uv, n, true).eval_lobes(wo, wi);
}

}  // namespace candela
