// `photon` in scenes with participating media (docs/INTEGRATORS.md, photon, "Media").
//
// Eye rays (and final-gathering rays) track their medium as photons do
// (photon/volume_photon_tracer.h) and sample a free flight on every segment
// (PreparedMedium::sample_free_flight, delta tracking with spectral MIS; pbrt 4e section 14.2).
// At a real scattering event x the ray stops and adds beta L_s(x, wo), with
//   L_s = L_single + L_multiple:
//   L_single    next-event estimation: one light sample, the Henyey-Greenstein phase function and
//               the transmittance of the shadow ray through every medium it crosses
//               (SceneMedia::shadow_transmittance), p li T / pdf (pbrt 4e section 14.3.1);
//   L_multiple  the volume photon map's estimate (photon/volume_estimate.h; Jensen & Christensen
//               1998 eq. 9), whose photons all had an earlier event, so that the two partition
//               the in-scattered light as direct light and the global map do on surfaces.
// The volume map is read directly at the eye ray's medium vertex (no final gathering in media):
// Jensen & Christensen's ray-marching estimator, with the march replaced by one free-flight
// sample per ray (unbiased in the distance, as `path` does), so that the pixel's samples
// average the estimate along the ray. At the first non-specular surface: direct light with the
// shadow ray's transmittance, the caustic map, and final gathering whose rays take the same
// walk and read the global map at the surface or L_s at a medium event they reach (`short_ray`
// is not applied in media). Photons reaching surfaces through media are already attenuated by
// their free-flight weights.
#include "candela/integrators/photon.h"
#include "candela/photon/volume_photon_tracer.h"

namespace candela {

Color PhotonIntegrator::in_scattered(const Vec3& x, const Vec3& wo, const MediumProperties& props,
                                     int medium, Pcg32& rng, uint64_t* rays) const {
  Color L(0.0);
  if (mc_.max_depth < 1) return L;
  const HGPhase phase{props.g};
  const double u_pick = rng.next_float01();
  const Vec2 u_light = rng.next_2d();
  const std::optional<LightSample> ls = mc_.lights->sample(x, u_pick, u_light);
  if (ls && ls->pdf > 0.0 && !is_black(ls->li)) {
    const double p = phase.eval(wo, ls->wi);
    if (p > 0.0) {
      const Color T = media_.shadow_transmittance(x, Vec3(0.0), ls->infinite ? ls->wi : ls->p_light,
                                                  ls->infinite, medium, rng, rays);
      L += ls->li * T * (p / ls->pdf);
    }
  }
  if (mc_.max_depth < 2 || maps_.volume.empty()) return L;
  thread_local std::vector<PhotonNeighbor> scratch;
  const Color s =
      volume_scattering_estimate(maps_.volume, volume_estimate_, x, wo, props.g, &scratch);
  for (int c = 0; c < 3; ++c)
    if (props.sigma_s[c] > 0.0) L[c] += s[c] / props.sigma_s[c];
  return L;
}

Color PhotonIntegrator::surface_in_media(const SurfaceInteraction& si, int medium, Pcg32& rng,
                                         uint64_t* rays) const {
  thread_local std::vector<PhotonNeighbor> scratch;
  if (direct_visualisation_)
    return radiance_estimate(maps_.global, estimate_, si.hit.p, si.n_side, si.wo, si.bsdf,
                             &scratch);
  Color L(0.0);
  if (mc_.max_depth < 1) return L;
  // Direct light: one light picked by power, as SurfaceInteraction::sample_direct, with the
  // shadow ray's transmittance through the media on the light's side.
  const double u_pick = rng.next_float01();
  const Vec2 u_light = rng.next_2d();
  const std::optional<LightSample> ls = mc_.lights->sample(si.hit.p, u_pick, u_light, si.n_side);
  if (ls && ls->pdf > 0.0 && !is_black(ls->li)) {
    const double cos_i = std::abs(glm::dot(ls->wi, si.hit.n_shading));
    const Color f = si.bsdf.eval(si.wo, ls->wi);
    if (!is_black(f * cos_i)) {
      const Color T =
          media_.shadow_transmittance(si.hit.p, si.hit.n_geo, ls->infinite ? ls->wi : ls->p_light,
                                      ls->infinite, si.medium_after(ls->wi, medium), rng, rays);
      L += f * ls->li * T * (cos_i / ls->pdf);
    }
  }
  if (mc_.max_depth < 2) return L;
  L += radiance_estimate(maps_.caustic, estimate_, si.hit.p, si.n_side, si.wo, si.bsdf, &scratch);
  Color gathered(0.0);
  for (int i = 0; i < gather_rays_; ++i) {
    const std::optional<BsdfBounce> b = si.sample_bsdf(rng);
    if (!b) continue;
    gathered += walk_media(si.spawn(b->sample.wi), si.medium_after(b->sample.wi, medium), b->weight,
                           false, rng, rays);
  }
  return L + gathered / static_cast<double>(gather_rays_);
}

Color PhotonIntegrator::walk_media(Ray ray, int medium, Color beta, bool camera, Pcg32& rng,
                                   uint64_t* rays) const {
  Color L(0.0);
  int crossings = 0;  // interface surfaces crossed (a guard against loops)
  for (int depth = 0; crossings < 10000;) {
    const std::optional<Hit> hit = mc_.accel->intersect(ray);
    ++*rays;
    if (const PreparedMedium* m = media_.medium(medium); m && !m->is_vacuum()) {
      const FreeFlight f = m->sample_free_flight(ray, hit ? hit->t : kInfinity, rng);
      beta *= f.weight;
      if (is_black(beta)) break;
      if (f.scattered) {
        L += beta * in_scattered(ray.at(f.t), -ray.direction, f.props, medium, rng, rays);
        break;
      }
    }
    if (!hit) {
      // The environment seen through the media: light reached by delta events only on camera
      // rays; on gather rays direct light, which light sampling counts.
      if (camera && mc_.lights->has_environment())
        L += beta * mc_.lights->environment_radiance(ray.direction);
      break;
    }
    SurfaceInteraction si(*scene_, *hit, -ray.direction);
    si.media = media_.interface_of(*hit);
    if (media_.is_interface_material(*hit)) {  // an invisible boundary: no event
      medium = si.medium_after(ray.direction, medium);
      ray = si.spawn(ray.direction);
      ++crossings;
      continue;
    }
    beta *= si.transmittance(hit->t);
    if (camera) L += beta * si.emitted();
    if (si.bsdf.is_black() || is_black(beta)) break;
    if (!si.bsdf.is_delta_only()) {
      if (camera) {
        L += beta * surface_in_media(si, medium, rng, rays);
      } else {
        double radius = 0.0;
        L += beta * global_radiance(si, &radius);
      }
      break;
    }
    // Through specular surfaces (L S* as in trace_to_visible_point and gather_continue).
    if (depth >= mc_.max_depth) break;
    const std::optional<BsdfBounce> b = si.sample_bsdf(rng);
    if (!b) break;
    beta *= b->weight;
    if (is_black(beta)) break;
    medium = si.medium_after(b->sample.wi, medium);
    ray = si.spawn(b->sample.wi);
    ++depth;
  }
  return L;
}

}  // namespace candela
