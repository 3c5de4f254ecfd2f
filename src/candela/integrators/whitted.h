// `whitted`: recursive ray tracing (Whitted 1980; the seed chapter section 6.4.2 and exercises
// 6.2, 6.4, 6.7). The image is the sum over each pixel's binary ray tree of the local term at
// every node: L = T [L_local + k_r L(reflected) + k_t L(refracted)], light paths L D? S* E.
//
// Light path expressions (render.paths, render.lpe_layers; docs/LPE.md): the automaton is
// stepped down the tree, E at the eye and S per reflected or refracted ray; at each node the
// emission (and a miss's background) is L, the local term's diffuse part D L and its highlight
// G L (S for an expression without G).
//
// Settings (render.whitted): the keys of `local` (shadows default true), min_weight,
// area_samples; render.max_depth (default 8) limits the depth of the tree.
//
// OpenGL fog (`fog`, model opengl; opengl_fog.h) fogs every segment of the tree by its length
// (the primary one by the distance from the eye, as `local`): L = f [T (L_local + k_r L_r +
// k_t L_t)] + (1 - f) C_f. Rays that miss keep the background unfogged, as `local`'s do.
//
// Participating media (`media`, `medium`, shape interior/exterior; media/scene_media.h): every
// segment is attenuated by its medium's transmittance T_m (Beer-Lambert exp(-sigma_t d) in a
// homogeneous medium, ratio tracking in a grid; pbrt 4e section 11.2), a ray that escapes by
// T_m over an infinite distance, and each light's direct term by the shadow ray's transmittance.
// No in-scattering: light scattered into a ray is not computed (docs/INTEGRATORS.md).
#pragma once

#include <memory>

#include "candela/camera/camera.h"
#include "candela/geometry/accel.h"
#include "candela/integrators/integrator.h"
#include "candela/integrators/local_shading.h"
#include "candela/integrators/ray_tree.h"
#include "candela/lpe/render_expressions.h"
#include "candela/render/lpe_tracker.h"
#include "candela/render/pixel_driver.h"

namespace candela {

std::vector<SettingSpec> whitted_settings_schema();

// The weights of the specular children of a hit: k_r along the mirror direction, k_t along the
// refracted one (DESIGN.md section 2, the whitted column of the material table).
struct SpecularSplit {
  Color k_r{0.0}, k_t{0.0};
  Vec3 reflected{0.0}, refracted{0.0};
  double fresnel = -1.0;  // dielectrics only
  bool total_internal_reflection = false;
};
// Textured colours (reflect, reflectance, tint) are evaluated at hit.uv against the scene.
SpecularSplit specular_split(const Material& material, const Scene& scene, const Vec3& wo,
                             const Hit& hit, bool radiance_scaling);

class WhittedIntegrator : public Integrator {
 public:
  void prepare(const Scene& scene) override;
  void render(Film& film, RenderControl& control) override;
  bool display_referred() const override {
    return shader_->settings().model == LocalSettings::Model::kOpenGL;
  }
  std::optional<PixelExplanation> explain_pixel(int x, int y) const override;

  // Light path expressions along one ray: the automaton state after the events from the eye
  // up to this ray, and the outputs (one per expression) its matching terms are added to.
  struct LpeCursor {
    lpe::Automaton::State state;
    Color* out;
  };

  // Radiance along a ray whose tree starts at `depth`; `node` (may be null) receives the tree.
  // `start` is the surface point (or eye) the ray leaves from: ray.origin is pushed off the
  // surface by an epsilon, and Beer-Lambert attenuation uses the true segment length. With
  // `lpe` (and expressions prepared), the terms of the subtree are also added, weighted, to the
  // outputs of the expressions they match.
  // `medium`: the participating medium the ray travels in (kNoMedium: none).
  Color trace(const Ray& ray, const Vec3& start, RayTreeNode::Kind kind, int depth,
              const Color& weight, uint32_t pattern, uint64_t* rays_traced, RayTreeNode* node,
              const LpeCursor* lpe = nullptr, int medium = kNoMedium) const;

 private:
  PixelDriverOptions driver_options() const;
  // The labels of one tree node: the path in the cursor's state with throughput `weight`.
  LpeTracker node_labels(const LpeCursor& cursor, const Color& weight) const;
  // The unclamped value of camera sample `s` (its pattern, rays and light path expression
  // outputs); `root` (may be null) receives the ray tree.
  Color radiance(const Ray& ray, const PixelSample& s, RayTreeNode* root) const;
  const Scene* scene_ = nullptr;
  std::unique_ptr<Accel> accel_;
  std::unique_ptr<Camera> camera_;
  std::unique_ptr<LocalShader> shader_;
  int max_depth_ = 8;
  double min_weight_ = 1e-3;
  int spp_ = 1;
  RenderExpressions lpe_;
  std::optional<Fog> fog_;  // the scene's fog with model opengl, else none
  SceneMedia media_;        // participating media (media/scene_media.h); empty() without
};

}  // namespace candela
