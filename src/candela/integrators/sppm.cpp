#include "candela/integrators/sppm.h"
#include "candela/integrators/dipole_settings.h"
#include "candela/media/subsurface_support.h"
#include "candela/photon/density_estimate.h"
#include "candela/photon/dipole_indirect.h"

#include <array>
#include <limits>

#include "candela/core/error.h"
#include "candela/core/log.h"
#include "candela/core/memory_budget.h"
#include "candela/core/parallel.h"
#include "candela/integrators/monte_carlo_setup.h"
#include "candela/integrators/opengl_fog.h"
#include "candela/photon/photon_tracer.h"
#include "candela/photon/point_grid.h"
#include "candela/photon/volume_photon_tracer.h"
#include "candela/render/lpe_tracker.h"
#include "candela/render/pixel_driver.h"

namespace candela {

std::vector<SettingSpec> sppm_settings_schema() {
  std::vector<SettingSpec> s = {
      number_setting("photons", 100000, 1, 1e9, "photons emitted per pass", true),
      number_setting("radius", 0, 0, kInfinity,
                     "initial gathering radius in scene units; 0: 1 % of the scene's "
                     "bounding-sphere radius"),
      number_setting("volume_radius", 0, 0, kInfinity,
                     "initial gathering radius of volume visible points (participating media) in "
                     "scene units; 0: 2 % of the scene's bounding-sphere radius"),
      number_setting("alpha", 2.0 / 3.0, 1e-3, 1,
                     "fraction of a pass's photons kept by the radius reduction (Hachisuka & "
                     "Jensen 2009): smaller shrinks the radius faster"),
  };
  for (SettingSpec& d : dipole_settings_schema()) s.push_back(std::move(d));
  return s;
}

void SppmIntegrator::prepare(const Scene& scene) {
  scene_ = &scene;
  mc_.prepare(scene);
  note_fog_ignored(scene, "sppm");
  require_random_walk_subsurface(scene, "sppm", true);
  media_.prepare(scene, *mc_.accel);
  media_active_ = has_participating_media(scene, media_);
  photons_per_pass_ = static_cast<uint64_t>(setting_number(scene, "sppm", "photons"));
  alpha_ = setting_number(scene, "sppm", "alpha");
  initial_radius_ = setting_number(scene, "sppm", "radius");
  if (initial_radius_ == 0.0) initial_radius_ = 0.01 * bounding_sphere_radius(mc_.accel->bounds());
  // Volume visible points gather in a ball, whose expected photon count grows as r^3 rather
  // than r^2: twice the surface fraction (docs/INTEGRATORS.md, sppm, "Media").
  initial_volume_radius_ = setting_number(scene, "sppm", "volume_radius");
  if (initial_volume_radius_ == 0.0)
    initial_volume_radius_ = 0.02 * bounding_sphere_radius(mc_.accel->bounds());
  lpe_ = compile_render_expressions(scene, lpe::Automaton::Direction::kLightToEye);
  if (media_active_ && lpe_.automaton)
    throw InputError(
        "sppm: light path expressions (--paths, --lpe) are not supported in scenes with "
        "participating media yet (no V event in photon paths)");
  expressions_ = lpe_.expressions.size();
  {
    // A pass keeps one contribution (pixel, expression, f Phi: 32 bytes, photon_pass) per photon
    // event within a visible point's radius; at least one per photon is counted (more where
    // visible points overlap: a lower bound). Per pixel: its state, the pass estimate, the
    // photon pass's centre, radius and grid entry, and the expressions' sums.
    const double pixels = static_cast<double>(scene.camera.width) * scene.camera.height;
    const double per_pixel = sizeof(PixelState) + sizeof(Color) + sizeof(Vec3) + sizeof(double) +
                             2.0 * sizeof(uint32_t) + 3.0 * sizeof(Color) * expressions_;
    const double per_photon = 2.0 * sizeof(uint32_t) + sizeof(Color);
    require_memory(
        static_cast<double>(photons_per_pass_) * per_photon + pixels * per_pixel,
        setting_location(scene, "sppm", "photons"),
        fmt::format("{} photons per pass and {:.0f} visible points", photons_per_pass_, pixels),
        "lower sppm.photons or the resolution");
  }
  if (mc_.lights->empty()) log_warning("sppm: the scene has no lights; the image will be black");
  if (has_subsurface_dipole(scene)) {
    if (lpe_.automaton)
      throw InputError(
          "sppm: light path expressions (--paths, --lpe) are not supported with the subsurface "
          "method 'dipole' yet (its light carries no path labels)");
    // The dipole's irradiance samples (render/dipole_lighting.h): indirect light from a global
    // photon map of their own (photon/dipole_indirect.h), as `photon` reads its map, k = 100
    // nearest within 2 % of the scene's bounding-sphere radius; the map is dropped after.
    PhotonMapOptions po;
    po.global_photons = std::max<uint64_t>(photons_per_pass_, 200000);
    po.caustic_photons = 0;
    po.max_depth = mc_.max_depth;
    po.global_max_depth = mc_.max_depth - 2;
    po.seed = hash_combine(scene.render.seed, 0xd1b01e);
    const PhotonMaps maps = build_photon_maps(
        PhotonContext{scene, *mc_.accel, *mc_.lights, media_active_ ? &media_ : nullptr}, po);
    EstimateOptions eo;
    eo.max_radius = 0.02 * bounding_sphere_radius(mc_.accel->bounds());
    dipole_.prepare(scene, *mc_.accel, *mc_.lights, dipole_options(scene, "sppm"),
                    [&](const Ray& ray, Pcg32& rng) {
                      thread_local std::vector<PhotonNeighbor> scratch;
                      return dipole_indirect_from_map(
                          scene, *mc_.accel, *mc_.lights, dipole_, mc_.max_depth, ray, rng,
                          [&](const SurfaceInteraction& si) {
                            return radiance_estimate(maps.global, eo, si.hit.p, si.n_side, si.wo,
                                                     si.bsdf, &scratch);
                          });
                    });
  }
}

double SppmIntegrator::radius(int x, int y) const {
  return pixels_[static_cast<size_t>(y) * width_ + x].radius;
}

double SppmIntegrator::volume_radius(int x, int y) const {
  return pixels_[static_cast<size_t>(y) * width_ + x].v_radius;
}

void SppmIntegrator::camera_pass(int pass, RenderControl& control) {
  PixelDriverOptions o("sppm", *mc_.camera, scene_->render.seed);
  std::atomic<uint64_t> invalid{0};
  for_each_camera_sample(
      o, width_, height_, pass, control.spp, control, [&](const Ray& ray, PixelSample& s) {
        const size_t index = static_cast<size_t>(s.y) * width_ + s.x;
        PixelState& px = pixels_[index];
        Color L(0.0);
        Color* out = expressions_ ? &lpe_direct_[index * expressions_] : nullptr;
        EyeChain eye{lpe_.automaton.get(), 0};
        const EmissionCallback on_emission = [&](int bounces, const Color& le) {
          eye.specular = bounces;
          eye.add(eye.light(), le, out);
        };
        px.vp = trace_to_visible_point(*scene_, *mc_.accel, *mc_.lights, ray, s.rng, mc_.max_depth,
                                       &L, s.rays, out ? &on_emission : nullptr, &dipole_);
        if (px.vp && mc_.max_depth >= 1) {
          const BsdfLobes direct = direct_lighting(*mc_.accel, *mc_.lights, *px.vp, s.rng, s.rays);
          L += px.vp->beta * direct.sum();
          eye.specular = px.vp->specular_bounces;
          if (out) eye.add_lobes(eye.light(), direct, px.vp->beta, out);
        }
        if (valid_sample(L))
          px.direct += L;
        else
          ++invalid;
      });
  invalid_samples_ += invalid.load();
}

void SppmIntegrator::start_variance() {
  std::vector<Vec3> points(pixels_.size());
  std::vector<char> valid(pixels_.size(), 0);
  for (size_t i = 0; i < pixels_.size(); ++i)
    if (pixels_[i].vp) {
      points[i] = pixels_[i].vp->si.hit.p;
      valid[i] = 1;
    }
  int w = sppm_correlation_half_width(points, valid, width_, height_, initial_radius_);
  if (media_active_) {
    // Volume visible points share photons within their own radius.
    std::fill(valid.begin(), valid.end(), 0);
    for (size_t i = 0; i < pixels_.size(); ++i)
      if (pixels_[i].vol) {
        points[i] = pixels_[i].vol->p;
        valid[i] = 1;
      }
    w = std::max(
        w, sppm_correlation_half_width(points, valid, width_, height_, initial_volume_radius_));
  }
  variance_.reset(width_, height_, w);
  pass_estimates_.assign(pixels_.size(), Color(0.0));
}

void SppmIntegrator::photon_pass(int pass, RenderControl& control) {
  // The visible points of this pass, each with its pixel's current radius.
  const size_t n = pixels_.size();
  std::vector<Vec3> centers(n);
  std::vector<double> radii(n, 0.0);
  for (size_t i = 0; i < n; ++i)
    if (pixels_[i].vp && !is_black(pixels_[i].vp->beta)) {
      centers[i] = pixels_[i].vp->si.hit.p;
      radii[i] = pixels_[i].radius;
    }
  const PointGrid grid(centers, radii);
  if (grid.empty()) return;
  // Photons in fixed chunks, each recording (pixel, f Phi) pairs; reduced in chunk order, so the
  // image does not depend on the schedule.
  struct Contribution {
    uint32_t pixel;
    uint32_t expression;  // kBeauty, or the expression whose tau it adds to
    Color phi;
  };
  constexpr uint32_t kBeauty = ~0u;
  const PhotonContext context{*scene_, *mc_.accel, *mc_.lights};
  const auto parts = trace_pass<Contribution>(
      pass, control, [&](Pcg32& rng, std::vector<Contribution>& out, uint64_t& rays) {
        trace_photon_path(
            context, rng, mc_.max_depth,
            [&](const PhotonEvent& e) {
              ++rays;
              // The first hit is direct light, which the camera pass samples; delta surfaces hold
              // no visible points.
              if (e.depth == 0 || e.si.bsdf.is_delta_only()) return true;
              for (const uint32_t k : grid.candidates(e.si.hit.p)) {
                const std::optional<Color> f = surface_contribution(k, e);
                if (!f) continue;
                out.push_back({k, kBeauty, *f * e.power});
                if (!lpe_.automaton) continue;
                // The photon's state, the visible point's lobe, the eye chain: one entry per
                // expression that accepts (without the visible point's beta, applied at the
                // update).
                const PixelState& px = pixels_[k];
                std::array<Color, lpe::Automaton::kMaxExpressions> parts;
                parts.fill(Color(0.0));
                const EyeChain eye{lpe_.automaton.get(), px.vp->specular_bounces};
                eye.add_lobes(e.state, lobes_of(px.vp->si.bsdf, px.vp->si.wo, e.si.wo, *f), e.power,
                              parts.data());
                for (size_t i = 0; i < expressions_; ++i)
                  if (!is_black(parts[i])) out.push_back({k, static_cast<uint32_t>(i), parts[i]});
              }
              return true;
            },
            lpe_.automaton.get());
      });
  for (const auto& part : parts)
    for (const Contribution& c : part) {
      if (c.expression != kBeauty) {
        lpe_phi_[c.pixel * expressions_ + c.expression] += c.phi;
        continue;
      }
      pixels_[c.pixel].phi += c.phi;
      ++pixels_[c.pixel].m;
    }
}

void SppmIntegrator::render(Film& film, RenderControl& control) {
  if (film.total_samples() != 0)
    throw InputError("sppm cannot continue a film that already has samples");
  width_ = film.width();
  height_ = film.height();
  pixels_.assign(static_cast<size_t>(width_) * height_, PixelState{});
  for (PixelState& p : pixels_) {
    p.radius = initial_radius_;
    p.v_radius = initial_volume_radius_;
  }
  photons_emitted_ = 0;
  lpe_direct_.assign(pixels_.size() * expressions_, Color(0.0));
  lpe_tau_ = lpe_direct_;
  lpe_phi_ = lpe_direct_;
  control.samples_total = static_cast<uint64_t>(control.spp) * pixels_.size();
  invalid_samples_ = 0;
  for (int pass = 0; pass < control.spp; ++pass) {
    if (control.cancel || (pass > 0 && control.out_of_time())) break;
    if (media_active_)
      camera_pass_media(pass, control);
    else
      camera_pass(pass, control);
    if (control.cancel) break;  // the pass is not finished: the film keeps the previous one
    if (pass == 0) start_variance();
    if (media_active_)
      photon_pass_media(pass, control);
    else
      photon_pass(pass, control);
    if (control.cancel || control.stop) break;
    photons_emitted_ += photons_per_pass_;
    // The progressive radiance estimate (Hachisuka & Jensen 2009 eq. 9-11), then the image.
    const double inv_emitted = 1.0 / static_cast<double>(photons_emitted_);
    for (int y = 0; y < height_; ++y)
      for (int x = 0; x < width_; ++x) {
        const size_t index = static_cast<size_t>(y) * width_ + x;
        PixelState& p = pixels_[index];
        Color* tau = expressions_ ? &lpe_tau_[index * expressions_] : nullptr;
        Color* phi = expressions_ ? &lpe_phi_[index * expressions_] : nullptr;
        if (p.m > 0) {
          const double n_new = p.n + alpha_ * p.m;
          const double r_new = p.radius * std::sqrt(n_new / (p.n + p.m));
          const double shrink = (r_new * r_new) / (p.radius * p.radius);
          p.tau = (p.tau + p.vp->beta * p.phi) * shrink;
          for (size_t i = 0; i < expressions_; ++i)
            tau[i] = (tau[i] + p.vp->beta * phi[i]) * shrink;
          p.n = n_new;
          p.radius = r_new;
        }
        p.phi = Color(0.0);
        p.m = 0;
        for (size_t i = 0; i < expressions_; ++i) phi[i] = Color(0.0);
        const double passes = static_cast<double>(pass + 1);
        const double density = inv_emitted / (kPi * p.radius * p.radius);
        // The bad-sample policy's bound (render/pixel_driver.h): nothing inf in the float film.
        const auto finite = [](const Color& c) {
          return is_finite(c) && max_component(glm::abs(c)) <= kMaxSampleValue ? c : Color(0.0);
        };
        Color L = p.direct / passes + p.tau * density;
        if (media_active_) L += update_volume(p, inv_emitted);
        if (lpe_.filter_paths) {
          const size_t k = index * expressions_ + lpe_.paths_index();
          L = lpe_direct_[k] / passes + lpe_tau_[k] * density;  // --paths: only its paths
        }
        L = finite(L);
        // The image is the mean of the passes' estimates X_k (sppm.h), so X_K = K L_K -
        // (K - 1) L_{K-1}: the input of the variance estimate (sppm_variance.h).
        pass_estimates_[index] = passes * L - (passes - 1.0) * p.mean;
        p.mean = L;
        film.set_pixel(x, y, L, static_cast<uint32_t>(pass + 1));
        for (size_t i = 0; i < lpe_.layer_count; ++i)
          film.set_layer_pixel(
              x, y, i, finite(lpe_direct_[index * expressions_ + i] / passes + tau[i] * density));
      }
    variance_.add_pass(pass_estimates_);
    for (int y = 0; y < height_; ++y)
      for (int x = 0; x < width_; ++x) {
        const size_t index = static_cast<size_t>(y) * width_ + x;
        film.set_pixel(x, y, pixels_[index].mean, static_cast<uint32_t>(pass + 1),
                       variance_.variance(index));
      }
    control.samples_done += pixels_.size();
  }
  report_invalid_samples("sppm", invalid_samples_);
}

}  // namespace candela
