// A ray and the record of its closest hit, in world space, double precision.
#pragma once

#include "candela/core/math.h"

namespace candela {

struct Ray {
  Vec3 origin{0.0};
  Vec3 direction{0.0, 0.0, -1.0};  // unit length
  double t_min = 0.0;
  double t_max = kInfinity;

  Vec3 at(double t) const { return origin + t * direction; }
};

// Whether Embree may trace the ray (issue 17: "no non-finite value reaches Embree"): Embree 3's
// Ray::valid (kernels/common/ray.h), asserted in its debug builds and undefined behaviour in
// release, wants |origin| and |direction| components <= FLT_LARGE = 1.844e18 and t_min, t_max
// not NaN; a camera at 2^63, a sphere of radius 1e200 or an overflowed direction fail it. Accel
// does not trace such a ray (a miss, or occluded for a shadow ray) and counts it.
inline bool traceable(const Ray& r) {
  constexpr double kLarge = 1.844e18;
  const auto in = [](const Vec3& v) {
    return std::abs(v.x) <= kLarge && std::abs(v.y) <= kLarge && std::abs(v.z) <= kLarge;
  };
  return in(r.origin) && in(r.direction) && !std::isnan(r.t_min) && !std::isnan(r.t_max);
}

// Hit::shape of a hit on an instance's geometry: no index into Scene::shapes, so that lookups by
// shape (emitters, area lights; emissive objects are flattened into Scene::shapes when loaded)
// find nothing; Hit::instance and Hit::object_shape say which shape was hit.
inline constexpr int kInstancedShape = -2;

struct Hit {
  double t = kInfinity;
  Vec3 p{0.0};             // hit point, recomputed in double precision from the exact primitive
  Vec3 n_geo{0.0};         // unit geometric normal of the FRONT side (CCW winding / sphere outside)
  Vec3 n_shading{0.0};     // unit shading normal (interpolated vertex normals), front side
  Vec2 uv{0.0};            // texture coordinates (docs/SCENE_FORMAT.md, "Texture coordinates")
  int shape = -1;          // index into Scene::shapes; kInstancedShape on instanced geometry
  int instance = -1;       // index into Scene::instances for a hit on instanced geometry, else -1
  int object_shape = -1;   // then: index into the instanced object's shapes
  int primitive = -1;      // triangle index within the mesh (0 for spheres)
  int material = -1;       // index into Scene::materials
  bool front_face = true;  // the ray arrived on the front side: dot(n_geo, direction) < 0

  // The unit geometric normal on the side the ray arrived from, where rays leaving towards
  // that side start and shadow rays leave (pbrt 4e section 6.8.6 offsets along it).
  Vec3 n_side() const { return front_face ? n_geo : -n_geo; }
  // The shading normal on the same side.
  Vec3 n_shading_side() const { return front_face ? n_shading : -n_shading; }
};

// Offset for rays leaving a surface point p: Embree intersects in float, so a secondary ray must
// start beyond the float rounding of p (a few hundred ulps of its largest coordinate).
inline double ray_epsilon(const Vec3& p) {
  return 2e-5 * (1.0 + std::max(std::abs(p.x), std::max(std::abs(p.y), std::abs(p.z))));
}

// A ray from surface point p (geometric normal n_geo) towards `target`, stopping short of it;
// the origin is pushed off the surface to the side the ray leaves from.
inline Ray shadow_ray_to(const Vec3& p, const Vec3& n_geo, const Vec3& target) {
  const double eps = ray_epsilon(p);
  const Vec3 to = target - p;
  const Vec3 origin = p + (glm::dot(to, n_geo) >= 0.0 ? eps : -eps) * n_geo;
  const Vec3 d = target - origin;
  const double dist = glm::length(d);
  return Ray{origin, d / dist, 0.0, dist * (1.0 - 1e-6) - eps};
}

// A ray from p leaving along the unit direction w.
inline Ray spawn_ray(const Vec3& p, const Vec3& n_geo, const Vec3& w, double t_max = kInfinity) {
  const double eps = ray_epsilon(p);
  return Ray{p + (glm::dot(w, n_geo) >= 0.0 ? eps : -eps) * n_geo, w, 0.0, t_max};
}

}  // namespace candela
