// The physical BSDF of each material (DESIGN.md section 2, last column) for the Monte Carlo
// integrators: evaluation, importance sampling, the pdf of that sampling and the directional
// albedo. Conventions follow pbrt-v4 (pbrt 4e chapter 9): directions point away from the
// surface, world space, unit length; eval() returns f (1/sr) without the cosine; sample() returns
// f and pdf such that the path weight is f |cos theta_i| / pdf, for delta lobes too (there pdf
// is the discrete probability of the lobe and f carries the delta's weight / |cos theta_i|).
// For non-delta samples, f and pdf are exactly eval(wo, wi) and pdf(wo, wi) (the mixture pdf of
// all lobes, as MIS needs); a direction that falls below the horizon is not returned (nullopt),
// so pdf() integrates to the probability that sample() returns a direction (1 for Lambert, < 1
// for lobes that reach below the horizon: Phong at oblique incidence, GGX reflection).
//
// Lobes per material, and what sample() does:
//   diffuse     Lambert albedo/pi, cosine-weighted sampling (pdf cos/pi)
//   phong       energy-conserving modified Phong k_d/pi + k_s (n+2)/(2 pi) cos^n(alpha), alpha the
//               angle to the mirror direction of wo, the lobe 0 for alpha >= 90 degrees
//               (Lafortune & Willems 1994); k_d + k_s <= 1 is enforced by scaling both down
//               (phong_energy_scale). The specular lobe is sampled with pdf
//               (n+1)/(2 pi) cos^n(alpha) about the mirror direction with probability
//               avg(k_s) / (avg(k_d) + avg(k_s)) (channel averages), else the cosine lobe
//   mirror      perfect specular reflection, delta, weight = reflectance, pdf 1
//   dielectric  smooth: exact Fresnel (or Schlick), Snell refraction, total internal reflection;
//               reflect with probability F (weight 1), refract with 1 - F (weight tint/eta^2:
//               radiance is scaled by 1/eta^2 on transmission, pbrt 4e section 9.5.2; `tint`
//               multiplies transmission), eta = n_t/n_i = ior entering, 1/ior leaving, as
//               whitted.cpp's specular_split; under TIR reflection with probability 1. If wo is
//               not on the side front_face names (a shading-normal artefact) there is no sample
//   conductor   roughness 0: smooth, delta, weight F_conductor(eta, k), pdf 1; otherwise GGX
//               with alpha = max(roughness^2, 1e-4), height-correlated Smith G2,
//               visible-normal sampling (Heitz 2018) and reflection about the sampled normal
//   rough       glTF 2.0 metallic-roughness (Khronos glTF 2.0 spec, Appendix B) specular: GGX
//               with Schlick F0 = mix(0.04, base, metallic), F = F(wo.h); alpha as for
//               conductor. Its diffuse term is not glTF's (1 - F(v.h))(1 - metallic) base/pi,
//               which reflects more than it receives at grazing angles (albedo 1.28 at 85
//               degrees for a white base), but the coupled diffuse of Ashikhmin & Shirley 2000
//               (eq. 5): 28/(23 pi) (1 - metallic) base (1 - F0)(1 - (1 - cos_i/2)^5)
//               (1 - (1 - cos_o/2)^5). The GGX lobe (VNDF) is sampled with probability
//               w_s / (w_s + w_d), w_s = avg F(cos_o), w_d = (1 - metallic) avg((1 - F0) base),
//               else the cosine lobe.
// Reflection is two-sided (the frame is flipped to the side of wo); the dielectric uses the side
// the ray arrived on to tell entering from leaving. Emission is not the BSDF's business, nor is
// absorption inside a dielectric (the integrator applies Beer-Lambert).
#pragma once

#include <cstdint>
#include <optional>

#include "candela/core/math.h"
#include "candela/core/spectrum.h"
#include "candela/scene/scene.h"

namespace candela {

// Lobe flags of a sampled event, and of a BSDF as a whole (the union of its lobes).
enum BsdfFlags : uint8_t {
  kBsdfNone = 0,
  kBsdfReflection = 1 << 0,
  kBsdfTransmission = 1 << 1,
  kBsdfDiffuse = 1 << 2,
  kBsdfGlossy = 1 << 3,
  kBsdfSpecular = 1 << 4,  // delta
};

struct BsdfSample {
  Vec3 wi{0.0};       // world, unit, away from the surface
  Color f{0.0};       // BSDF value (for a delta lobe: weight / |cos theta_i|)
  double pdf = 0.0;   // solid-angle pdf (for a delta lobe: the probability of choosing it)
  uint8_t flags = 0;  // exactly one of diffuse/glossy/specular, and reflection or transmission
  double eta = 1.0;   // n_t / n_i for a transmission, 1 otherwise
  bool is_delta() const { return (flags & kBsdfSpecular) != 0; }
  bool is_transmission() const { return (flags & kBsdfTransmission) != 0; }
};

// An orthonormal shading frame with n as z.
struct Frame {
  Vec3 s{1, 0, 0}, t{0, 1, 0}, n{0, 0, 1};
  Frame() = default;
  explicit Frame(const Vec3& normal);
  Vec3 to_local(const Vec3& w) const {
    return Vec3(glm::dot(w, s), glm::dot(w, t), glm::dot(w, n));
  }
  Vec3 to_world(const Vec3& w) const { return w.x * s + w.y * t + w.z * n; }
};

// f split into its diffuse and glossy lobes (their sum is eval()), for light path expressions,
// which tell D from G events (lpe/lpe.h).
struct BsdfLobes {
  Color diffuse{0.0};
  Color glossy{0.0};
  Color sum() const { return diffuse + glossy; }
};

class Bsdf {
 public:
  // The BSDF of `material` at a hit: colour parameters are evaluated at `uv` against the scene's
  // textures; n_shading is the unit front-side shading normal, front_face whether the ray that
  // found the hit arrived on the front side.
  Bsdf(const Material& material, const Scene& scene, const Vec2& uv, const Vec3& n_shading,
       bool front_face);

