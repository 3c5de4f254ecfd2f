#include "candela/radiosity/direct_light.h"

#include <tbb/blocked_range.h>

#include <algorithm>
#include <atomic>
#include <cmath>

#include "candela/core/render_control.h"
#include "candela/core/rng.h"
#include "candela/core/sampling.h"
#include "candela/core/tbb_loops.h"

namespace candela {

DirectLights::DirectLights(const Scene& scene)
    : lights_(scene_local_lights(scene)), environment_(scene) {}

Color DirectLights::irradiance(const Accel& accel, const Vec3& x, const Vec3& n,
                               uint64_t* rays) const {
  // Irradiance I att spot cos(theta) of each visible light (DESIGN.md section 2; the geometry as
  // `local` computes it, OpenGL 2.1 section 2.14.1), E cos(theta) for directional lights.
  Color e(0.0);
  for (const LocalLight& light : lights_) {
    const LightGeometry g = light_geometry(light, x);
    const double scale = g.attenuation * g.spot * glm::dot(n, g.to_light);
    if (!(scale > 0.0) || !std::isfinite(scale)) continue;
    ++*rays;
    const Ray shadow = light.kind == LocalLight::Kind::kDirectional
                           ? spawn_ray(x, n, g.to_light)
                           : shadow_ray_to(x, n, light.position);
    if (!accel.occluded(shadow)) e += light.diffuse * scale;
  }
  return e;
}

std::vector<Color> leaf_direct_irradiance(const PatchMesh& mesh, const Accel& accel,
                                          const DirectLights& lights, int samples, uint64_t seed,
                                          uint64_t* rays) {
  const size_t n = mesh.leaves().size();
  std::vector<Color> h(n, Color(0.0));
  if (lights.empty()) return h;
  std::atomic<uint64_t> total{0};
  const int count = std::max(1, samples);
  const int env_count = std::max(16, samples);
  const std::atomic<bool>* stop = current_stop_flag();  // Ctrl-C or --time: the render won't run
  tbb_parallel_for(tbb::blocked_range<size_t>(0, n, 64), [&](const tbb::blocked_range<size_t>& r) {
    if (stop->load()) return;
    uint64_t local = 0;
    for (size_t i = r.begin(); i != r.end(); ++i) {
      const Element& e = mesh.element(mesh.leaves()[i]);
      const auto pattern = static_cast<uint32_t>(hash_combine(seed, i));
      Color sum(0.0);
      for (int k = 0; k < count; ++k) {
        const Vec2 u = cmj_sample(static_cast<uint32_t>(k), static_cast<uint32_t>(count), pattern);
        sum += lights.irradiance(accel, e.sample(u), e.normal, &local);
      }
      h[i] = sum / static_cast<double>(count);
      if (lights.has_environment()) {
        Vec3 t1, t2;
        orthonormal_basis(e.normal, t1, t2);
        Color env(0.0);
        for (int k = 0; k < env_count; ++k) {
          const Vec2 up = cmj_sample(static_cast<uint32_t>(k), static_cast<uint32_t>(env_count),
                                     pattern ^ 0x68bc21ebu);
          const Vec2 ud = cmj_sample(static_cast<uint32_t>(k), static_cast<uint32_t>(env_count),
                                     pattern ^ 0x02e5be93u);
          const Vec3 l = sample_cosine_hemisphere(ud);
          const Vec3 w = l.x * t1 + l.y * t2 + l.z * e.normal;
          ++local;
          if (!accel.occluded(spawn_ray(e.sample(up), e.normal, w))) env += lights.environment(w);
        }
        // Cosine sampling: E = integral L cos dw = pi E[L] (pdf cos/pi).
        h[i] += kPi * env / static_cast<double>(env_count);
      }
    }
    total += local;
  });
  if (rays) *rays += total.load();
  return h;
}

EmitterSampler::EmitterSampler(const PatchMesh& mesh) : mesh_(mesh) {
  double sum = 0.0;
  for (size_t i = 0; i < mesh.surfaces().size(); ++i) {
    const Surface& s = mesh.surfaces()[i];
    const double power = luminance(s.exitance) * s.area;
    if (power <= 0.0) continue;
    sum += power;
    surfaces_.push_back(static_cast<int>(i));
    cdf_.push_back(sum);
  }
  for (double& c : cdf_) c /= sum;
}

std::optional<EmitterSampler::Sample> EmitterSampler::sample(double u_pick, const Vec2& u) const {
  if (surfaces_.empty()) return std::nullopt;
  const size_t k = std::min<size_t>(
      static_cast<size_t>(std::upper_bound(cdf_.begin(), cdf_.end(), u_pick) - cdf_.begin()),
      cdf_.size() - 1);
  const Surface& s = mesh_.surfaces()[static_cast<size_t>(surfaces_[k])];
  const double pick = cdf_[k] - (k > 0 ? cdf_[k - 1] : 0.0);
  Sample out;
  out.p = (s.triangle && u.x + u.y > 1.0) ? s.origin + (1.0 - u.x) * s.e1 + (1.0 - u.y) * s.e2
                                          : s.origin + u.x * s.e1 + u.y * s.e2;
  out.n = s.normal;
  out.radiance = s.exitance / kPi;
  out.pdf_area = pick / s.area;
  return out;
}

Color direct_irradiance_at(const Accel& accel, const DirectLights& lights,
                           const EmitterSampler& emitters, const Vec3& p, const Vec3& n,
                           double u_pick, const Vec2& u_point, uint64_t* rays) {
  Color irradiance = lights.irradiance(accel, p, n, rays);
  if (const auto s = emitters.sample(u_pick, u_point)) {
    const Vec3 w = s->p - p;
    const double d2 = glm::dot(w, w), d = std::sqrt(d2);
    const double cos_x = glm::dot(n, w) / d, cos_y = -glm::dot(s->n, w) / d;
    if (cos_x > 0.0 && cos_y > 0.0) {
      ++*rays;
      if (!accel.occluded(shadow_ray_to(p, n, s->p)))
        irradiance += s->radiance * (cos_x * cos_y / (d2 * s->pdf_area));
    }
  }
  return irradiance;
}

}  // namespace candela
