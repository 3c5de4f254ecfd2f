// Emissive shapes as area lights to sample: the surface of every shape whose material has
// emission, with its radiance, area and a way to pick points uniformly by area. Used by
// `whitted` for soft shadows (distributed ray tracing: Cook, Porter & Carpenter 1984) and, merged
// per shape, by the Monte Carlo integrators' area lights (area_light.h).
#pragma once

#include <array>
#include <cmath>
#include <span>
#include <vector>

#include "candela/core/distribution.h"
#include "candela/scene/scene.h"

namespace candela {

struct Emitter {
  int shape = -1;
  Color radiance{0.0};  // L_e, leaving the front side (both sides if two_sided)
  bool two_sided = false;
  double area = 0.0;
  bool is_sphere = false;
  Vec3 center{0.0};  // sphere
  double radius = 0.0;
  std::vector<std::array<Vec3, 3>> triangles;  // mesh: the triangles of one emissive material
  std::vector<int> triangle_ids;               // mesh: each one's index in the shape's mesh
  Distribution1D by_area;                      // mesh: picks a triangle in proportion to its area
};

struct EmitterSample {
  Vec3 p;             // point on the emitter
  Vec3 n;             // unit front normal there
  int primitive = 0;  // the shape's triangle it lies on (a Hit's primitive: 0 for a sphere)
};

std::vector<Emitter> make_emitters(const Scene& scene);

// (v1 - v0) x (v2 - v0): twice the area times the unit front normal of triangle v (vertices
// counter-clockwise seen from the front).
inline Vec3 triangle_cross(const std::array<Vec3, 3>& v) {
  return glm::cross(v[1] - v[0], v[2] - v[0]);
}
inline double triangle_area(const std::array<Vec3, 3>& v) {
  return 0.5 * glm::length(triangle_cross(v));
}

// A point uniform by area over a set of triangles (pdf 1/total area): a triangle picked by area
// with u.x (`by_area` over `triangles`), u.x rescaled within its interval and reused, then a
// point uniform on it by the square-root barycentric map (pbrt 3e section 13.6.5, pbrt 4e
// section 6.5.4; Turk 1990). Returns the triangle's index. The one triangle point sampler of
// `whitted`'s emitters and the Monte Carlo area lights; inline, on the hot path of sample_li.
inline size_t sample_triangle_set(std::span<const std::array<Vec3, 3>> triangles,
                                  const Distribution1D& by_area, const Vec2& u, Vec3* p) {
  double ux = 0.0;
  const size_t k = by_area.sample_discrete(u.x, nullptr, &ux);
  const std::array<Vec3, 3>& v = triangles[k];
  const double su = std::sqrt(ux);
  const double b0 = 1.0 - su, b1 = u.y * su;
  *p = b0 * v[0] + b1 * v[1] + (1.0 - b0 - b1) * v[2];
  return k;
}

// A point uniformly distributed by area (pdf 1/area) from u in [0,1)^2: spheres by the uniform
// sphere map, triangles by sample_triangle_set.
EmitterSample sample_emitter(const Emitter& e, const Vec2& u);

}  // namespace candela
