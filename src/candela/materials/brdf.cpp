#include "candela/materials/brdf.h"

#include <cmath>

#include "candela/materials/bsdf.h"

namespace candela {

bool is_perfectly_specular(const Material& material) {
  if (std::holds_alternative<MirrorMaterial>(material.model)) return true;
  if (std::holds_alternative<DielectricMaterial>(material.model)) return true;
  if (std::holds_alternative<InterfaceMaterial>(material.model)) return true;
  if (const auto* c = std::get_if<ConductorMaterial>(&material.model)) return c->roughness <= 0.0;
  return false;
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
