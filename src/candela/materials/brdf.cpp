#include "candela/materials/brdf.h"

#include <cmath>

#include "candela/core/overloaded.h"
#include "candela/materials/fresnel.h"
#include "candela/materials/texture.h"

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

namespace {
// Microfacet reflection term D G2 F / (4 cos_i cos_o) with the Fresnel term supplied per h.
template <typename FresnelFn>
Color microfacet(const Vec3& wo, const Vec3& wi, const Vec3& n, double alpha, FresnelFn fresnel) {
  const double cos_o = glm::dot(n, wo), cos_i = glm::dot(n, wi);
  const Vec3 h = glm::normalize(wo + wi);
  const double d = ggx_d(glm::dot(n, h), alpha);
  const double g = ggx_g2(cos_o, cos_i, alpha);
  return fresnel(glm::dot(wo, h)) * (d * g / (4.0 * cos_i * cos_o));
}
}  // namespace

Color eval_brdf(const Material& material, const Scene& scene, const Vec2& uv, const Vec3& wo,
                const Vec3& wi, const Vec3& n) {
  const double cos_o = glm::dot(n, wo), cos_i = glm::dot(n, wi);
  if (cos_i <= 0.0 || cos_o <= 0.0) return Color(0.0);
  const auto at_uv = [&](const ColorParam& c) { return eval_color(c, scene, uv); };
  return std::visit(
      Overloaded{// Lambert: rho / pi.
                 [&](const DiffuseMaterial& m) { return at_uv(m.albedo) * kInvPi; },
                 // Energy-conserving modified Phong (Lafortune & Willems 1994):
                 // k_d/pi + k_s (n+2)/(2 pi) cos^n(alpha), alpha = angle between wi and the mirror
                 // direction of wo (FORMULAS.md section 6).
                 [&](const PhongMaterial& m) {
                   const double cos_alpha = std::max(0.0, glm::dot(wi, reflect_about(wo, n)));
                   const double lobe =
                       (m.shininess + 2.0) / (2.0 * kPi) * std::pow(cos_alpha, m.shininess);
                   return at_uv(m.diffuse) * kInvPi + at_uv(m.specular) * lobe;
                 },
                 [](const MirrorMaterial&) { return Color(0.0); },
                 [](const DielectricMaterial&) { return Color(0.0); },
                 [&](const ConductorMaterial& m) {
                   if (m.roughness <= 0.0) return Color(0.0);
                   const double alpha = m.roughness * m.roughness;
                   return microfacet(wo, wi, n, alpha,
                                     [&](double c) { return fresnel_conductor(c, m.eta, m.k); });
                 },
                 // glTF 2.0 metallic-roughness BRDF (Khronos glTF 2.0 spec, Appendix B.3.5):
                 // (1 - F) (1 - metallic) base / pi + F D G / (4 |n.l| |n.v|), Schlick F with
                 // F0 = mix(0.04, base, metallic), alpha = roughness^2.
                 [&](const RoughMaterial& m) {
                   const double alpha = std::max(m.roughness * m.roughness, 1e-4);
                   const Color base = at_uv(m.base);
                   const Color f0 = glm::mix(Color(0.04), base, m.metallic);
                   const Vec3 h = glm::normalize(wo + wi);
                   const double vh = std::max(0.0, glm::dot(wo, h));
                   const Color f = f0 + (Color(1.0) - f0) * std::pow(1.0 - vh, 5.0);
                   const Color diffuse = (Color(1.0) - f) * (1.0 - m.metallic) * base * kInvPi;
                   return diffuse + microfacet(wo, wi, n, alpha, [&](double) { return f; });
                 }},
      material.model);
}

}  // namespace candela
