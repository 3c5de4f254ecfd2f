// The local illumination term at one surface point, shared by `local` (at the first hit) and
// `whitted` (at every node of the ray tree): the OpenGL 2.1 equation (model opengl) or each
// material's BRDF under the same lights (model brdf), with optional shadow rays.
//
// Emissive shapes: with area_samples <= 1 each is the point-like light of local_lights.h; with
// N > 1 it is N stratified points on its surface, each a light of intensity
// L_e (A / N) cos(theta_y) (distributed ray tracing: soft shadows; the N-point estimate of the
// area integral of the emitter's Lambertian intensity). Either lights every face but those of its
// own emitter region (local_lights.h, EmitterRegions): the walls of an OBJ whose light is in the
// same mesh are lit.
#pragma once

#include <cstdint>
#include <vector>

#include "candela/camera/camera.h"
#include "candela/geometry/accel.h"
#include "candela/lights/emitters.h"
#include "candela/lights/environment.h"
#include "candela/lights/local_lights.h"
#include "candela/materials/opengl_coefficients.h"
#include "candela/media/scene_media.h"
#include "candela/scene/scene.h"

namespace candela {

struct LocalSettings {
  enum class Model { kOpenGL, kBrdf };
  Model model = Model::kOpenGL;
  bool local_viewer = true;
  bool two_sided = true;
  bool shadows = false;
  bool clamp = true;
};

// Reads render.<integrator>.{model, local_viewer, two_sided, shadows, clamp}.
LocalSettings read_local_settings(const Scene& scene, const std::string& integrator);

// One shadow ray of a local term, for the ray-tree inspector.
struct ShadowRayRecord {
  int light = -1;  // index into LocalShader::lights(), or -1 - emitter index for samples
  Vec3 target{0.0};
  bool blocked = false;
};

// The local term by the light path event it stands for (docs/LPE.md, "whitted"): emission e_cm
// is light seen at the point (L), the diffuse parts are a D event before the light (the opengl
// model's ambient terms included: the seed's stand-in for diffuse interreflection), the
// highlight is a G event (Phong's or GGX's glossy lobe; counted as S by an expression without
// G). shade() is their sum up to rounding.
struct LocalTerms {
  Color emission{0.0}, diffuse{0.0}, glossy{0.0};
};

class LocalShader {
 public:
  LocalShader(const Scene& scene, const Accel& accel, const Camera& camera,
              const LocalSettings& settings, int area_samples);

  // The unclamped local term at `hit` seen along `ray`. `pattern` decorrelates the stratified
  // emitter samples between shading points. Adds the shadow rays traced to *rays_traced and, if
  // `shadow_log` is given, records each of them.
  // `secondary`: the ray is a reflected or refracted one, whose viewer is along the ray
  // (Whitted 1980), not the eye.
  // With `terms` non-null the same term is also returned split by event into *terms.
  // `medium`: the medium the shading point sits in on the side of the ray (with set_media).
  Color shade(const Ray& ray, const Hit& hit, uint32_t pattern, uint64_t* rays_traced,
              std::vector<ShadowRayRecord>* shadow_log = nullptr, bool secondary = false,
              LocalTerms* terms = nullptr, int medium = kNoMedium) const;

  // Participating media for `whitted` (null: none, the default): each light's diffuse and
  // specular parts are scaled by the transmittance from the light to the point (the shadow
  // ray's, through `interface` surfaces, with shadows; the point's medium over the straight
  // segment without). OpenGL's per-light ambient part is not attenuated.
  void set_media(const SceneMedia* media) { media_ = media; }

  // The normal on the side the ray arrived from, as the local term uses it (two-sided lighting).
  Vec3 facing_normal(const Hit& hit) const;
  Color background(const Vec3& direction) const { return environment_.radiance(direction); }
  const LocalSettings& settings() const { return settings_; }
  const std::vector<LocalLight>& lights() const { return lights_; }
  const std::vector<Emitter>& emitters() const { return emitters_; }

 private:
  Color light_term(const Material& material, const OpenGLCoefficients& k, const LocalLight& light,
                   const Hit& hit, const Vec3& n, const Vec3& n_toward_eye, const Vec3& wo,
                   const Vec3& v, int record_id, uint64_t* rays_traced,
                   std::vector<ShadowRayRecord>* shadow_log, LocalTerms* terms, int medium,
                   Pcg32* rng) const;
  const Scene& scene_;
  const Accel& accel_;
  const Camera& camera_;
  LocalSettings settings_;
  int area_samples_;
  std::vector<LocalLight> lights_;  // with area sampling: only the non-emitter lights
  std::vector<Emitter> emitters_;
  Environment environment_;
  EmitterRegions regions_;  // the faces each emitter's light leaves out
  const SceneMedia* media_ = nullptr;
};

}  // namespace candela
