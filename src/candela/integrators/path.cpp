#include "candela/integrators/path.h"

#include <cmath>
#include <limits>

#include "candela/core/log.h"
#include "candela/core/rng.h"
#include "candela/core/sampling.h"
#include "candela/materials/bsdf.h"
#include "candela/render/render_loop.h"

namespace candela {

std::vector<SettingSpec> path_settings_schema() {
  return {
      number_setting("rr_depth", 3, 0, 1 << 20,
                     "bounces before Russian roulette may end a path (survival probability = "
                     "the path throughput's largest channel, at most 1)",
                     true),
      choice_setting("strategy", "mis", {"mis", "light", "bsdf"},
                     "mis: light sampling and BSDF sampling combined by the power heuristic; "
                     "light: light sampling only (emission found by BSDF rays counts only after "
                     "delta bounces); bsdf: BSDF sampling only (delta lights still by light "
                     "sampling). All three converge to the same image"),
      bool_setting("aovs", true,
                   "write albedo, normal and depth layers (with samples and variance) into EXR "
                   "output"),
  };
}

namespace {

// Veach & Guibas 1995, the power heuristic with beta = 2.
double power_heuristic(double pdf_a, double pdf_b) {
  const double a = pdf_a * pdf_a, b = pdf_b * pdf_b;
  return a + b > 0.0 ? a / (a + b) : 0.0;
}

// Beer-Lambert transmittance of the segment a ray travelled inside an absorbing dielectric:
// a hit on the back side of such a material ends a segment inside it.
Color segment_transmittance(const Material& m, const Hit& hit, double length) {
  if (hit.front_face) return Color(1.0);
  const auto* d = std::get_if<DielectricMaterial>(&m.model);
  if (!d || d->absorption == Color(0.0)) return Color(1.0);
  return glm::exp(-d->absorption * length);
}

}  // namespace

void PathIntegrator::prepare(const Scene& scene) {
  scene_ = &scene;
  accel_ = std::make_unique<Accel>(scene);
  camera_ = std::make_unique<Camera>(scene.camera);
  lights_ = std::make_unique<LightSampler>(scene, accel_->bounds());
  const int max_depth = scene.render.max_depth.value_or(16);
  max_depth_ = max_depth < 0 ? std::numeric_limits<int>::max() : max_depth;
  rr_depth_ = static_cast<int>(setting_number(scene, "path", "rr_depth"));
  const std::string strategy = setting_string(scene, "path", "strategy");
  strategy_ = strategy == "light"  ? Strategy::kLight
              : strategy == "bsdf" ? Strategy::kBsdf
                                   : Strategy::kMis;
  aovs_ = setting_bool(scene, "path", "aovs");
  if (!is_black(scene.ambient) && scene.ambient != Color(0.2))
    log_info("path: the OpenGL ambient term is ignored (interreflection is computed instead)");
  if (lights_->empty()) log_warning("path: the scene has no lights; the image will be black");
  for (const Material& m : scene.materials)
    if (const auto* p = std::get_if<PhongMaterial>(&m.model)) {
      const double s = phong_energy_scale(p->diffuse.value, p->specular.value);
      if (s < 1.0)
        log_warning(
            "path: material '{}' has diffuse + specular > 1 in a channel; both are scaled by "
            "{:.4g} to conserve energy",
            m.name, s);
    }
}

Color PathIntegrator::radiance(const Ray& camera_ray, Pcg32& rng, uint64_t* rays,
                               AovSample* aov) const {
  const Scene& scene = *scene_;
  Color L(0.0), beta(1.0);
  Ray ray = camera_ray;
  Vec3 prev_p = ray.origin;       // the previous vertex
  Vec3 prev_side(0.0);            // its normal on the side the path arrived from (see below)
  double prev_pdf = 0.0;          // solid-angle pdf of the BSDF sample that made `ray`
  std::optional<Bsdf> prev_bsdf;  // the BSDF there, and the direction towards the viewer
  Vec3 prev_wo(0.0);
  bool prev_delta = true;  // the camera ray counts as a delta event: emission is taken fully
  double eta_scale = 1.0;  // product of eta^2 over transmissions (pbrt 4e section 14.1.3)
  const bool use_light = strategy_ != Strategy::kBsdf;
  const bool use_bsdf_emission = strategy_ != Strategy::kLight;

  for (int depth = 0;; ++depth) {
    const std::optional<Hit> hit = accel_->intersect(ray);
    ++*rays;
    if (!hit) {
      if (lights_->has_environment()) {
        const Color le = lights_->environment_radiance(ray.direction);
        if (prev_delta) {
          L += beta * le;
        } else if (use_bsdf_emission) {
          const double w =
              use_light ? power_heuristic(prev_pdf, lights_->pdf_environment(ray.direction)) : 1.0;
          L += beta * le * w;
        }
      }
      break;
    }
    const Material& material = scene.materials[hit->material];
    const Vec3 wo = -ray.direction;
    beta *= segment_transmittance(material, *hit, glm::length(hit->p - prev_p));

    const Color le = emitted_radiance(material, hit->n_geo, wo);
    if (!is_black(le)) {
      if (prev_delta) {
        L += beta * le;
      } else if (use_bsdf_emission) {
        double w = 1.0;
        if (use_light) {
          // Both MIS weights are the same function of the point on the light, evaluated from
          // the previous vertex, so they sum to 1 exactly (Veach 1997 section 9.2: any such
          // partition keeps the estimator unbiased). The BSDF's pdf is re-evaluated towards the
          // hit rather than reused: the ray left from an origin pushed off the surface, and its
          // direction differs from prev_p -> hit by O(epsilon / distance).
          const Vec3 d = hit->p - prev_p;
          const double len = glm::length(d);
          const double pdf_bsdf = len > 0.0 ? prev_bsdf->pdf(prev_wo, d / len) : prev_pdf;
          w = power_heuristic(
              pdf_bsdf, lights_->pdf_shape(prev_p, hit->shape, hit->p, hit->n_geo, prev_side));
        }
        L += beta * le * w;
      }
    }

    const Bsdf bsdf(material, scene, hit->uv, hit->n_shading, hit->front_face);
    if (depth == 0 && aov) {
      aov->hit = true;
      aov->depth = hit->t;
      aov->normal = hit->front_face ? hit->n_shading : -hit->n_shading;
      aov->albedo = bsdf.albedo(wo, 16);
    }
    if (depth >= max_depth_ || bsdf.is_black()) break;

    // Next-event estimation: one light, picked by power (pbrt 4e section 13.4 SampleLd).
    // `side`: the geometric normal on the side the ray arrived on, where shadow rays leave, so
    // that a point on an emissive sphere is unambiguously inside or outside it.
    const Vec3 n = hit->n_shading;
    const Vec3 side = hit->front_face ? hit->n_geo : -hit->n_geo;
    const double u_pick = rng.next_float01();
    const Vec2 u_light(rng.next_float01(), rng.next_float01());
    if (!bsdf.is_delta_only() && (use_light || strategy_ == Strategy::kBsdf)) {
      if (const auto ls = lights_->sample(hit->p, u_pick, u_light, side);
          ls && ls->pdf > 0.0 && !is_black(ls->li) && (use_light || ls->delta)) {
        const Color f = bsdf.eval(wo, ls->wi) * std::abs(glm::dot(ls->wi, n));
        if (!is_black(f)) {
          const Ray shadow = ls->infinite ? spawn_ray(hit->p, hit->n_geo, ls->wi)
                                          : shadow_ray_to(hit->p, hit->n_geo, ls->p_light);
          ++*rays;
          if (!accel_->occluded(shadow)) {
            const double w = ls->delta || !use_bsdf_emission
                                 ? 1.0
                                 : power_heuristic(ls->pdf, bsdf.pdf(wo, ls->wi));
            L += beta * f * ls->li * (w / ls->pdf);
          }
        }
      }
    }

    // BSDF sampling: the next vertex.
    const double u_lobe = rng.next_float01();
    const Vec2 u_dir(rng.next_float01(), rng.next_float01());
    const std::optional<BsdfSample> bs = bsdf.sample(wo, u_lobe, u_dir);
    if (!bs || bs->pdf <= 0.0 || is_black(bs->f)) break;
    beta *= bs->f * (std::abs(glm::dot(bs->wi, n)) / bs->pdf);
    if (bs->is_transmission()) eta_scale *= bs->eta * bs->eta;
    prev_delta = bs->is_delta();
    prev_pdf = bs->pdf;
    prev_p = hit->p;
    prev_side = side;
    prev_bsdf = bsdf;
    prev_wo = wo;
    ray = spawn_ray(hit->p, hit->n_geo, bs->wi);

    // Russian roulette on the throughput without the radiance scaling of refraction.
    const Color rr_beta = beta * eta_scale;
    const double m = std::max(rr_beta.r, std::max(rr_beta.g, rr_beta.b));
    if (depth + 1 >= rr_depth_ && m < 1.0) {
      const double q = std::max(0.0, 1.0 - m);
      if (rng.next_float01() < q) break;
      beta /= 1.0 - q;
    }
    if (is_black(beta)) break;
  }
  return L;
}

void PathIntegrator::render(Film& film, RenderControl& control) {
  const int width = film.width();
  const uint64_t seed = scene_->render.seed;
  if (aovs_) film.enable_aovs();
  std::atomic<uint64_t> invalid{0};
  run_tiled_passes(film, control, [&](const Tile& tile, int pass) {
    uint64_t rays = 0, bad = 0;
    for (int y = tile.y0; y < tile.y1; ++y)
      for (int x = tile.x0; x < tile.x1; ++x) {
        const uint64_t ps = pixel_seed(seed, x, y, width);
        // Pixel position: an Owen-scrambled (0,2)-sequence, stratified at every pass count;
        // the rest of the path from a PCG stream of its own per (pixel, pass).
        const Vec2 u = sobol_owen_2d(static_cast<uint32_t>(pass), static_cast<uint32_t>(ps));
        Pcg32 rng(hash_combine(ps, static_cast<uint64_t>(pass)), ps);
        const Vec2 lens(rng.next_float01(), rng.next_float01());
        const Ray ray = camera_->generate_ray(x + u.x, y + u.y, lens);
        AovSample aov;
        Color L = radiance(ray, rng, &rays, aovs_ ? &aov : nullptr);
        if (!is_finite(L) || L.r < 0.0 || L.g < 0.0 || L.b < 0.0) {
          ++bad;  // never written into the image: counted and replaced by black
          L = Color(0.0);
        }
        film.add_sample(x, y, L);
        if (aovs_) film.add_aov(x, y, aov);
      }
    control.rays_traced += rays;
    if (bad) invalid += bad;
  });
  invalid_samples_ = invalid.load();
  if (invalid_samples_)
    log_warning("path: {} sample(s) were NaN, infinite or negative; they were replaced by black",
                invalid_samples_);
}

}  // namespace candela