  // f(wo, wi) of the non-delta lobes; 0 for delta-only BSDFs.
  Color eval(const Vec3& wo, const Vec3& wi) const;
  // The same, per lobe: eval() == eval_lobes().sum() exactly.
  BsdfLobes eval_lobes(const Vec3& wo, const Vec3& wi) const;
  // Solid-angle pdf with which sample() returns wi for a non-delta lobe (0 for delta-only).
  double pdf(const Vec3& wo, const Vec3& wi) const;
  // u_lobe picks a lobe, u the direction within it; nullopt if no direction (black, below the
  // horizon, or a zero-weight lobe).
  std::optional<BsdfSample> sample(const Vec3& wo, double u_lobe, const Vec2& u) const;

  // Directional albedo rho(wo) = integral of f |cos theta_i| over the sphere (delta lobes
  // included): exact for diffuse, mirror, smooth conductor and dielectric (F + (1-F) tint /
  // eta^2), otherwise estimated with `samples` stratified samples of sample() (deterministic).
  Color albedo(const Vec3& wo, int samples = 64) const;

  uint8_t flags() const { return flags_; }
  bool is_delta_only() const { return (flags_ & (kBsdfDiffuse | kBsdfGlossy)) == 0; }
  bool is_black() const { return flags_ == kBsdfNone; }

 private:
  // The evaluated parameters of one material model (meaning per model_; unused ones stay 0).
  enum class Model : uint8_t {
    kBlack,            // reflects nothing (e.g. a black diffuse emitter)
    kLambert,          // diffuse_ = rho
    kPhong,            // diffuse_ = k_d, specular_ = k_s (both energy-scaled), exponent_
    kMirror,           // specular_ = reflectance
    kDielectric,       // specular_ = tint, ior_, schlick_
    kSmoothConductor,  // specular_ = eta, k_
    kRoughConductor,   // specular_ = eta, k_, alpha_
    kRough,            // diffuse_ = base, metallic_, alpha_
  };
  BsdfLobes eval_local(const Vec3& wo, const Vec3& wi) const;  // wo.z > 0 (already flipped)
  double pdf_local(const Vec3& wo, const Vec3& wi) const;
  double specular_probability(const Vec3& wo) const;  // phong, rough: P(glossy lobe | wo)

  Model model_ = Model::kBlack;
  Color diffuse_{0.0}, specular_{0.0}, k_{0.0};
  double exponent_ = 0.0, alpha_ = 0.0, ior_ = 1.0, metallic_ = 0.0;
  double phong_specular_probability_ = 0.0;
  bool schlick_ = false;
  Frame frame_;  // shading frame, n on the front side
  bool front_face_ = true;
  uint8_t flags_ = kBsdfNone;
};

// f = bsdf.eval(wo, wi) split by lobe, without a second evaluation when the BSDF has only one
// kind of non-delta lobe (light path expressions, lpe/lpe.h).
BsdfLobes lobes_of(const Bsdf& bsdf, const Vec3& wo, const Vec3& wi, const Color& f);

// Beer-Lambert transmittance exp(-sigma_a length) of the segment a ray travelled inside an
// absorbing dielectric: a hit on the back side (front_face false) of such a material ends a
// segment inside it; 1 otherwise.
Color segment_transmittance(const Material& m, bool front_face, double length);

// The factor s <= 1 by which a Phong material's k_d and k_s are both scaled so that
// max over channels of (k_d + k_s) s <= 1 (energy conservation); 1 if already conserving.
double phong_energy_scale(const Color& k_d, const Color& k_s);

// The GGX microfacet reflection lobe alone, with F = 1: D G2 / (4 cos_i cos_o) in the local
// frame (z = normal), its VNDF sampling and pdf (Heitz 2018, "Sampling the GGX Distribution of
// Visible Normals"). FORMULAS.md section 6 tabulates its directional albedo.
double ggx_reflection_f(const Vec3& wo, const Vec3& wi, double alpha);
double ggx_reflection_pdf(const Vec3& wo, const Vec3& wi, double alpha);
Vec3 ggx_sample_visible_normal(const Vec3& wo, double alpha, const Vec2& u);

}  // namespace candela
