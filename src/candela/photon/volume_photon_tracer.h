// Photon tracing through participating media (Jensen & Christensen 1998, "Efficient simulation
// of light transport in scenes with participating media using photon maps", section 3; Jensen
// 2001, chapter 10). A photon knows the medium it is in (SceneMedia: the medium at the light,
// then MediumInterface::after at every boundary). On each segment it samples a free flight
// (PreparedMedium::sample_free_flight: delta tracking with spectral MIS); at a real scattering
// event visit_volume sees a volume photon (position, incoming direction, power after the
// flight's weight), and the photon continues in a direction sampled from the Henyey-Greenstein
// phase function, which is perfect importance sampling (weight p / pdf = 1). Russian roulette on
// the event's weight w (Jensen 2001 section 10.2.2: survive with the albedo): the photon
// survives with probability q = min(1, max channel of w) and its power becomes Phi w / q, so a
// grey medium of albedo a keeps the photon's power and absorbs a fraction 1 - a of the photons.
// Surfaces with the `interface` material are crossed without an event; dielectrics with an
// interior change the medium on transmission. Surface events are as in trace_photon_path, with
// depth counting every earlier event (surface or medium).
//
// Stored power at a scattering event: the flight's weight is sigma_s T / p(t) (medium.h), so the
// stored power per unit volume is, in expectation, the flux scattered there per unit volume,
// sigma_s(x) int L(x, w') dw' (Jensen & Christensen 1998 eq. 5); the in-scattered radiance
// estimate divides by sigma_s (photon/volume_estimate.h).
#pragma once

#include <algorithm>
#include <optional>

#include "candela/media/phase.h"
#include "candela/media/scene_media.h"
#include "candela/photon/photon_tracer.h"

