#include "candela/integrators/path.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>

#include "candela/core/log.h"
#include "candela/core/rng.h"
#include "candela/core/sampling.h"
#include "candela/integrators/lpe_setup.h"
#include "candela/integrators/monte_carlo_setup.h"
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

}  // namespace

// The light path expression bookkeeping of one path (docs/LPE.md): the path's throughput split
// by the automaton state its events lead to. A vertex with a diffuse and a glossy lobe splits
// each part in two (f = f_D + f_G, both weighted by the same f/pdf sample), so that every
// expression's layer is an unbiased estimate of exactly its paths and disjoint expressions sum
// to the image. Parts in the same state are merged; parts in the dead state are dropped.
class PathIntegrator::Labels {
 public:
  using State = lpe::Automaton::State;
  Labels(const lpe::Automaton& automaton, Color* out) : a_(automaton), out_(out) {
    parts_.clear();
    const State s = a_.step(a_.start(), lpe::Event::kEye);
    if (s != lpe::Automaton::kDead) parts_.push_back({s, Color(1.0)});
  }
  bool empty() const { return parts_.empty(); }
  // Light reached right after the events so far, times `factor`.
  void light(const Color& factor) {
    for (const Part& p : parts_) add(a_.step(p.state, lpe::Event::kLight), p.beta * factor);
  }
  // Light reached through this vertex's lobes (next-event estimation): lobe f times `factor`.
  void light_through(const BsdfLobes& lobes, const Color& factor) {
    for (const Part& p : parts_) {
      if (!is_black(lobes.diffuse))
        add(a_.step(a_.step(p.state, lpe::Event::kDiffuse), lpe::Event::kLight),
            p.beta * lobes.diffuse * factor);
      if (!is_black(lobes.glossy))
        add(a_.step(a_.step(p.state, lpe::Event::kGlossy), lpe::Event::kLight),
            p.beta * lobes.glossy * factor);
    }
  }
  // A delta bounce of weight f |cos| / pdf.
  void specular(const Color& weight) {
    next_.clear();
    for (const Part& p : parts_) push(a_.step(p.state, lpe::Event::kSpecular), p.beta * weight);
    parts_.swap(next_);
  }
  // A non-delta bounce: the lobes of f at the sampled direction, times |cos| / pdf.
  void scatter(const BsdfLobes& lobes, double cos_over_pdf) {
    next_.clear();
    for (const Part& p : parts_) {
      if (!is_black(lobes.diffuse))
        push(a_.step(p.state, lpe::Event::kDiffuse), p.beta * lobes.diffuse * cos_over_pdf);
      if (!is_black(lobes.glossy))
        push(a_.step(p.state, lpe::Event::kGlossy), p.beta * lobes.glossy * cos_over_pdf);
    }
    parts_.swap(next_);
  }
  void scale(const Color& s) {
    for (Part& p : parts_) p.beta *= s;
  }

 private:
  struct Part {
    State state;
    Color beta;
  };
  void add(State s, const Color& c) {
    for (uint64_t m = a_.accepting(s); m != 0; m &= m - 1) out_[std::countr_zero(m)] += c;
  }
  void push(State s, const Color& beta) {
    if (s == lpe::Automaton::kDead) return;
    for (Part& p : next_)
      if (p.state == s) {
        p.beta += beta;
        return;
      }
    next_.push_back({s, beta});
  }
  const lpe::Automaton& a_;
  Color* out_;
  // Reused by each thread's paths, so that labelled paths allocate nothing once warm.
  static thread_local std::vector<Part> parts_, next_;
};

thread_local std::vector<PathIntegrator::Labels::Part> PathIntegrator::Labels::parts_;
thread_local std::vector<PathIntegrator::Labels::Part> PathIntegrator::Labels::next_;

