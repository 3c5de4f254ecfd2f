#include "candela/materials/bsdf.h"

#include <cmath>

#include "candela/core/overloaded.h"
#include "candela/core/sampling.h"
#include "candela/materials/brdf.h"
#include "candela/materials/fresnel.h"
#include "candela/materials/texture.h"

namespace candela {

namespace {

// Below this GGX width the lobe is treated as alpha = kMinAlpha (as brdf.cpp always did for
// `rough`; pbrt-v4 TrowbridgeReitzDistribution clamps to the same 1e-4).
constexpr double kMinAlpha = 1e-4;

double average(const Color& c) {
  return (c.r + c.g + c.b) / 3.0;
}

// Mirror direction of w about the local z axis (pbrt 4e section 9.1.3, Reflect with n = z).
Vec3 mirror_local(const Vec3& w) {
  return Vec3(-w.x, -w.y, w.z);
}

// Smith masking G1 = 1 / (1 + Lambda) (Heitz 2014; pbrt 4e section 9.6.2).
double ggx_g1(double cos_theta, double alpha) {
  return 1.0 / (1.0 + ggx_lambda(cos_theta, alpha));
}

// Schlick's F = F0 + (1 - F0)(1 - cos)^5 per channel (Schlick 1994; Khronos glTF 2.0
// Appendix B).
Color schlick(const Color& f0, double cos_theta) {
  const double m = 1.0 - std::clamp(cos_theta, 0.0, 1.0);
  const double m2 = m * m;
  return f0 + (Color(1.0) - f0) * (m2 * m2 * m);
}

// The Lafortune & Willems (1994) lobe cos^n(alpha) for alpha < pi/2, 0 beyond.
double phong_lobe(double cos_alpha, double n) {
  return cos_alpha > 0.0 ? std::pow(cos_alpha, n) : 0.0;
}

// The glTF 2.0 F0: mix(0.04, base, metallic) (Khronos glTF 2.0 Appendix B).
Color gltf_f0(const Color& base, double metallic) {
  return glm::mix(Color(0.04), base, metallic);
}

// Stratification patterns of albedo(): any fixed values (deterministic estimate).
constexpr uint32_t kAlbedoPattern = 0x2c1b3c6du;
constexpr uint32_t kAlbedoLobePattern = 0x297a2d39u;

}  // namespace

// ---------------------------------------------------------------------------------------------
// Frame and the free functions.

Frame::Frame(const Vec3& normal) : n(normal) {
  orthonormal_basis(n, s, t);
}

BsdfLobes lobes_of(const Bsdf& bsdf, const Vec3& wo, const Vec3& wi, const Color& f) {
  if (!(bsdf.flags() & kBsdfGlossy)) return {f, Color(0.0)};
  if (!(bsdf.flags() & kBsdfDiffuse)) return {Color(0.0), f};
  return bsdf.eval_lobes(wo, wi);
}

Color segment_transmittance(const Material& m, bool front_face, double length) {
  if (front_face) return Color(1.0);
  const auto* d = std::get_if<DielectricMaterial>(&m.model);
  if (!d || d->absorption == Color(0.0)) return Color(1.0);
  return glm::exp(-d->absorption * length);
}

double phong_energy_scale(const Color& k_d, const Color& k_s) {
  const double m = max_component(k_d + k_s);
  return m > 1.0 ? 1.0 / m : 1.0;
}

double ggx_reflection_f(const Vec3& wo, const Vec3& wi, double alpha) {
  // Torrance-Sparrow with GGX (Walter et al. 2007, eq. 20; pbrt 4e section 9.6.5):
  // D(h) G2(wo, wi) / (4 cos_i cos_o), F = 1.
  if (wo.z <= 0.0 || wi.z <= 0.0) return 0.0;
  const Vec3 h = glm::normalize(wo + wi);
  return ggx_d(h.z, alpha) * ggx_g2(wo.z, wi.z, alpha) / (4.0 * wo.z * wi.z);
}

double ggx_reflection_pdf(const Vec3& wo, const Vec3& wi, double alpha) {
  // Visible normals D_wo(h) = G1(wo) max(0, wo.h) D(h) / cos_o (Heitz 2018; pbrt 4e section
  // 9.6.4), mapped to wi by the reflection Jacobian 1 / (4 wo.h) (pbrt 4e section 9.6.5):
  // pdf = G1(wo) D(h) / (4 cos_o), with wo.h = |wo + wi| / 2 > 0.
  if (wo.z <= 0.0 || wi.z <= 0.0) return 0.0;
  const Vec3 h = glm::normalize(wo + wi);
  return ggx_g1(wo.z, alpha) * ggx_d(h.z, alpha) / (4.0 * wo.z);
}

Vec3 ggx_sample_visible_normal(const Vec3& wo, double alpha, const Vec2& u) {
  // Heitz 2018, "Sampling the GGX Distribution of Visible Normals" (JCGT 7(4)), as written in
  // pbrt-v4 TrowbridgeReitzDistribution::Sample_wm (pbrt 4e section 9.6.4), isotropic alpha.
  // Stretch wo to the configuration where the microsurface is a unit hemisphere.
  Vec3 wh = glm::normalize(Vec3(alpha * wo.x, alpha * wo.y, wo.z));
  if (wh.z < 0.0) wh = -wh;
  const Vec3 t1 =
      wh.z < 0.99999 ? glm::normalize(glm::cross(Vec3(0, 0, 1), wh)) : Vec3(1.0, 0.0, 0.0);
  const Vec3 t2 = glm::cross(wh, t1);
  // Uniform point on the unit disk (polar map), warped to the projected visible hemisphere.
  const double r = std::sqrt(u.x), phi = 2.0 * kPi * u.y;
  Vec2 p(r * std::cos(phi), r * std::sin(phi));
  const double h = std::sqrt(std::max(0.0, 1.0 - p.x * p.x));
  const double lerp_t = 0.5 * (1.0 + wh.z);
  p.y = (1.0 - lerp_t) * h + lerp_t * p.y;
  // Reproject onto the hemisphere and unstretch the normal.
  const double pz = std::sqrt(std::max(0.0, 1.0 - p.x * p.x - p.y * p.y));
  const Vec3 nh = p.x * t1 + p.y * t2 + pz * wh;
  return glm::normalize(Vec3(alpha * nh.x, alpha * nh.y, std::max(1e-6, nh.z)));
}

// ---------------------------------------------------------------------------------------------
// Bsdf.

Bsdf::Bsdf(const Material& material, const Scene& scene, const Vec2& uv, const Vec3& n_shading,
           bool front_face)
    : frame_(n_shading), front_face_(front_face) {
  const auto at_uv = [&](const ColorParam& c) { return eval_color(c, scene, uv); };
  std::visit(Overloaded{[&](const DiffuseMaterial& m) {
                          diffuse_ = at_uv(m.albedo);
                          if (candela::is_black(diffuse_)) return;
                          model_ = Model::kLambert;
                          flags_ = kBsdfReflection | kBsdfDiffuse;
                        },
                        [&](const PhongMaterial& m) {
                          const Color kd = at_uv(m.diffuse), ks = at_uv(m.specular);
                          const double scale = phong_energy_scale(kd, ks);
                          diffuse_ = kd * scale;
                          specular_ = ks * scale;
                          exponent_ = std::max(0.0, m.shininess);
                          const double wd = average(diffuse_), ws = average(specular_);
                          if (wd + ws <= 0.0) return;
                          model_ = Model::kPhong;
                          phong_specular_probability_ = ws / (wd + ws);
                          flags_ = kBsdfReflection;
                          if (!candela::is_black(diffuse_)) flags_ |= kBsdfDiffuse;
                          if (!candela::is_black(specular_)) flags_ |= kBsdfGlossy;
                        },
                        [&](const MirrorMaterial& m) {
                          specular_ = at_uv(m.reflectance);
                          if (candela::is_black(specular_)) return;
                          model_ = Model::kMirror;
                          flags_ = kBsdfReflection | kBsdfSpecular;
                        },
                        [&](const DielectricMaterial& m) {
                          // Reflection is never black (F > 0), whatever the tint.
                          specular_ = at_uv(m.tint);
                          ior_ = m.ior;
                          schlick_ = m.fresnel == FresnelMode::kSchlick;
                          model_ = Model::kDielectric;
                          flags_ = kBsdfReflection | kBsdfTransmission | kBsdfSpecular;
                        },
                        [&](const ConductorMaterial& m) {
                          specular_ = m.eta;
                          k_ = m.k;
                          if (m.roughness <= 0.0) {
                            model_ = Model::kSmoothConductor;
                            flags_ = kBsdfReflection | kBsdfSpecular;
                          } else {
                            model_ = Model::kRoughConductor;
                            alpha_ = std::max(m.roughness * m.roughness, kMinAlpha);
                            flags_ = kBsdfReflection | kBsdfGlossy;
                          }
                        },
                        [&](const RoughMaterial& m) {
                          diffuse_ = at_uv(m.base);
                          metallic_ = std::clamp(m.metallic, 0.0, 1.0);
                          alpha_ = std::max(m.roughness * m.roughness, kMinAlpha);
                          model_ = Model::kRough;
                          flags_ = kBsdfReflection | kBsdfGlossy;
                          if (metallic_ < 1.0 && !candela::is_black(diffuse_))
                            flags_ |= kBsdfDiffuse;
                        }},
             material.model);
}

double Bsdf::specular_probability(const Vec3& wo) const {
  if (model_ == Model::kPhong) return phong_specular_probability_;
  // rough: the glossy lobe's weight estimated by the average Schlick F at cos_o (the
  // microfacet lobe's albedo is ~F), the diffuse lobe's by (1 - F0) (1 - metallic) base.
  const Color f0 = gltf_f0(diffuse_, metallic_);
  const Color f = schlick(f0, wo.z);
  const double ws = average(f);
  const double wd = (1.0 - metallic_) * average((Color(1.0) - f0) * diffuse_);
  return ws + wd > 0.0 ? ws / (ws + wd) : 1.0;
}

BsdfLobes Bsdf::eval_local(const Vec3& wo, const Vec3& wi) const {
  if (wi.z <= 0.0) return {};
  switch (model_) {
    case Model::kLambert:  // rho / pi (pbrt 4e section 9.2)
      return {diffuse_ * kInvPi, Color(0.0)};
    case Model::kPhong: {
      // Modified Phong, energy-normalised (Lafortune & Willems 1994; FORMULAS.md
      // section 6): k_d / pi + k_s (n + 2) / (2 pi) cos^n(alpha), alpha the angle between wi
      // and the mirror direction of wo. cos(alpha) = wi . mirror(wo) is symmetric in wo, wi.
      const double cos_alpha = glm::dot(wi, mirror_local(wo));
      const double lobe = (exponent_ + 2.0) / (2.0 * kPi) * phong_lobe(cos_alpha, exponent_);
      return {diffuse_ * kInvPi, specular_ * lobe};
    }
    case Model::kRoughConductor: {
      // Microfacet conductor (pbrt 4e section 9.6.5): D G2 F_conductor(wo.h) / (4 cos cos).
      const Vec3 h = glm::normalize(wo + wi);
      return {Color(0.0),
              ggx_reflection_f(wo, wi, alpha_) * fresnel_conductor(glm::dot(wo, h), specular_, k_)};
    }
    case Model::kRough: {
      // Specular: Khronos glTF 2.0 Appendix B, F D G2 / (4 |N.L| |N.V|) with Schlick
      // F = F0 + (1 - F0)(1 - V.H)^5, F0 = mix(0.04, base, metallic).
      // Diffuse: glTF's (1 - F(V.H)) (1 - metallic) base / pi is not energy-conserving (a
      // white base reflects 1.28 at 85 degrees: the diffuse weight stays ~0.96 while F(V.H)
      // grows), so the coupled diffuse term of Ashikhmin & Shirley 2000 ("An Anisotropic Phong
      // BRDF Model", eq. 5) is used instead, which is reciprocal and keeps the sum below 1:
      // 28/(23 pi) rho (1 - F0) (1 - (1 - cos_i/2)^5) (1 - (1 - cos_o/2)^5), rho = (1 - m) base.
      const Vec3 h = glm::normalize(wo + wi);
      const Color f0 = gltf_f0(diffuse_, metallic_);
      const Color f = schlick(f0, glm::dot(wo, h));
      const auto fifth = [](double c) {
        const double x = 1.0 - 0.5 * c;
        return 1.0 - (x * x) * (x * x) * x;
      };
      const Color diffuse = (28.0 / (23.0 * kPi)) * (1.0 - metallic_) * diffuse_ *
                            (Color(1.0) - f0) * (fifth(wi.z) * fifth(wo.z));
      return {diffuse, f * ggx_reflection_f(wo, wi, alpha_)};
    }
    default:  // black or delta only
      return {};
  }
}

double Bsdf::pdf_local(const Vec3& wo, const Vec3& wi) const {
  if (wi.z <= 0.0) return 0.0;
  switch (model_) {
    case Model::kLambert:  // cosine-weighted hemisphere (pbrt 4e section A.5.3)
      return wi.z * kInvPi;
    case Model::kPhong: {
      // Mixture of the cosine lobe and the lobe (n + 1) / (2 pi) cos^n(alpha) about the mirror
      // direction (Lafortune & Willems 1994), each picked with its probability.
      const double p_s = phong_specular_probability_;
      const double cos_alpha = glm::dot(wi, mirror_local(wo));
      const double spec = (exponent_ + 1.0) / (2.0 * kPi) * phong_lobe(cos_alpha, exponent_);
      return p_s * spec + (1.0 - p_s) * wi.z * kInvPi;
    }
    case Model::kRoughConductor:
      return ggx_reflection_pdf(wo, wi, alpha_);
    case Model::kRough: {
      const double p_s = specular_probability(wo);
      return p_s * ggx_reflection_pdf(wo, wi, alpha_) + (1.0 - p_s) * wi.z * kInvPi;
    }
    default:
      return 0.0;
  }
}

Color Bsdf::eval(const Vec3& wo, const Vec3& wi) const {
  Vec3 lo = frame_.to_local(wo), li = frame_.to_local(wi);
  if (lo.z == 0.0) return Color(0.0);
  if (lo.z < 0.0) {  // two-sided reflection: shade with -n (DESIGN.md section 2)
    lo.z = -lo.z;
    li.z = -li.z;
  }
  return eval_local(lo, li).sum();
}

BsdfLobes Bsdf::eval_lobes(const Vec3& wo, const Vec3& wi) const {
  Vec3 lo = frame_.to_local(wo), li = frame_.to_local(wi);
  if (lo.z == 0.0) return {};
  if (lo.z < 0.0) {
    lo.z = -lo.z;
    li.z = -li.z;
  }
  return eval_local(lo, li);
}

double Bsdf::pdf(const Vec3& wo, const Vec3& wi) const {
  Vec3 lo = frame_.to_local(wo), li = frame_.to_local(wi);
  if (lo.z == 0.0) return 0.0;
  if (lo.z < 0.0) {
    lo.z = -lo.z;
    li.z = -li.z;
  }
  return pdf_local(lo, li);
}

std::optional<BsdfSample> Bsdf::sample(const Vec3& wo, double u_lobe, const Vec2& u) const {
  if (model_ == Model::kBlack) return std::nullopt;
  Vec3 lo = frame_.to_local(wo);
  if (lo.z == 0.0) return std::nullopt;

  if (model_ == Model::kDielectric) {
    // Smooth dielectric (pbrt 4e section 9.5, DielectricBxDF::Sample_f with a smooth
    // interface), oriented as whitted.cpp's specular_split: the side the ray arrived on
    // (front_face) tells entering (eta = ior) from leaving (eta = 1/ior); eta = n_t / n_i.
    const Vec3 n = front_face_ ? frame_.n : -frame_.n;  // on the side of wo
    const double cos_o = front_face_ ? lo.z : -lo.z;
    if (cos_o <= 0.0) return std::nullopt;  // shading normal disagrees with the arrival side
    const double eta = front_face_ ? ior_ : 1.0 / ior_;
    const double signed_cos = front_face_ ? cos_o : -cos_o;
    double fr = schlick_ ? fresnel_schlick(signed_cos, ior_) : fresnel_dielectric(signed_cos, ior_);
    Vec3 wt;
    if (!refract(wo, n, eta, &wt)) fr = 1.0;  // total internal reflection
    BsdfSample s;
    if (u_lobe < fr) {
      s.wi = reflect_about(wo, n);
      s.f = Color(fr / cos_o);
      s.pdf = fr;
      s.flags = kBsdfReflection | kBsdfSpecular;
      return s;
    }
    // Transmitted radiance is scaled by (n_i / n_t)^2 = 1 / eta^2 (pbrt 4e section 9.5.2) and
    // multiplied by the tint; weight f |cos_t| / pdf = tint / eta^2.
    const double cos_t = std::abs(glm::dot(wt, n));
    s.wi = wt;
    s.f = specular_ * ((1.0 - fr) / (eta * eta * cos_t));
    s.pdf = 1.0 - fr;
    s.flags = kBsdfTransmission | kBsdfSpecular;
    s.eta = eta;
    return s;
  }

  // Reflection models are two-sided: work with wo on the +z side and flip the result back.
  const double side = lo.z < 0.0 ? -1.0 : 1.0;
  lo.z *= side;
  const auto to_world = [&](Vec3 l) {
    l.z *= side;
    return frame_.to_world(l);
  };
  BsdfSample s;
  Vec3 li;
  switch (model_) {
    case Model::kMirror:
    case Model::kSmoothConductor: {
      li = mirror_local(lo);
      s.wi = to_world(li);
      const Color r = model_ == Model::kMirror ? specular_ : fresnel_conductor(lo.z, specular_, k_);
      s.f = r / lo.z;
      s.pdf = 1.0;
      s.flags = kBsdfReflection | kBsdfSpecular;
      return s;
    }
    case Model::kLambert:
      li = sample_cosine_hemisphere(u);
      s.flags = kBsdfReflection | kBsdfDiffuse;
      break;
    case Model::kPhong:
      if (u_lobe < phong_specular_probability_) {
        // cos(alpha) = u^(1/(n+1)) about the mirror direction: pdf (n+1)/(2 pi) cos^n(alpha)
        // (Lafortune & Willems 1994).
        const Vec3 r = mirror_local(lo);
        Vec3 rs, rt;
        orthonormal_basis(r, rs, rt);
        const double cos_a = std::pow(u.x, 1.0 / (exponent_ + 1.0));
        const double sin_a = std::sqrt(std::max(0.0, 1.0 - cos_a * cos_a));
        const double phi = 2.0 * kPi * u.y;
        li = sin_a * std::cos(phi) * rs + sin_a * std::sin(phi) * rt + cos_a * r;
        s.flags = kBsdfReflection | kBsdfGlossy;
      } else {
        li = sample_cosine_hemisphere(u);
        s.flags = kBsdfReflection | kBsdfDiffuse;
      }
      break;
    case Model::kRoughConductor:
    case Model::kRough:
      if (model_ == Model::kRoughConductor || u_lobe < specular_probability(lo)) {
        // Visible-normal sampling, then reflection about the microfacet normal.
        const Vec3 h = ggx_sample_visible_normal(lo, alpha_, u);
        li = reflect_about(lo, h);
        s.flags = kBsdfReflection | kBsdfGlossy;
      } else {
        li = sample_cosine_hemisphere(u);
        s.flags = kBsdfReflection | kBsdfDiffuse;
      }
      break;
    default:
      return std::nullopt;
  }
  if (li.z <= 0.0) return std::nullopt;  // below the horizon: the sample is lost
  // f and pdf of the world direction returned, so that they equal eval() and pdf() exactly.
  s.wi = to_world(li);
  s.f = eval(wo, s.wi);
  s.pdf = pdf(wo, s.wi);
  if (s.pdf <= 0.0) return std::nullopt;
  return s;
}

Color Bsdf::albedo(const Vec3& wo, int samples) const {
  const double cos_o = glm::dot(wo, frame_.n);
  if (cos_o == 0.0) return Color(0.0);
  switch (model_) {
    case Model::kBlack:
      return Color(0.0);
    case Model::kLambert:
      return diffuse_;
    case Model::kMirror:
      return specular_;
    case Model::kSmoothConductor:
      return fresnel_conductor(std::abs(cos_o), specular_, k_);
    case Model::kDielectric: {
      // F + (1 - F) tint / eta^2: the expected weight of sample().
      const double c = front_face_ ? cos_o : -cos_o;
      if (c <= 0.0) return Color(0.0);
      const double eta = front_face_ ? ior_ : 1.0 / ior_;
      double fr = schlick_ ? fresnel_schlick(front_face_ ? c : -c, ior_)
                           : fresnel_dielectric(front_face_ ? c : -c, ior_);
      Vec3 wt;
      if (!refract(wo, front_face_ ? frame_.n : -frame_.n, eta, &wt)) fr = 1.0;
      return Color(fr) + specular_ * ((1.0 - fr) / (eta * eta));
    }
    default:
      break;
  }
  if (samples <= 0) return Color(0.0);
  // Stratified estimate: a CMJ pattern for the direction, a permuted 1-D stratification for
  // the lobe choice (Kensler 2013).
  const auto n = static_cast<uint32_t>(samples);
  Color sum(0.0);
  for (uint32_t i = 0; i < n; ++i) {
    const Vec2 u = cmj_sample(i, n, kAlbedoPattern);
    const double u_lobe = (permute_index(i, n, kAlbedoLobePattern) + 0.5) / n;
    const std::optional<BsdfSample> s = sample(wo, u_lobe, u);
    if (s) sum += s->f * (std::abs(glm::dot(s->wi, frame_.n)) / s->pdf);
  }
  return sum / static_cast<double>(n);
}

}  // namespace candela
