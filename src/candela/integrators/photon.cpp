#include "candela/integrators/photon.h"

#include <array>
#include <limits>

#include "candela/core/log.h"
#include "candela/core/parallel.h"
#include "candela/render/render_loop.h"

namespace candela {

std::vector<SettingSpec> photon_settings_schema() {
  return {
      number_setting("count", 200000, 0, 1e9, "photons emitted for the global map", true),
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
                   "precompute irradiance at a quarter of the global photons (Christensen 1999) "
                   "and read it at Lambertian gather hits"),
      choice_setting("mode", "final_gather", {"final_gather", "direct_visualisation"},
                     "final_gather: direct + caustic map + final gathering; "
                     "direct_visualisation: the global map's estimate at the first hit"),
  };
}

namespace {

bool lambert_only(const Bsdf& bsdf) {
  return bsdf.flags() == (kBsdfDiffuse | kBsdfReflection);
}

// Christensen 1999: irradiance estimated at every 4th global photon, stored as a photon whose
// power is E, for a nearest-neighbour lookup at gather hits.
PhotonMap precompute_irradiance(const PhotonMap& global, const EstimateOptions& options) {
  const size_t n = (global.size() + 3) / 4;
  std::vector<Photon> out(n);
  parallel_for(static_cast<int>((n + 4095) / 4096), [&](int chunk) {
    std::vector<PhotonNeighbor> scratch;
    const size_t end = std::min(n, static_cast<size_t>(chunk + 1) * 4096);
    for (size_t i = static_cast<size_t>(chunk) * 4096; i < end; ++i) {
      const Photon& p = global[4 * i];
      out[i] = p;
      out[i].wi = p.n;
      out[i].power =
          glm::vec3(irradiance_estimate(global, options, Vec3(p.p), Vec3(p.n), &scratch));
    }
  });
  return PhotonMap(std::move(out));
}

}  // namespace

void PhotonIntegrator::prepare(const Scene& scene) {
  scene_ = &scene;
  accel_ = std::make_unique<Accel>(scene);
  camera_ = std::make_unique<Camera>(scene.camera);
  lights_ = std::make_unique<LightSampler>(scene, accel_->bounds());
  const int max_depth = scene.render.max_depth.value_or(16);
  max_depth_ = max_depth < 0 ? std::numeric_limits<int>::max() : max_depth;
  const Bounds3& b = accel_->bounds();
  double scene_radius = b.empty() ? 1.0 : 0.5 * glm::length(b.hi - b.lo);
  if (!(scene_radius > 0.0) || !std::isfinite(scene_radius)) scene_radius = 1.0;

  estimate_.k = static_cast<int>(setting_number(scene, "photon", "k"));
  estimate_.max_radius = setting_number(scene, "photon", "max_radius");
  if (estimate_.max_radius == 0.0) estimate_.max_radius = 0.02 * scene_radius;
  estimate_.filter = parse_photon_filter(setting_string(scene, "photon", "filter"));
  estimate_.cone_k = setting_number(scene, "photon", "cone_k");
  gather_rays_ = static_cast<int>(setting_number(scene, "photon", "gather_rays"));
  irradiance_cache_ = setting_bool(scene, "photon", "irradiance_cache");
  direct_visualisation_ = setting_string(scene, "photon", "mode") == "direct_visualisation";

  PhotonMapOptions o;
  o.global_photons = static_cast<uint64_t>(setting_number(scene, "photon", "count"));
  o.caustic_photons = static_cast<uint64_t>(setting_number(scene, "photon", "caustic_count"));
  o.max_depth = max_depth_;
  o.seed = scene.render.seed;
  if (lights_->empty()) log_warning("photon: the scene has no lights; the image will be black");
  maps_ = build_photon_maps(PhotonContext{scene, *accel_, *lights_}, o);
  log_info(
      "photon: {} global photons stored from {} emitted, {} caustic from {}; traced in {:.2f} s, "
      "kd-trees built in {:.2f} s",
      maps_.global.size(), maps_.global_emitted, maps_.caustic.size(), maps_.caustic_emitted,
      maps_.trace_s, maps_.build_s);
  irradiance_ = PhotonMap();
  if (irradiance_cache_ && !direct_visualisation_ && !maps_.global.empty())
    irradiance_ = precompute_irradiance(maps_.global, estimate_);
}

