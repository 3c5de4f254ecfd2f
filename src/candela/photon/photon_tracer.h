// Photon tracing (Jensen 2001, chapter 5; the seed chapter section 6.5.4): photons leave the
// lights in proportion to their power (LightSampler::sample_emission), travel L (S|D)* and are
// recorded where they meet a non-specular surface. At every hit the BSDF is sampled for the next
// direction; the photon survives with probability p = min(1, max channel of f |cos| / pdf) and its
// power is multiplied by (f |cos| / pdf) / p, Jensen's Russian roulette (section 5.2.2): a grey
// diffuse surface of albedo rho keeps the photon's power unchanged and absorbs a fraction 1 - rho
// of the photons. Transmission keeps the flux (no 1/eta^2, which scales radiance, pbrt 4e
// section 9.5.2: the adjoint BSDF), and Beer-Lambert absorption applies inside dielectrics.
#pragma once

#include <atomic>
#include <cstdint>
#include <limits>
#include <optional>

#include "candela/core/rng.h"
#include "candela/geometry/accel.h"
#include "candela/lights/light_sampler.h"
#include "candela/lpe/lpe.h"
#include "candela/materials/bsdf.h"
#include "candela/photon/photon_map.h"
#include "candela/render/surface_interaction.h"

namespace candela {

class SceneMedia;

struct PhotonContext {
  const Scene& scene;
  const Accel& accel;
  const LightSampler& lights;
  // Participating media (photon/volume_photon_tracer.h); null: none, and photons are traced by
  // trace_photon_path exactly as without media.
  const SceneMedia* media = nullptr;
};

// One surface event of a photon path, as a visitor sees it.
struct PhotonEvent {
  const SurfaceInteraction& si;  // si.wo: unit, towards where the photon came from
  Color power;   // flux (W) of the emitted sample's path, before this event's scattering
  int depth;     // 0: the first surface the photon meets after leaving the light
  bool caustic;  // every earlier event was a delta (specular) bounce, and there was one: L S+
  lpe::Automaton::State state;  // with light path expressions: after L and the earlier events
};

// The event of a sampled bounce for light path expressions: S for a delta lobe, else D or G. A
// BSDF with both a diffuse and a glossy lobe labels the bounce D with probability
// q = lum(f_D) / lum(f_D + f_G), else G, and multiplies *weight by f_label / (q f) per channel, so
// that each label's photons carry exactly its lobe's share on average (the beauty image, the sum
// over labels, is unchanged in expectation).
lpe::Event label_bounce(const Bsdf& bsdf, const Vec3& wo, const BsdfSample& s, double u,
                        Color* weight);

// A photon's power is stored in float (Photon::power): a path whose power is not a finite float
// in every channel (a light whose attenuation overflows float near it, an albedo far above 1
// under Russian roulette, which keeps the weight w / min(1, max w) > 1) ends there, unstored,
// rather than putting inf into the map (issue 17). Zero power also ends it (is_black).
inline bool photon_power_usable(const Color& power) {
  constexpr double kMax = std::numeric_limits<float>::max();
  return power.r <= kMax && power.g <= kMax && power.b <= kMax && !is_black(power);
}

// The emitted sample that starts a photon path: a light picked by power, a point and a direction
// on it, from five random numbers drawn in that order (surface and volume tracers alike).
inline std::optional<EmissionSample> sample_photon_emission(const PhotonContext& c, Pcg32& rng) {
  const double u_pick = rng.next_float01();
  const Vec2 u_pos = rng.next_2d();
  const Vec2 u_dir = rng.next_2d();
  return c.lights.sample_emission(u_pick, u_pos, u_dir);
}

// Traces one photon: calls visit(event) at every surface hit (delta or not) and continues by
// BSDF sampling with Russian roulette while visit returns true, for at most max_depth bounces.
// With an automaton (direction kLightToEye) the events label each PhotonEvent::state.
// Returns false if the light sampled nothing (the photon still counts as emitted).
template <class Visit>
bool trace_photon_path(const PhotonContext& c, Pcg32& rng, int max_depth, Visit&& visit,
                       const lpe::Automaton* automaton = nullptr) {
  const std::optional<EmissionSample> e = sample_photon_emission(c, rng);
  if (!e) return false;
  Ray ray = e->ray;
  Color power = e->flux;
  bool caustic = false;
  lpe::Automaton::State state =
      automaton ? automaton->step(automaton->start(), lpe::Event::kLight) : 0;
  for (int depth = 0;; ++depth) {
    const std::optional<Hit> hit = c.accel.intersect(ray);
    if (!hit) break;
    const SurfaceInteraction si(c.scene, *hit, -ray.direction);
    if (depth == 0) power *= photon_attenuation(*e, hit->t);
    power *= si.transmittance(hit->t);
    if (!photon_power_usable(power)) break;
    if (si.bsdf.is_black()) break;
    if (!visit(PhotonEvent{si, power, depth, caustic, state})) break;
    if (depth >= max_depth) break;
    // Photons carry flux (importance transport): no 1/eta^2 on refraction (pbrt 4e
    // section 9.5.2).
    const std::optional<BsdfBounce> b = si.sample_bsdf(rng, TransportMode::kImportance);
    if (!b) break;
    const BsdfSample& bs = b->sample;
    Color weight = b->weight;
    if (automaton)
      state = automaton->step(state, label_bounce(si.bsdf, si.wo, bs, rng.next_float01(), &weight));
    const double survive = std::min(1.0, std::max(weight.r, std::max(weight.g, weight.b)));
    if (!(survive > 0.0) || rng.next_float01() >= survive) break;
    power *= weight / survive;
    caustic = bs.is_delta() && (depth == 0 || caustic);
    ray = si.spawn(bs.wi);
  }
  return true;
}

struct PhotonMapOptions {
  uint64_t global_photons = 200000;   // emitted for the global map
  uint64_t caustic_photons = 200000;  // emitted for the caustic map (0: none)
  int max_depth = 16;                 // bounces
  // The deepest global photon stored (depth: events before it). render.max_depth counts the
  // events of a whole path as `path` does, so a map read at the eye's j-th event may hold only
  // photons of depth <= max_depth - j: final gathering reads the global map at j = 2, direct
  // visualisation at j = 1 (the integrator sets it; the default keeps every photon). Caustic
  // photons (read at j = 1) are stored to depth max_depth - 1, volume photons likewise (the
  // reader filters deeper eye events by Photon::depth).
  int global_max_depth = std::numeric_limits<int>::max();
  uint64_t seed = 0;
  const lpe::Automaton* automaton = nullptr;  // light-to-eye; labels Photon::state
};

struct PhotonMaps {
  PhotonMap global;   // L (S|D)* D: every non-specular hit, each photon's power / global emitted
  PhotonMap caustic;  // L S+ D: the first non-specular hit after one or more specular bounces
  // With media: the global photons' medium scattering events after at least one earlier event
  // (L (S|D|V)+ V; the first event, single scattering, is left to next-event estimation), power
  // / global emitted, n = 0.
  PhotonMap volume;
  uint64_t global_emitted = 0, caustic_emitted = 0;
  double trace_s = 0.0, build_s = 0.0;
};

// The photons the maps of `options` will store (global, caustic and volume) and the peak bytes
// of building them, from a pilot of a few thousand photons (photon_tracer.cpp): what
// PhotonIntegrator checks against the memory available before build_photon_maps.
struct PhotonMapEstimate {
  double photons = 0.0;
  double bytes = 0.0;
};
PhotonMapEstimate estimate_photon_maps(const PhotonContext& c, const PhotonMapOptions& options);

// Traces both maps in parallel, deterministically for a seed (photon i draws from its own PCG
// stream), and builds their kd-trees. Stops early, with the photons traced so far, if *cancel.
PhotonMaps build_photon_maps(const PhotonContext& c, const PhotonMapOptions& options,
                             const std::atomic<bool>* cancel = nullptr);

}  // namespace candela