void PathIntegrator::prepare(const Scene& scene) {
  scene_ = &scene;
  prepare_monte_carlo(scene, &accel_, &camera_, &lights_, &max_depth_);
  rr_depth_ = static_cast<int>(setting_number(scene, "path", "rr_depth"));
  const std::string strategy = setting_string(scene, "path", "strategy");
  strategy_ = strategy == "light"  ? Strategy::kLight
              : strategy == "bsdf" ? Strategy::kBsdf
                                   : Strategy::kMis;
  aovs_ = setting_bool(scene, "path", "aovs");
  // Light path expressions: one automaton for every --lpe layer, then --paths (the last bit).
  RenderExpressions expressions =
      compile_render_expressions(scene, lpe::Automaton::Direction::kEyeToLight);
  automaton_ = std::move(expressions.automaton);
  layer_count_ = expressions.layer_count;
  filter_paths_ = expressions.filter_paths;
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

Color PathIntegrator::radiance(const Ray& camera_ray, Pcg32& rng, uint64_t* rays, AovSample* aov,
                               Color* lpe_out) const {
  const Scene& scene = *scene_;
  std::optional<Labels> labels;
  if (automaton_ && lpe_out) labels.emplace(*automaton_, lpe_out);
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
          if (labels) labels->light(le);
        } else if (use_bsdf_emission) {
          const double w =
              use_light ? power_heuristic(prev_pdf, lights_->pdf_environment(ray.direction)) : 1.0;
          L += beta * le * w;
          if (labels) labels->light(le * w);
        }
      }
      break;
    }
    const Material& material = scene.materials[hit->material];
    const Vec3 wo = -ray.direction;
    const Color transmittance =
        segment_transmittance(material, hit->front_face, glm::length(hit->p - prev_p));
    beta *= transmittance;
    if (labels) labels->scale(transmittance);

    const Color le = emitted_radiance(material, hit->n_geo, wo);
    if (!is_black(le)) {
      if (prev_delta) {
        L += beta * le;
        if (labels) labels->light(le);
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
        if (labels) labels->light(le * w);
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
    if (labels && labels->empty() && filter_paths_) break;  // nothing left that could count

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
        const double cos_i = std::abs(glm::dot(ls->wi, n));
        const Color f_bsdf = bsdf.eval(wo, ls->wi);
        const Color f = f_bsdf * cos_i;
        if (!is_black(f)) {
          const Ray shadow = ls->infinite ? spawn_ray(hit->p, hit->n_geo, ls->wi)
                                          : shadow_ray_to(hit->p, hit->n_geo, ls->p_light);
          ++*rays;
          if (!accel_->occluded(shadow)) {
            const double w = ls->delta || !use_bsdf_emission
                                 ? 1.0
                                 : power_heuristic(ls->pdf, bsdf.pdf(wo, ls->wi));
            L += beta * f * ls->li * (w / ls->pdf);
            if (labels)
              labels->light_through(lobes_of(bsdf, wo, ls->wi, f_bsdf),
                                    ls->li * (cos_i * w / ls->pdf));
          }
        }
      }
    }

    // BSDF sampling: the next vertex.
    const double u_lobe = rng.next_float01();
    const Vec2 u_dir(rng.next_float01(), rng.next_float01());
    const std::optional<BsdfSample> bs = bsdf.sample(wo, u_lobe, u_dir);
    if (!bs || bs->pdf <= 0.0 || is_black(bs->f)) break;
    const double cos_over_pdf = std::abs(glm::dot(bs->wi, n)) / bs->pdf;
    beta *= bs->f * cos_over_pdf;
    if (labels) {
      if (bs->is_delta())
        labels->specular(bs->f * cos_over_pdf);
      else
        labels->scatter(lobes_of(bsdf, wo, bs->wi, bs->f), cos_over_pdf);
    }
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
      if (labels) labels->scale(Color(1.0 / (1.0 - q)));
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
        Pcg32 rng;
        const Ray ray = progressive_camera_ray(*camera_, seed, x, y, width, pass, &rng);
        AovSample aov;
        std::array<Color, lpe::Automaton::kMaxExpressions> lpe_out;
        if (automaton_) lpe_out.fill(Color(0.0));
        Color L = radiance(ray, rng, &rays, aovs_ ? &aov : nullptr,
                           automaton_ ? lpe_out.data() : nullptr);
        if (filter_paths_) L = lpe_out[layer_count_];  // --paths: only the matching paths
        const auto valid = [](const Color& c) {
          return is_finite(c) && c.r >= 0.0 && c.g >= 0.0 && c.b >= 0.0;
        };
        bool ok = valid(L);
        for (size_t i = 0; i < layer_count_; ++i) ok = ok && valid(lpe_out[i]);
        if (!ok) {
          ++bad;  // never written into the image: counted and replaced by black
          L = Color(0.0);
          lpe_out.fill(Color(0.0));
        }
        film.add_sample(x, y, L);
        for (size_t i = 0; i < layer_count_; ++i) film.add_layer_sample(x, y, i, lpe_out[i]);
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