Color PhotonIntegrator::global_radiance(const Hit& hit, const Vec3& wo, const Bsdf& bsdf) const {
  thread_local std::vector<PhotonNeighbor> scratch;
  const Vec3 n_side = hit.front_face ? hit.n_geo : -hit.n_geo;
  if (irradiance_cache_ && !irradiance_.empty() && lambert_only(bsdf)) {
    // The nearest precomputed irradiance on a surface facing the same way.
    irradiance_.nearest(hit.p, 8, estimate_.max_radius, &scratch);
    for (const PhotonNeighbor& nb : scratch) {
      const Photon& p = irradiance_[nb.index];
      if (glm::dot(Vec3(p.n), n_side) >= estimate_.normal_cos)
        return bsdf.eval(wo, n_side) * Color(p.power);  // rho / pi * E
    }
  }
  return radiance_estimate(maps_.global, estimate_, hit.p, n_side, wo, bsdf, &scratch);
}

Color PhotonIntegrator::gather(const VisiblePoint& v, Pcg32& rng, uint64_t* rays) const {
  Color sum(0.0);
  for (int i = 0; i < gather_rays_; ++i) {
    const double u_lobe = rng.next_float01();
    const Vec2 u(rng.next_float01(), rng.next_float01());
    const std::optional<BsdfSample> bs = v.bsdf->sample(v.wo, u_lobe, u);
    if (!bs || bs->pdf <= 0.0 || is_black(bs->f)) continue;
    Color beta = bs->f * (std::abs(glm::dot(bs->wi, v.hit.n_shading)) / bs->pdf);
    // Through specular surfaces to the next non-specular one; emission found on the way is
    // L S* D E, which light sampling and the caustic map already count.
    Ray ray = spawn_ray(v.hit.p, v.hit.n_geo, bs->wi);
    Vec3 prev = v.hit.p;
    for (int depth = 0; depth < max_depth_; ++depth) {
      const std::optional<Hit> hit = accel_->intersect(ray);
      ++*rays;
      if (!hit) break;
      const Material& m = scene_->materials[hit->material];
      beta *= segment_transmittance(m, hit->front_face, glm::length(hit->p - prev));
      const Bsdf bsdf(m, *scene_, hit->uv, hit->n_shading, hit->front_face);
      if (bsdf.is_black()) break;
      const Vec3 wo = -ray.direction;
      if (!bsdf.is_delta_only()) {
        sum += beta * global_radiance(*hit, wo, bsdf);
        break;
      }
      const std::optional<BsdfSample> s =
          bsdf.sample(wo, rng.next_float01(), Vec2(rng.next_float01(), rng.next_float01()));
      if (!s || s->pdf <= 0.0 || is_black(s->f)) break;
      beta *= s->f * (std::abs(glm::dot(s->wi, hit->n_shading)) / s->pdf);
      prev = hit->p;
      ray = spawn_ray(hit->p, hit->n_geo, s->wi);
    }
  }
  return sum / static_cast<double>(gather_rays_);
}

PhotonIntegrator::Parts PhotonIntegrator::radiance(const Ray& ray, Pcg32& rng,
                                                   uint64_t* rays) const {
  Parts parts;
  const std::optional<VisiblePoint> v = trace_to_visible_point(*scene_, *accel_, *lights_, ray, rng,
                                                               max_depth_, &parts.emitted, rays);
  if (!v) return parts;
  thread_local std::vector<PhotonNeighbor> scratch;
  if (direct_visualisation_) {
    parts.indirect = v->beta * radiance_estimate(maps_.global, estimate_, v->hit.p, v->n_side,
                                                 v->wo, *v->bsdf, &scratch);
    return parts;
  }
  parts.direct = v->beta * direct_lighting(*scene_, *accel_, *lights_, *v, rng, rays);
  parts.caustic = v->beta * radiance_estimate(maps_.caustic, estimate_, v->hit.p, v->n_side, v->wo,
                                              *v->bsdf, &scratch);
  if (max_depth_ >= 2) parts.indirect = v->beta * gather(*v, rng, rays);
  return parts;
}

void PhotonIntegrator::render(Film& film, RenderControl& control) {
  const int width = film.width();
  const uint64_t seed = scene_->render.seed;
  run_tiled_passes(film, control, [&](const Tile& tile, int pass) {
    uint64_t rays = 0;
    for (int y = tile.y0; y < tile.y1; ++y)
      for (int x = tile.x0; x < tile.x1; ++x) {
        Pcg32 rng;
        const Ray ray = progressive_camera_ray(*camera_, seed, x, y, width, pass, &rng);
        Color L = radiance(ray, rng, &rays).sum();
        if (!is_finite(L)) L = Color(0.0);
        film.add_sample(x, y, L);
      }
    control.rays_traced += rays;
  });
}

}  // namespace candela
