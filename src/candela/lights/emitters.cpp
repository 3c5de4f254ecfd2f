#include "candela/lights/emitters.h"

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
    std::map<int, std::vector<double>> areas;
    for (size_t t = 0; t < mesh.triangles.size(); ++t) {
      const int mat = material_of_triangle(mesh, static_cast<int>(t));
      const Material& m = scene.materials[mat];
      if (is_black(m.emission)) continue;
      const glm::ivec3 tri = mesh.triangles[t];
      const std::array<Vec3, 3> v = {mesh.positions[tri[0]], mesh.positions[tri[1]],
                                     mesh.positions[tri[2]]};
      const double area = triangle_area(v);
      if (area <= 0.0) continue;
      Emitter& e = by_material[mat];
      e.shape = static_cast<int>(i);
      e.radiance = m.emission;
      e.two_sided = m.two_sided;
      e.triangles.push_back(v);
      e.triangle_ids.push_back(static_cast<int>(t));
      e.area += area;
      areas[mat].push_back(area);
    }
    for (auto& [mat, e] : by_material) {
      e.by_area = Distribution1D(areas[mat]);
      out.push_back(std::move(e));
    }
  }
  return out;
}

EmitterSample sample_emitter(const Emitter& e, const Vec2& u) {
  if (e.is_sphere) {
    const Vec3 n = sample_uniform_sphere(u);
    return EmitterSample{e.center + e.radius * n, n, 0};
  }
  EmitterSample s;
  const size_t k = sample_triangle_set(e.triangles, e.by_area, u, &s.p);
  s.n = glm::normalize(triangle_cross(e.triangles[k]));
  s.primitive = e.triangle_ids[k];
  return s;
}

}  // namespace candela
