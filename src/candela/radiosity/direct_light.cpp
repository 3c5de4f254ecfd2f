#include "candela/radiosity/direct_light.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>

#include "candela/core/rng.h"
#include "candela/core/sampling.h"

namespace candela {

DirectLights::DirectLights(const Scene& scene) : environment_(scene) {
  for (const Light& l : scene.lights)
    if (!std::holds_alternative<EnvironmentLight>(l)) lights_.push_back(l);
}

namespace {

// DESIGN.md section 2: f(d) = 1/(a + b d + c d^2).
double attenuation(const Vec3& abc, double d) {
  const double denom = abc.x + abc.y * d + abc.z * d * d;
  return denom > 0.0 ? 1.0 / denom : 0.0;
}

}  // namespace

Color DirectLights::irradiance(const Accel& accel, const Vec3& x, const Vec3& n,
                               uint64_t* rays) const {
  Color e(0.0);
  for (const Light& light : lights_) {
    Vec3 position(0.0);
    Color intensity(0.0);
    Vec3 att(0.0, 0.0, 1.0);
    double spot = 1.0;
    if (const auto* d = std::get_if<DirectionalLight>(&light)) {
      const Vec3 wi = -d->direction;
      const double cos_theta = glm::dot(n, wi);
      if (cos_theta <= 0.0) continue;
      ++*rays;
      if (accel.occluded(spawn_ray(x, n, wi))) continue;
      e += d->intensity * cos_theta;
      continue;
    }
    if (const auto* p = std::get_if<PointLight>(&light)) {
      position = p->position;
      intensity = p->intensity;
      att = p->attenuation;
    } else if (const auto* s = std::get_if<SpotLight>(&light)) {
      position = s->position;
      intensity = s->intensity;
      att = s->attenuation;
      if (s->cutoff_deg != 180.0) {
        // OpenGL 2.1 section 2.14.1: (P_pli V . s_dli)^s_rli inside the cone, inclusive.
        const double cos_alpha = glm::dot(glm::normalize(x - position), s->direction);
        if (cos_alpha < std::cos(radians(s->cutoff_deg))) continue;
        spot = s->exponent == 0.0 ? 1.0 : std::pow(std::max(0.0, cos_alpha), s->exponent);
      }
    }
    const Vec3 to = position - x;
    const double dist = glm::length(to);
    if (!(dist > 0.0)) continue;
    const double cos_theta = glm::dot(n, to) / dist;
    if (cos_theta <= 0.0) continue;
    ++*rays;
    if (accel.occluded(shadow_ray_to(x, n, position))) continue;
    e += intensity * (spot * attenuation(att, dist) * cos_theta);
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
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 64), [&](const tbb::blocked_range<size_t>& r) {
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

}  // namespace candela
