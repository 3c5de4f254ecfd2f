#include "candela/render/dipole_lighting.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "candela/core/error.h"
#include "candela/core/log.h"
#include "candela/core/memory_budget.h"
#include "candela/core/parallel.h"
#include "candela/core/render_control.h"
#include "candela/core/sampling.h"
#include "candela/geometry/surface_points.h"
#include "candela/materials/fresnel.h"

namespace candela {

namespace {

// The automatic spacing of irradiance samples: half the smallest mean free path 1 / sigma_t'
// (Jensen & Buhler 2002 section 3.1 ask for samples closer than the mean free path, so that the
// octree's sum resolves R_d's peak of width z_r = 1 / sigma_t'), but no more than 400 000 and
// no fewer than 20 000 samples over the material's area.
double automatic_spacing(const SubsurfaceMaterial& m, double area) {
  double mfp = kInfinity;
  for (int c = 0; c < 3; ++c) {
    const double sigma_t = m.sigma_a[c] + m.sigma_s[c];
    if (sigma_t > 0.0) mfp = std::min(mfp, 1.0 / sigma_t);
  }
  double spacing = std::isfinite(mfp) ? 0.5 * mfp : kInfinity;
  spacing = std::max(spacing, std::sqrt(area / 400000.0));
  return std::min(spacing, std::sqrt(area / 20000.0));
}

double surface_area(const Scene& scene, int material) {
  double area = 0.0;
  for (const SurfacePoint& p : sample_surface_points(
           scene, [&](int m) { return m == material; }, kInfinity, 0))
    area += p.area;
  return area;
}

}  // namespace

bool DipoleLighting::is_dipole(int material) const {
  return std::any_of(materials_.begin(), materials_.end(),
                     [&](const PerMaterial& m) { return m.material == material; });
}

void DipoleLighting::prepare(const Scene& scene, const Accel& accel, const LightSampler& lights,
                             const DipoleOptions& o, const Radiance& indirect) {
  materials_.clear();
  samples_ = 0;
  const std::atomic<bool>* stop = current_stop_flag();  // core/render_control.h
  max_solid_angle_ = o.max_solid_angle;
  accel_ = &accel;
  lights_ = &lights;
  single_ = o.single;
  for (size_t mi = 0; mi < scene.materials.size(); ++mi) {
    const auto* m = std::get_if<SubsurfaceMaterial>(&scene.materials[mi].model);
    if (!m || m->method != SubsurfaceMaterial::Method::kDipole) continue;
    const int material = static_cast<int>(mi);
    const double area = surface_area(scene, material);
    if (!(area > 0.0)) continue;
    const double spacing = o.spacing > 0.0 ? o.spacing : automatic_spacing(*m, area);
    // A spacing given far below the shape's size asks for area / spacing^2 samples: refused
    // before allocating (core/memory_budget.h), each sample a SurfacePoint, an IrradianceSample
    // and about one octree node (render/exitance_cache.h) of the same size.
    const double count = std::ceil(area / (spacing * spacing));
    const std::string what = fmt::format(
        "{:.3g} subsurface irradiance samples on material '{}' (area {:.3g} at spacing {:.3g})",
        count, scene.materials[mi].name, area, spacing);
    if (!(count <= 1e10))
      throw InputError(fmt::format("{}: {} are too many (at most 1e10)", o.spacing_where, what));
    require_memory(count * (sizeof(SurfacePoint) + 2.0 * sizeof(IrradianceSample)), o.spacing_where,
                   what, "a larger dipole_spacing, or 0 for the automatic one");
    const std::vector<SurfacePoint> points = sample_surface_points(
        scene, [&](int k) { return k == material; }, spacing, hash_combine(o.seed, mi));
    std::vector<IrradianceSample> samples(points.size());
    const double eta = m->ior;
    parallel_for(static_cast<int>(points.size()), [&](int i) {
      if (stop->load()) return;  // Ctrl-C or --time: the render won't run
      const SurfacePoint& sp = points[i];
      Pcg32 rng(hash_combine(o.seed, 0xd1b0 + mi), static_cast<uint64_t>(i));
      Color e(0.0);
      // Direct light: light samples towards the outside (the normal's side: closed shapes face
      // out), each with its shadow ray and the Fresnel transmittance into the surface.
      for (int j = 0; j < o.light_samples; ++j) {
        const double u_pick = rng.next_float01();
        const Vec2 u = rng.next_2d();
        const std::optional<LightSample> ls = lights.sample(sp.p, u_pick, u, sp.n);
        if (!ls || !(ls->pdf > 0.0) || is_black(ls->li)) continue;
        const double cos_i = glm::dot(ls->wi, sp.n);
        if (!(cos_i > 0.0)) continue;
        const Ray shadow =
            ls->infinite ? spawn_ray(sp.p, sp.n, ls->wi) : shadow_ray_to(sp.p, sp.n, ls->p_light);
        if (accel.occluded(shadow)) continue;
        e += ls->li * ((1.0 - fresnel_dielectric(cos_i, eta)) * cos_i / ls->pdf / o.light_samples);
      }
      // Indirect light: cosine-weighted rays (pdf cos / pi), the radiance they bring less the
      // emission they meet first (direct light, counted above).
      if (indirect && o.indirect_rays > 0) {
        Vec3 s, t;
        orthonormal_basis(sp.n, s, t);
        for (int j = 0; j < o.indirect_rays; ++j) {
          const Vec3 l = sample_cosine_hemisphere(rng.next_2d());
          const Vec3 wi = glm::normalize(l.x * s + l.y * t + l.z * sp.n);
          const Ray ray = spawn_ray(sp.p, sp.n, wi);
          e += indirect(ray, rng) *
               ((1.0 - fresnel_dielectric(std::max(l.z, 0.0), eta)) * kPi / o.indirect_rays);
        }
      }
      samples[i] = IrradianceSample{sp.p, e, sp.area};
    });
    PerMaterial pm;
    pm.material = material;
    pm.dipole = Dipole(m->sigma_a, m->sigma_s, eta);
    pm.octree = SubsurfaceOctree(std::move(samples));
    pm.single = DipoleSingleScattering(*m, material);
    if (o.cache && o.max_solid_angle > 0.0 && !points.empty()) {
      // M_o at every sample (render/exitance_cache.h), interpolated within 1.5 times the
      // samples' mean spacing sqrt(area / N) (about 7 samples). Not with dipole_error 0 (the
      // exact sum at every hit, O(N) each: N of them in prepare would cost O(N^2)).
      std::vector<Vec3> p(points.size()), n(points.size());
      std::vector<Color> exitance(points.size());
      parallel_for(static_cast<int>(points.size()), [&](int i) {
        if (stop->load()) return;
        p[i] = points[i].p;
        n[i] = points[i].n;
        exitance[i] = pm.octree.exitance(points[i].p, pm.dipole, o.max_solid_angle);
      });
      pm.cache = ExitanceCache(p, std::move(n), std::move(exitance),
                               1.5 * std::sqrt(area / static_cast<double>(points.size())));
    }
    samples_ += pm.octree.size();
    log_info("subsurface: material '{}' (dipole): {} irradiance samples over area {:.4g}",
             scene.materials[mi].name, pm.octree.size(), area);
    materials_.push_back(std::move(pm));
  }
}

Color DipoleLighting::exit_radiance(const SurfaceInteraction& si, Pcg32& rng) const {
  for (const PerMaterial& m : materials_) {
    if (si.hit.material != m.material) continue;
    if (!si.hit.front_face) return Color(0.0);  // the outside only (closed shapes)
    const double cos_o = std::abs(glm::dot(si.wo, si.hit.n_geo));
    std::optional<Color> cached;
    if (!m.cache.empty()) cached = m.cache.lookup(si.hit.p, si.hit.n_geo);
    Color lo = m.dipole.exit_factor(cos_o) *
               (cached ? *cached : m.octree.exitance(si.hit.p, m.dipole, max_solid_angle_));
    if (single_) lo += m.single.estimate(si.hit, si.wo, *accel_, *lights_, rng);
    return lo;
  }
  return Color(0.0);
}

}  // namespace candela
