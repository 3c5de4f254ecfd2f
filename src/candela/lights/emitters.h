// Emissive shapes as area lights to sample: the surface of every shape whose material has
// emission, with its radiance, area and a way to pick points uniformly by area. Used by
// `whitted` for soft shadows (distributed ray tracing: Cook, Porter & Carpenter 1984) and by the
// Monte Carlo integrators later.
#pragma once

#include <array>
#include <vector>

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
  std::vector<double> cdf;                     // cumulative triangle areas / area
};

struct EmitterSample {
  Vec3 p;  // point on the emitter
  Vec3 n;  // unit front normal there
};

std::vector<Emitter> make_emitters(const Scene& scene);

// A point uniformly distributed by area (pdf 1/area) from u in [0,1)^2: spheres by the uniform
// sphere map, triangles picked by area then by the square-root barycentric map (pbrt 4e
// section 6.5.4 / Turk 1990).
EmitterSample sample_emitter(const Emitter& e, const Vec2& u);

}  // namespace candela
