// `sppm`: stochastic progressive photon mapping (Hachisuka & Jensen 2009; pbrt 3e section 16.2).
// Every pass traces one camera ray per pixel through specular surfaces to a visible point
// (emission on the way and direct light there by light sampling are averaged over passes), then
// `photons` photons; each photon hit after the first (the direct light is the light sampling's)
// adds f(wo, wi) Phi_p to the visible points within their radius R. Per pixel, with M photons
// this pass (progressive radiance estimate, Hachisuka & Jensen 2009 eq. 9-11):
//   N' = N + alpha M,  R' = R sqrt(N' / (N + M)),  tau' = (tau + beta Phi) R'^2 / R^2,
// and the image is L = L_direct + tau / (N_emitted pi R^2), N_emitted the photons of all passes.
// R -> 0 and N -> infinity together, so the estimate is consistent: its error goes to zero with
// passes (alpha = 2/3 by default, the rate analysed by Knaus & Zwicker 2011).
//
// The image is a mean over passes: since tau_K = sum_k beta_k Phi_k R_{K+1}^2 / R_k^2 (R_k the
// radius during pass k), L after K passes is (1/K) sum_k X_k with the pass estimates
//   X_k = L_direct,k + beta_k Phi_k / (M pi R_k^2),  M the photons per pass
// (Knaus & Zwicker 2011 derive the progressive estimate as this mean of per-pass estimates).
// The film's variance is that of this mean, from the spread of the X_k (sppm_variance.h).
//
// Light path expressions (--paths, --lpe): photons carry the automaton's state; each expression
// keeps its own tau with the pixel's shared radius (render/lpe_tracker.h).
//
// Participating media (integrators/sppm_media.cpp): volumetric visible points at the camera
// ray's medium scattering events, with their own radius, shrunk as r^3 (Knaus & Zwicker 2011).
//
// Settings (render.sppm): photons (per pass), radius (initial; 0: 1 % of the scene's
// bounding-sphere radius), volume_radius (initial, media; 0: 2 %), alpha. render.spp is the number
// of passes; --time runs passes until the time is used. Not resumable: the per-pixel statistics are
// not in checkpoints.
#pragma once

#include <algorithm>
#include <memory>
#include <optional>
#include <vector>

#include "candela/camera/camera.h"
#include "candela/core/parallel.h"
#include "candela/geometry/accel.h"
#include "candela/integrators/integrator.h"
#include "candela/integrators/monte_carlo_setup.h"
#include "candela/integrators/sppm_variance.h"
#include "candela/lights/light_sampler.h"
#include "candela/lpe/render_expressions.h"
#include "candela/media/scene_media.h"
#include "candela/photon/eye_path.h"
#include "candela/photon/photon_tracer.h"
#include "candela/render/dipole_lighting.h"

namespace candela {

std::vector<SettingSpec> sppm_settings_schema();

class SppmIntegrator : public Integrator {
 public:
  void prepare(const Scene& scene) override;
  void render(Film& film, RenderControl& control) override;
  int default_spp() const override { return 64; }

  // After render(): the radius of pixel (x, y) and the photons emitted over all passes.
  double radius(int x, int y) const;
  uint64_t photons_emitted() const { return photons_emitted_; }
  // After render() in a scene with media: the volume radius of pixel (x, y).
  double volume_radius(int x, int y) const;

