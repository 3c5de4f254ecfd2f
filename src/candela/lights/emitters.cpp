#include "candela/lights/emitters.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "candela/core/sampling.h"

namespace candela {

std::vector<Emitter> make_emitters(const Scene& scene) {
  std::vector<Emitter> out;
  for (size_t i = 0; i < scene.shapes.size(); ++i) {
    const Shape& shape = scene.shapes[i];
    if (const auto* s = std::get_if<SphereShape>(&shape.geometry)) {
      const Material& m = scene.materials[s->material];
      if (is_black(m.emission)) continue;
      Emitter e;
      e.shape = static_cast<int>(i);
      e.radiance = m.emission;
      e.two_sided = m.two_sided;
      e.is_sphere = true;
      e.center = s->center;
      e.radius = s->radius;
      e.area = 4.0 * kPi * s->radius * s->radius;
      out.push_back(std::move(e));
      continue;
    }
    const auto& mesh = std::get<TriangleMeshShape>(shape.geometry);
    std::map<int, Emitter> by_material;
    for (size_t t = 0; t < mesh.triangles.size(); ++t) {
      const int mat = material_of_triangle(mesh, static_cast<int>(t));
      const Material& m = scene.materials[mat];
      if (is_black(m.emission)) continue;
      const glm::ivec3 tri = mesh.triangles[t];
      const std::array<Vec3, 3> v = {mesh.positions[tri[0]], mesh.positions[tri[1]],
                                     mesh.positions[tri[2]]};
      const double area = 0.5 * glm::length(glm::cross(v[1] - v[0], v[2] - v[0]));
      if (area <= 0.0) continue;
      Emitter& e = by_material[mat];
      e.shape = static_cast<int>(i);
      e.radiance = m.emission;
      e.two_sided = m.two_sided;
      e.triangles.push_back(v);
      e.area += area;
      e.cdf.push_back(e.area);
    }
    for (auto& [mat, e] : by_material) {
      for (double& c : e.cdf) c /= e.area;
      e.cdf.back() = 1.0;
      out.push_back(std::move(e));
    }
  }
  return out;
}

EmitterSample sample_emitter(const Emitter& e, const Vec2& u) {
  if (e.is_sphere) {
    const Vec3 n = sample_uniform_sphere(u);
    return EmitterSample{e.center + e.radius * n, n};
  }
  // Pick a triangle with probability area_i / area, reusing u.x rescaled within its interval.
  const auto it = std::upper_bound(e.cdf.begin(), e.cdf.end(), u.x);
  const size_t k = std::min<size_t>(it - e.cdf.begin(), e.cdf.size() - 1);
  const double lo = k == 0 ? 0.0 : e.cdf[k - 1];
  const double ux = std::clamp((u.x - lo) / (e.cdf[k] - lo), 0.0, 1.0);
  const std::array<Vec3, 3>& v = e.triangles[k];
  const double su = std::sqrt(ux);
  const double b0 = 1.0 - su, b1 = u.y * su;
  const Vec3 p = b0 * v[0] + b1 * v[1] + (1.0 - b0 - b1) * v[2];
  return EmitterSample{p, glm::normalize(glm::cross(v[1] - v[0], v[2] - v[0]))};
}

}  // namespace candela