namespace candela {

// One medium scattering event of a photon path.
struct VolumePhotonEvent {
  Vec3 p;       // the event's position
  Vec3 wo;      // unit, towards where the photon came from
  Color power;  // flux (W) of the emitted sample's path scattered here
  int depth;    // events before this one (0: straight from the light)
};

// Whether media change anything in `scene` (prepared `media`): a medium that is not vacuum, or a
// surface with the `interface` material. Without, `photon` and `sppm` take their medium-free
// code (bit-identical images for sigma_a = sigma_s = 0).
inline bool has_participating_media(const Scene& scene, const SceneMedia& media) {
  if (media.empty()) return false;
  for (int i = 0; i < media.medium_count(); ++i)  // named media and subsurface interiors
    if (!media.medium(i)->is_vacuum()) return true;
  for (const Material& m : scene.materials)
    if (std::holds_alternative<InterfaceMaterial>(m.model)) return true;
  return false;
}

// The medium an emitted ray starts in: the side it approaches of the first boundary along the
// ray itself (SceneMedia::medium_at's rule, cast along the ray rather than a fixed probe
// direction, so that an origin on an emitting boundary is resolved on the side the ray leaves
// into); the top-level medium when it meets none.
inline int medium_along(const Scene& scene, const Accel& accel, const SceneMedia& media, Ray ray) {
  for (int guard = 0; guard < 10000; ++guard) {
    const std::optional<Hit> h = accel.intersect(ray);
    if (!h) break;
    const MediumInterface& mi = media.interface_of(*h);
    if (mi.transition) return (!h->front_face == mi.inside_is_back) ? mi.inside : mi.outside;
    ray = spawn_ray(h->p, h->n_geo, ray.direction);
  }
  return scene.medium;
}

// At a surface with the `interface` material (an invisible boundary: no event) the ray goes on
// straight in the medium behind it: *medium and *ray updated, true. False at any other surface.
inline bool pass_interface(const SceneMedia& media, const SurfaceInteraction& si, int* medium,
                           Ray* ray) {
  if (!media.is_interface_material(si.hit)) return false;
  *medium = si.medium_after(ray->direction, *medium);
  *ray = si.spawn(ray->direction);
  return true;
}

// An eye walk through media meets `hit`: at an `interface` it goes on straight (*medium and *ray
// updated, nullopt); at any other surface the interaction, with *beta multiplied by the
// transmittance of the segment to it (a rough dielectric's filling: SurfaceInteraction::
// transmittance). Shared by `photon`'s and `sppm`'s eye walks (integrators/*_media.cpp).
inline std::optional<SurfaceInteraction> eye_meets_surface(const Scene& scene,
                                                           const SceneMedia& media, const Hit& hit,
                                                           int* medium, Ray* ray, Color* beta) {
  SurfaceInteraction si(scene, hit, -ray->direction);
  si.media = media.interface_of(hit);
  if (pass_interface(media, si, medium, ray)) return std::nullopt;
  *beta *= si.transmittance(hit.t);
  return si;
}

// The free flight's end on a ray: epsilon short of the surface it hits (so that a medium
// vertex never lies beyond it by rounding), else where it leaves the media's box; as `path`.
inline double free_flight_end(const std::optional<Hit>& hit, const SceneMedia& media,
                              const Ray& ray) {
  return hit ? std::max(0.0, hit->t - ray_epsilon(hit->p)) : media.exit_distance(ray);
}

// A photon's free flight over [0, t_end]: outside the media's box (a light outside the scene's
// geometry) only the transmittance applies, as on `path`'s shadow rays, which attenuate all the
// way to the light but scatter only inside the box; inside, delta tracking. Returns the flight
// with t measured on `ray`.
inline FreeFlight photon_free_flight(const PreparedMedium& m, const SceneMedia& media,
                                     const Ray& ray, double t_end, Pcg32& rng) {
  const auto inside = media.extent_interval(ray);
  const double t_in = std::min(inside ? inside->first : kInfinity, t_end);
  Color outside(1.0);
  if (t_in > 0.0) outside = m.transmittance(ray, t_in, rng);
  FreeFlight f;
  if (t_in < t_end) {
    Ray inner = ray;
    inner.origin = ray.at(t_in);
    f = m.sample_free_flight(inner, t_end - t_in, rng);
    f.t += t_in;
  }
  f.weight *= outside;
  return f;
}

// As trace_photon_path, in a scene with media (no light path expressions: the automaton's state
// stays that after L). visit_volume(event) says whether the photon goes on.
template <class Visit, class VisitVolume>
bool trace_photon_path_in_media(const PhotonContext& c, const SceneMedia& media, Pcg32& rng,
                                int max_depth, Visit&& visit, VisitVolume&& visit_volume) {
  const std::optional<EmissionSample> e = sample_photon_emission(c, rng);
  if (!e) return false;
  Ray ray = e->ray;
  Color power = e->flux;
  bool caustic = false;
  int current = medium_along(c.scene, c.accel, media, ray);
  int depth = 0;              // events so far
  int crossings = 0;          // interface surfaces crossed (a guard)
  bool first_segment = true;  // no event yet: the emitted ray's straight line
  double travelled = 0.0;     // along it, through interface surfaces (for photon_attenuation)
  while (crossings < 10000) {
    const std::optional<Hit> hit = c.accel.intersect(ray);
    const PreparedMedium* m = media.medium(current);
    if (m && !m->is_vacuum()) {
      const FreeFlight f =
          photon_free_flight(*m, media, ray, free_flight_end(hit, media, ray), rng);
      power *= f.weight;
      if (f.scattered) {
        if (first_segment) power *= photon_attenuation(*e, travelled + f.t);
        if (!photon_power_usable(power)) break;
        const Vec3 x = ray.origin + ray.direction * f.t;
        if (!visit_volume(VolumePhotonEvent{x, -ray.direction, power, depth})) break;
        if (depth >= max_depth) break;
        const double survive = std::min(1.0, std::max({f.weight.r, f.weight.g, f.weight.b}));
        if (!(survive > 0.0) || rng.next_float01() >= survive) break;
        power /= survive;
        const PhaseSample s = HGPhase{f.props.g}.sample(-ray.direction, rng.next_2d());
        ray = Ray{x, s.wi, 0.0, kInfinity};
        caustic = false;
        first_segment = false;
        ++depth;
        continue;
      }
    }
    if (!hit) break;
    SurfaceInteraction si(c.scene, *hit, -ray.direction);
    si.media = media.interface_of(*hit);
    if (first_segment && media.is_interface_material(*hit))
      travelled += glm::length(hit->p - ray.origin);
    if (pass_interface(media, si, &current, &ray)) {
      ++crossings;
      continue;
    }
    if (first_segment) power *= photon_attenuation(*e, travelled + hit->t);
    first_segment = false;
    power *= si.transmittance(hit->t);
    if (!photon_power_usable(power) || si.bsdf.is_black()) break;
    if (!visit(PhotonEvent{si, power, depth, caustic, 0})) break;
    if (depth >= max_depth) break;
    const std::optional<BsdfBounce> b = si.sample_bsdf(rng, TransportMode::kImportance);
    if (!b) break;
    const Color& weight = b->weight;
    const double survive = std::min(1.0, std::max({weight.r, weight.g, weight.b}));
    if (!(survive > 0.0) || rng.next_float01() >= survive) break;
    power *= weight / survive;
    caustic = b->sample.is_delta() && (depth == 0 || caustic);
    current = si.medium_after(b->sample.wi, current);
    ray = si.spawn(b->sample.wi);
    ++depth;
  }
  return true;
}

}  // namespace candela