 private:
  // A camera ray's medium scattering event (sppm_media.cpp).
  struct VolumePoint {
    Vec3 p;
    Vec3 wo;         // unit, towards the eye
    double g = 0.0;  // Henyey-Greenstein asymmetry at p
    Color weight;    // beta / sigma_s(p) per channel (0 where sigma_s is 0)
    int depth = 0;   // specular bounces between the eye and p
    // The full ball's volume over the volume of the part of it p sees, at this pass's radius
    // (photon/volume_estimate.h, visible_ball_volume); clear: no surface within the radius.
    double inv_visible = 1.0;
    bool clear = true;
  };
  struct PixelState {
    Color direct{0.0};  // sum over passes of emission + direct light at the visible point
    Color mean{0.0};    // the image value after the last pass: the mean of the passes' X_k
    double radius = 0.0;
    double n = 0.0;
    Color tau{0.0};
    Color phi{0.0};  // this pass
    uint32_t m = 0;  // this pass
    std::optional<VisiblePoint> vp;
    // Media (sppm_media.cpp): the volume visible point and its own statistics (a pass gives a
    // pixel a surface point, a volume point or neither).
    std::optional<VolumePoint> vol;
    double v_radius = 0.0;
    double v_n = 0.0;
    Color v_tau{0.0};  // sum of (beta / sigma_s) p Phi, scaled as tau
    Color v_phi{0.0};  // this pass
    uint32_t v_m = 0;  // this pass
  };
  // The photons of one pass in fixed chunks of 4096, trace(i, rng, out, rays) recording the
  // contributions of photon i into its chunk's *out: the chunks are returned in order, so that
  // reducing them in order gives an image that does not depend on the schedule.
  template <class Contribution, class Trace>
  std::vector<std::vector<Contribution>> trace_pass(int pass, RenderControl& control,
                                                    const Trace& trace) const {
    constexpr uint64_t kChunk = 4096;
    const uint64_t chunks = (photons_per_pass_ + kChunk - 1) / kChunk;
    std::vector<std::vector<Contribution>> parts(chunks);
    const uint64_t seed =
        hash_combine(scene_->render.seed, 0x5bb0000 + static_cast<uint64_t>(pass));
    parallel_for(static_cast<int>(chunks), [&](int chunk) {
      if (control.stop) return;  // Ctrl-C or --time: the pass is dropped (render())
      const uint64_t begin = static_cast<uint64_t>(chunk) * kChunk;
      const uint64_t end = std::min(photons_per_pass_, begin + kChunk);
      uint64_t rays = 0;
      for (uint64_t i = begin; i < end; ++i) {
        Pcg32 rng(hash_combine(seed, i), seed);
        trace(rng, parts[chunk], rays);
      }
      control.rays_traced += rays;
    });
    return parts;
  }
  // The BSDF value f at surface visible point k for a surface photon event e, or nullopt when
  // e does not count there (deeper than render.max_depth allows, outside the radius, facing
  // another way, or f = 0).
  std::optional<Color> surface_contribution(uint32_t k, const PhotonEvent& e) const {
    const PixelState& px = pixels_[k];
    // render.max_depth counts the bounces of the whole path, as in `path`: the photon's, the
    // visible point's and the eye chain's.
    if (e.depth + 1 + px.vp->specular_bounces > mc_.max_depth) return std::nullopt;
    const Vec3 d = px.vp->si.hit.p - e.si.hit.p;
    if (glm::dot(d, d) >= px.radius * px.radius) return std::nullopt;
    if (glm::dot(px.vp->si.n_side, e.si.n_side) < normal_cos_) return std::nullopt;
    const Color f = px.vp->si.bsdf.eval(px.vp->si.wo, e.si.wo);
    if (is_black(f)) return std::nullopt;
    return f;
  }
  void camera_pass(int pass, RenderControl& control);
  void photon_pass(int pass, RenderControl& control);
  void start_variance();  // after the first camera pass
  // Media (sppm_media.cpp): the camera pass, the photon pass, and after a pass the progressive
  // update of a pixel's volume statistics, returning its volume term tau_v / (N_e V_v sigma_s).
  void camera_pass_media(int pass, RenderControl& control);
  void photon_pass_media(int pass, RenderControl& control);
  Color update_volume(PixelState& p, double inv_emitted) const;

  const Scene* scene_ = nullptr;
  MonteCarloScene mc_;  // accel, camera, lights, max_depth
  uint64_t photons_per_pass_ = 100000;
  double initial_radius_ = 0.0;
  double alpha_ = 2.0 / 3.0;
  double initial_volume_radius_ = 0.0;
  SceneMedia media_;
  DipoleLighting dipole_;      // `subsurface` with method `dipole`
  bool media_active_ = false;  // has_participating_media
  double normal_cos_ = 0.9;
  int width_ = 0, height_ = 0;
  std::vector<PixelState> pixels_;
  uint64_t photons_emitted_ = 0;
  uint64_t invalid_samples_ = 0;  // camera samples replaced by black
  SppmVariance variance_;
  std::vector<Color> pass_estimates_;  // X_k of the last pass, per pixel
  // Light path expressions: per pixel and expression (pixel-major), the direct sum, tau, phi.
  RenderExpressions lpe_;
  size_t expressions_ = 0;
  std::vector<Color> lpe_direct_, lpe_tau_, lpe_phi_;
};

}  // namespace candela
