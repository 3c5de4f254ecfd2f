#include "candela/integrators/photon.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <limits>

#include "candela/core/error.h"
#include "candela/core/log.h"
#include "candela/core/memory_budget.h"
#include "candela/core/parallel.h"
#include "candela/integrators/dipole_settings.h"
#include "candela/integrators/monte_carlo_setup.h"
#include "candela/integrators/opengl_fog.h"
#include "candela/photon/dipole_indirect.h"
#include "candela/photon/volume_photon_tracer.h"
#include "candela/render/lpe_tracker.h"
#include "candela/render/pixel_driver.h"

namespace candela {

std::vector<SettingSpec> photon_settings_schema() {
  std::vector<SettingSpec> s = {
      number_setting("count", 0, 0, 1e9,
                     "photons emitted for the global map; 0: photons_per_pixel times the "
                     "image's pixels, within [1 000 000, 4 000 000]",
                     true),
      number_setting("photons_per_pixel", 16, 0, 1e6,
                     "global photons per image pixel when count is 0"),
      number_setting("caustic_count", 200000, 0, 1e9,
                     "photons emitted for the caustic map (only those reaching a non-specular "
                     "surface through specular bounces are stored)",
                     true),
      number_setting("k", 100, 1, 100000, "photons per radiance estimate (k nearest)", true),
      number_setting("max_radius", 0, 0, kInfinity,
                     "largest gathering radius in scene units; 0: 2 % of the scene's "
                     "bounding-sphere radius"),
      choice_setting("filter", "cone", {"cone", "box", "epanechnikov"},
                     "density estimation kernel (Jensen 2001 section 7.2.2)"),
      number_setting("cone_k", 1.1, 1, 1e6, "the cone filter's constant k >= 1"),
      number_setting("gather_rays", 16, 1, 1 << 16,
                     "final-gathering rays per sample at the first non-specular surface", true),
      bool_setting("irradiance_cache", true,
                   "precompute irradiance at a subset of the global photons (Christensen 1999) "
                   "and read it at Lambertian gather hits (off by default in scenes with "
                   "participating media)"),
      number_setting("irradiance_stride", 8, 1, 1e6,
                     "the irradiance cache holds every n-th global photon", true),
      number_setting("short_ray", 2, 0, 1e6,
                     "a gather ray shorter than this many estimate radii continues one bounce "
                     "further instead of reading the global map (0: never)"),
      choice_setting("mode", "final_gather", {"final_gather", "direct_visualisation"},
                     "final_gather: direct + caustic map + final gathering; "
                     "direct_visualisation: the global map's estimate at the first hit"),
      number_setting("volume_k", 50, 1, 100000,
                     "volume photons per in-scattered radiance estimate (k nearest)", true),
      number_setting("volume_max_radius", 0, 0, kInfinity,
                     "largest volume gathering radius in scene units; 0: 5 % of the scene's "
                     "bounding-sphere radius"),
      bool_setting("volume_visibility", true,
                   "volume estimates gather only the photons their point sees, over the part of "
                   "the ball it sees (no light leaking through walls, no darkening along them)"),
  };
  for (SettingSpec& d : dipole_settings_schema()) s.push_back(std::move(d));
  return s;
}

namespace {

// The global photon count for an image of w x h pixels. A density estimate of k photons has a
// radius r = sqrt(k / (pi n)) where n photons per unit area arrive, n proportional to the count
// N; a pixel's footprint on a surface at the scene's distance is proportional to 1 / w. Their
// ratio r w / footprint-units grows as w / sqrt(N): N proportional to w h keeps it fixed, so
// that the estimate's blur (and its bias, which grows with r) stays the same number of pixels
// at any resolution. Bounded below so that small images still get a smooth map, above for
// memory (52 bytes per stored photon) and photon-tracing time.
uint64_t automatic_photon_count(int w, int h, double per_pixel) {
  const double n = per_pixel * static_cast<double>(w) * static_cast<double>(h);
  return static_cast<uint64_t>(std::clamp(n, 1.0e6, 4.0e6));
}

bool lambert_only(const Bsdf& bsdf) {
  return bsdf.flags() == (kBsdfDiffuse | kBsdfReflection);
}

}  // namespace

void PhotonIntegrator::prepare(const Scene& scene) {
  scene_ = &scene;
  mc_.prepare(scene);
  note_fog_ignored(scene, "photon");
  const double scene_radius = bounding_sphere_radius(mc_.accel->bounds());
  require_random_walk_subsurface(scene, "photon", true);
  media_.prepare(scene, *mc_.accel);
  media_active_ = has_participating_media(scene, media_);
  volume_estimate_.k = static_cast<int>(setting_number(scene, "photon", "volume_k"));
  volume_estimate_.max_radius = setting_number(scene, "photon", "volume_max_radius");
  if (volume_estimate_.max_radius == 0.0) volume_estimate_.max_radius = 0.05 * scene_radius;
  volume_visibility_ = setting_bool(scene, "photon", "volume_visibility");

  estimate_.k = static_cast<int>(setting_number(scene, "photon", "k"));
  estimate_.max_radius = setting_number(scene, "photon", "max_radius");
  if (estimate_.max_radius == 0.0) estimate_.max_radius = 0.02 * scene_radius;
  estimate_.filter = parse_photon_filter(setting_string(scene, "photon", "filter"));
  estimate_.cone_k = setting_number(scene, "photon", "cone_k");
  gather_rays_ = static_cast<int>(setting_number(scene, "photon", "gather_rays"));
  irradiance_cache_ = setting_bool(scene, "photon", "irradiance_cache");
  // With media the cache is off unless asked for: its entries are global photons, denser where
  // the irradiance is higher, so the entry nearest a gather hit beside a bright patch (a spot's
  // pool of light on the floor of smoky_room.json) lies towards the patch more often than away
  // from it. Gather hits read the cache directly in media (no short-ray continuation through it
  // on most hits), and on smoky_room that bias was +1.5 % of the image mean at 1M photons
  // (docs/INTEGRATORS.md, photon, "Media").
  if (media_active_ && !setting_given(scene, "photon", "irradiance_cache")) {
    irradiance_cache_ = false;
    log_info(
        "photon: participating media: the irradiance cache is off (set "
        "photon.irradiance_cache to use it)");
  }
  irradiance_stride_ = static_cast<size_t>(setting_number(scene, "photon", "irradiance_stride"));
  short_ray_ = setting_number(scene, "photon", "short_ray");
  direct_visualisation_ = setting_string(scene, "photon", "mode") == "direct_visualisation";

  PhotonMapOptions o;
  o.global_photons = static_cast<uint64_t>(setting_number(scene, "photon", "count"));
  if (o.global_photons == 0)
    o.global_photons = automatic_photon_count(scene.camera.width, scene.camera.height,
                                              setting_number(scene, "photon", "photons_per_pixel"));
  o.caustic_photons = static_cast<uint64_t>(setting_number(scene, "photon", "caustic_count"));
  o.max_depth = mc_.max_depth;
  // The global map is read at the eye's second event (final gathering) or its first (direct
  // visualisation): photon/photon_tracer.h, PhotonMapOptions::global_max_depth.
  o.global_max_depth = mc_.max_depth - (direct_visualisation_ ? 1 : 2);
  o.seed = scene.render.seed;
  lpe_ = compile_render_expressions(scene, lpe::Automaton::Direction::kLightToEye);
  o.automaton = lpe_.automaton.get();
  if (media_active_ && lpe_.automaton)
    throw InputError(
        "photon: light path expressions (--paths, --lpe) are not supported in scenes with "
        "participating media yet (no V event in photon paths)");
  if (lpe_.automaton && irradiance_cache_) {
    irradiance_cache_ = false;
    log_info("photon: light path expressions: the irradiance cache is not used");
  }
  if (mc_.lights->empty()) log_warning("photon: the scene has no lights; the image will be black");
  if (lpe_.automaton && has_subsurface_dipole(scene))
    throw InputError(
        "photon: light path expressions (--paths, --lpe) are not supported with the subsurface "
        "method 'dipole' yet (its light carries no path labels in photon)");
  const PhotonContext context{scene, *mc_.accel, *mc_.lights, media_active_ ? &media_ : nullptr};
  const PhotonMapEstimate estimate = estimate_photon_maps(context, o);
  require_memory(estimate.bytes,
                 setting_location(scene, "photon",
                                  o.caustic_photons > o.global_photons ? "caustic_count" : "count"),
                 fmt::format("{:.3g} photons stored from {} global and {} caustic emitted",
                             estimate.photons, o.global_photons, o.caustic_photons),
                 "lower photon.count or photon.caustic_count");
  maps_ = build_photon_maps(context, o);
  if (current_stop_flag()->load()) return;  // Ctrl-C or --time: the render won't run
  const auto t0 = std::chrono::steady_clock::now();
  irradiance_ = IrradianceCache();
  if (irradiance_cache_ && !direct_visualisation_ && !maps_.global.empty())
    irradiance_ = IrradianceCache(maps_.global, estimate_, irradiance_stride_);
  const double cache_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  log_info(
      "photon: {} global photons stored from {} emitted, {} caustic from {}, {} volume; traced in "
      "{:.2f} s, kd-trees built in {:.2f} s, irradiance at {} photons in {:.2f} s",
      maps_.global.size(), maps_.global_emitted, maps_.caustic.size(), maps_.caustic_emitted,
      maps_.volume.size(), maps_.trace_s, maps_.build_s, irradiance_.size(), cache_s);
  // The dipole's irradiance samples: direct light by light samples, indirect light from the
  // global map where each ray first meets a non-specular surface (render/dipole_lighting.h).
  dipole_.prepare(scene, *mc_.accel, *mc_.lights, dipole_options(scene, "photon"),
                  [this](const Ray& ray, Pcg32& rng) {
                    return dipole_indirect_from_map(*scene_, *mc_.accel, *mc_.lights, dipole_,
                                                    mc_.max_depth, ray, rng,
                                                    [this](const SurfaceInteraction& si) {
                                                      double radius = 0.0;
                                                      return global_radiance(si, &radius);
                                                    });
                  });
}

Color PhotonIntegrator::global_radiance(const SurfaceInteraction& si, double* radius) const {
  thread_local std::vector<PhotonNeighbor> scratch;
  if (!irradiance_.empty() && lambert_only(si.bsdf)) {
    // The precomputed irradiance on a surface facing the same way.
    IrradianceCache::Value e;
    if (irradiance_.lookup(si.hit.p, si.n_side, estimate_.max_radius, estimate_.normal_cos,
                           &scratch, &e)) {
      *radius = e.radius;
      return si.bsdf.eval(si.wo, si.n_side) * e.e;  // rho / pi * E
    }
  }
  return radiance_estimate(maps_.global, estimate_, si.hit.p, si.n_side, si.wo, si.bsdf, &scratch,
                           radius);
}

Color PhotonIntegrator::gather_continue(const SurfaceInteraction& at, Ray ray, Color beta,
                                        Pcg32& rng, uint64_t* rays) const {
  thread_local std::vector<PhotonNeighbor> scratch;
  Color sum(0.0);
  Vec3 origin = at.hit.p;  // the last non-specular vertex
  Vec3 prev = origin;
  for (int depth = 0; depth < mc_.max_depth; ++depth) {
    const std::optional<Hit> hit = mc_.accel->intersect(ray);
    ++*rays;
    if (!hit) break;
    const SurfaceInteraction si(*scene_, *hit, -ray.direction);
    beta *= si.transmittance(glm::length(hit->p - prev));
    if (si.bsdf.is_black() || is_black(beta)) break;
    if (si.bsdf.is_delta_only()) {
      // Through specular surfaces to the next non-specular one; emission found on the way is
      // L S* D E, which light sampling and the caustic map already count. The dipole's light
      // leaving a translucent surface is in no map and no light sample: it counts here.
      if (!dipole_.empty()) sum += beta * dipole_.exit_radiance(si, rng);
      const std::optional<BsdfBounce> b = si.sample_bsdf(rng);
      if (!b) break;
      beta *= b->weight;
      prev = hit->p;
      ray = si.spawn(b->sample.wi);
      continue;
    }
    double radius = 0.0;
    const Color map = global_radiance(si, &radius);
    // A gather ray that ends closer to its origin than short_ray_ radii of the estimate would
    // show the estimate's blur and its boundary bias directly (corners, contact shadows): there
    // the radiance is computed one bounce further instead, as direct light, the caustic map and
    // one BSDF-sampled continuation read the same way (Jensen 2001 chapter 9's accurate
    // evaluation of close surfaces; Christensen 2000, "Faster photon map global illumination").
    // The three partition L (S|D)* D at this surface as the global map does.
    if (!(glm::length(hit->p - origin) < short_ray_ * radius) || depth + 1 >= mc_.max_depth) {
      sum += beta * map;
      break;
    }
    const std::optional<DirectLight> d =
        si.sample_direct(*mc_.accel, *mc_.lights, rng, DirectStrategy::kLight, rays);
    if (d) sum += beta * d->f * d->li * (d->cos_i / d->pdf);
    sum += beta * radiance_estimate(maps_.caustic, estimate_, si.hit.p, si.n_side, si.wo, si.bsdf,
                                    &scratch);
    const std::optional<BsdfBounce> b = si.sample_bsdf(rng);
    if (!b) break;
    beta *= b->weight;
    // Russian roulette on the continuation's throughput, as pbrt 4e's path integrator does.
    const double q = std::min(1.0, std::max(beta.r, std::max(beta.g, beta.b)));
    if (!(q > 0.0) || rng.next_float01() >= q) break;
    beta /= q;
    origin = prev = hit->p;
    ray = si.spawn(b->sample.wi);
  }
  return sum;
}

Color PhotonIntegrator::gather(const VisiblePoint& v, Pcg32& rng, uint64_t* rays,
                               Color* lpe_out) const {
  const EyeChain eye{lpe_.automaton.get(), v.specular_bounces};
  thread_local std::vector<PhotonNeighbor> scratch;
  Color sum(0.0);
  const double inv_n = 1.0 / static_cast<double>(gather_rays_);
  for (int i = 0; i < gather_rays_; ++i) {
    const std::optional<BsdfBounce> first = v.si.sample_bsdf(rng);
    if (!first) continue;
    const BsdfSample& bs = first->sample;
    Color beta = first->weight;
    if (!lpe_out) {
      sum += gather_continue(v.si, v.si.spawn(bs.wi), beta, rng, rays);
      continue;
    }
    // Through specular surfaces to the next non-specular one; emission found on the way is
    // L S* D E, which light sampling and the caustic map already count.
    Ray ray = v.si.spawn(bs.wi);
    Vec3 prev = v.si.hit.p;
    int chain = 0;  // specular bounces between the two non-specular surfaces
    for (int depth = 0; depth < mc_.max_depth; ++depth) {
      const std::optional<Hit> hit = mc_.accel->intersect(ray);
      ++*rays;
      if (!hit) break;
      const SurfaceInteraction si(*scene_, *hit, -ray.direction);
      beta *= si.transmittance(glm::length(hit->p - prev));
      if (si.bsdf.is_black()) break;
      if (!si.bsdf.is_delta_only()) {
        // Per photon: its state, this surface's lobe, the chain, the first surface's lobe (the
        // gather direction's share of each), the eye chain.
        const BsdfLobes first_lobes = lobes_of(v.si.bsdf, v.si.wo, bs.wi, bs.f);
        // The chain's own weight (specular bounces, absorption): beta without the first
        // vertex's f |cos| / pdf, which is split by lobe instead.
        Color chain_beta(0.0);
        for (int c = 0; c < 3; ++c)
          if (bs.f[c] > 0.0) chain_beta[c] = beta[c] / (bs.f[c] * first->cos_over_pdf);
        for_each_estimate_photon(maps_.global, estimate_, si.hit.p, si.n_side, &scratch,
                                 [&](const Photon& ph, double w) {
                                   const Vec3 wi(ph.wi);
                                   const Color f = si.bsdf.eval(si.wo, wi);
                                   const Color light = f * Color(ph.power) * w;
                                   sum += beta * light;
                                   const BsdfLobes second = lobes_of(si.bsdf, si.wo, wi, f);
                                   for (int l2 = 0; l2 < 2; ++l2) {
                                     const Color& part2 = l2 == 0 ? second.diffuse : second.glossy;
                                     if (is_black(part2)) continue;
                                     EyeChain::State s = lpe_.automaton->step(
                                         ph.state,
                                         l2 == 0 ? lpe::Event::kDiffuse : lpe::Event::kGlossy);
                                     for (int k = 0; k < chain; ++k)
                                       s = lpe_.automaton->step(s, lpe::Event::kSpecular);
                                     eye.add_lobes(s, first_lobes,
                                                   v.beta * chain_beta * first->cos_over_pdf *
                                                       part2 * Color(ph.power) * (w * inv_n),
                                                   lpe_out);
                                   }
                                 });
        break;
      }
      const std::optional<BsdfBounce> b = si.sample_bsdf(rng);
      if (!b) break;
      beta *= b->weight;
      ++chain;
      prev = hit->p;
      ray = si.spawn(b->sample.wi);
    }
  }
  return sum * inv_n;
}

PhotonIntegrator::Parts PhotonIntegrator::radiance(const Ray& ray, Pcg32& rng, uint64_t* rays,
                                                   Color* lpe_out) const {
  Parts parts;
  if (media_active_) {
    parts.indirect = walk_media(ray, media_.camera_medium(), Color(1.0), true, 0, rng, rays);
    return parts;
  }
  if (!lpe_.automaton) lpe_out = nullptr;
  EyeChain eye{lpe_.automaton.get(), 0};
  const EmissionCallback on_emission = [&](int bounces, const Color& le) {
    eye.specular = bounces;
    eye.add(eye.light(), le, lpe_out);
  };
  const std::optional<VisiblePoint> v =
      trace_to_visible_point(*scene_, *mc_.accel, *mc_.lights, ray, rng, mc_.max_depth,
                             &parts.emitted, rays, lpe_out ? &on_emission : nullptr, &dipole_);
  if (!v) return parts;
  const SurfaceInteraction& si = v->si;
  eye.specular = v->specular_bounces;
  thread_local std::vector<PhotonNeighbor> scratch;
  // The light reflected at v by photons of `map`: beauty into *out, layers by photon state.
  const auto estimate = [&](const PhotonMap& map, Color* out) {
    if (!lpe_out) {
      *out = v->beta *
             radiance_estimate(map, estimate_, si.hit.p, si.n_side, si.wo, si.bsdf, &scratch);
      return;
    }
    for_each_estimate_photon(
        map, estimate_, si.hit.p, si.n_side, &scratch, [&](const Photon& ph, double w) {
          const Vec3 wi(ph.wi);
          const Color f = si.bsdf.eval(si.wo, wi);
          const Color scale = v->beta * Color(ph.power) * w;
          *out += f * scale;
          eye.add_lobes(ph.state, lobes_of(si.bsdf, si.wo, wi, f), scale, lpe_out);
        });
  };
  if (direct_visualisation_) {
    estimate(maps_.global, &parts.indirect);
    return parts;
  }
  // render.max_depth counts bounces as for `path`: 1 is direct light, 2 adds caustics and
  // one indirect bounce.
  if (mc_.max_depth < 1) return parts;
  const BsdfLobes direct = direct_lighting(*mc_.accel, *mc_.lights, *v, rng, rays);
  parts.direct = v->beta * direct.sum();
  if (lpe_out) eye.add_lobes(eye.light(), direct, v->beta, lpe_out);
  if (mc_.max_depth < 2) return parts;
  estimate(maps_.caustic, &parts.caustic);
  parts.indirect = v->beta * gather(*v, rng, rays, lpe_out);
  return parts;
}

void PhotonIntegrator::render(Film& film, RenderControl& control) {
  PixelDriverOptions o("photon", *mc_.camera, scene_->render.seed);
  o.expressions = &lpe_;
  render_pixels(film, control, o, [&](const Ray& ray, PixelSample& s) {
    return radiance(ray, s.rng, s.rays, s.lpe).sum();
  });
}

}  // namespace candela
