// The scene's primitives as candela's own acceleration structures see them (render.accel other
// than "embree"; docs/ACCELERATION.md): one flat list in world space, instances placed (their
// triangles transformed, as a copy of the object would be), triangles in float as Embree stores
// them and spheres exact in double. Traversal finds the primitive and its float t; Accel refines
// the hit in double exactly as it refines Embree's (accel.cpp, make_hit), so every structure
// returns the same Hit for the same primitive.
#pragma once

#include <glm/glm.hpp>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "candela/geometry/accel/triangle_test.h"
#include "candela/geometry/ray.h"
#include "candela/scene/scene.h"
#include "candela/scene/transform.h"

namespace candela::accel {

using Vec3f = glm::vec3;

// An axis-aligned box in float (the structures' nodes and cells).
struct BoxF {
  Vec3f lo{std::numeric_limits<float>::infinity()};
  Vec3f hi{-std::numeric_limits<float>::infinity()};
  void extend(const Vec3f& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  void extend(const BoxF& b) {
    lo = glm::min(lo, b.lo);
    hi = glm::max(hi, b.hi);
  }
  bool empty() const { return lo.x > hi.x || lo.y > hi.y || lo.z > hi.z; }
  Vec3f centre() const { return 0.5f * (lo + hi); }
  // Surface area, the SAH's measure of the chance that a ray through the parent meets the box
  // (MacDonald & Booth 1990). 0 for an empty box.
  float area() const {
    if (empty()) return 0.0f;
    const Vec3f d = hi - lo;
    return 2.0f * (d.x * d.y + d.y * d.z + d.z * d.x);
  }
};

// A ray prepared for traversal: float origin, direction and reciprocal (pbrt-v4's
// Bounds3::IntersectP form; a zero component gives an infinite reciprocal, and the NaN that a
// 0 * inf can then give fails every comparison, so the box is kept, conservatively).
struct TraversalRay {
  const Ray* ray;  // the exact ray (spheres are intersected with it)
  Vec3f o, d, inv_d;
  int neg[3];  // inv_d[a] < 0
  float t_min;
  explicit TraversalRay(const Ray& r);
};

// gamma(n) = n u / (1 - n u), u the float unit roundoff (pbrt-v4 section 6.8.1).
constexpr float float_gamma(int n) {
  constexpr float u = std::numeric_limits<float>::epsilon() * 0.5f;
  return (static_cast<float>(n) * u) / (1.0f - static_cast<float>(n) * u);
}

// The parametric range [t0, t1] of `ray` inside `box` clipped to [t_min, t_max]; false if empty.
// t1 is widened by 2 gamma(3) as pbrt-v4 does (Bounds3::IntersectP), so float rounding never
// loses a box the ray touches.
// Inline: the BVH calls it twice a node.
inline bool clip_to_box(const TraversalRay& ray, const BoxF& box, float t_max, float& t0,
                        float& t1) {
  // Kay & Kajiya's slabs in pbrt-v4's form (Bounds3::IntersectP with precomputed reciprocal).
  const Vec3f* b[2] = {&box.lo, &box.hi};
  float lo = (b[ray.neg[0]]->x - ray.o.x) * ray.inv_d.x;
  float hi = (b[1 - ray.neg[0]]->x - ray.o.x) * ray.inv_d.x;
  const float ylo = (b[ray.neg[1]]->y - ray.o.y) * ray.inv_d.y;
  const float yhi = (b[1 - ray.neg[1]]->y - ray.o.y) * ray.inv_d.y * (1.0f + 2.0f * float_gamma(3));
  hi *= 1.0f + 2.0f * float_gamma(3);
  if (lo > yhi || ylo > hi) return false;
  if (ylo > lo) lo = ylo;
  if (yhi < hi) hi = yhi;
  const float zlo = (b[ray.neg[2]]->z - ray.o.z) * ray.inv_d.z;
  const float zhi = (b[1 - ray.neg[2]]->z - ray.o.z) * ray.inv_d.z * (1.0f + 2.0f * float_gamma(3));
  if (lo > zhi || zlo > hi) return false;
  if (zlo > lo) lo = zlo;
  if (zhi < hi) hi = zhi;
  t0 = std::max(lo, ray.t_min);
  t1 = std::min(hi, t_max);
  return t0 <= t1;
}

// Which scene primitive a flat primitive is, in Embree's terms so that Accel::make_hit serves
// both: `instance` is Embree's instance geometry id (first_instance + Scene::instances index)
// or kNoInstance, `geom` the shape index (in the object for an instance), `prim` the triangle.
inline constexpr uint32_t kNoInstance = 0xffffffffu;
struct PrimRef {
  uint32_t instance = kNoInstance;
  uint32_t geom = 0;
  uint32_t prim = 0;
};

// The closest hit a structure found: the flat primitive, its t (double: exact for spheres) and
// the triangle's barycentrics.
struct PrimHit {
  uint32_t index = 0;
  double t = kInfinity;
  float u = 0.0f, v = 0.0f;
};

class Primitives {
 public:
  // first_instance: Embree's geometry id of Scene::instances[0] (Accel uses the same numbering).
  Primitives(const Scene& scene, uint32_t first_instance);

  size_t size() const { return refs_.size(); }
  size_t triangle_count() const { return triangles_.size(); }
  const PrimRef& ref(uint32_t i) const { return refs_[i]; }
  const BoxF& bounds(uint32_t i) const { return bounds_[i]; }
  const BoxF& scene_bounds() const { return scene_bounds_; }
  size_t memory_bytes() const;

  // Flat primitive i as a triangle, or null for a sphere.
  const TriangleF* triangle(uint32_t i) const {
    return i < triangles_.size() ? &triangles_[i] : nullptr;
  }

  // Intersects primitive i with the ray in (t_min, best.t); on a closer hit updates best (index,
  // t, u, v) and returns true. Triangles: Moller & Trumbore 1997 in float, both sides, as
  // Embree's float test; spheres: intersect_sphere in double on the exact ray.
  bool intersect(uint32_t i, const TraversalRay& ray, PrimHit& best) const;

 private:
  struct Sphere {
    Vec3 center;
    double radius;
  };
  void add_shape(const Shape& shape, PrimRef ref, const Transform* t, double sphere_scale,
                 bool spheres);
  // Triangles first: flat primitive i < triangles_.size() is triangles_[i], the others are
  // spheres_[i - triangles_.size()].
  std::vector<PrimRef> refs_;
  std::vector<BoxF> bounds_;
  std::vector<TriangleF> triangles_;
  std::vector<Sphere> spheres_;
  BoxF scene_bounds_;
};

}  // namespace candela::accel
