// Ray queries against the scene's shapes. Embree 3 does the work by default; this header and
// accel.cpp are the only files that see it (DESIGN.md section 1). render.accel = "bvh",
// "kdtree", "grid" or "brute" hands the same queries to candela's own structures instead
// (geometry/accel/, docs/ACCELERATION.md), whose hits are refined the same way. Triangles are
// Embree triangle meshes, spheres are Embree user geometry intersected exactly (intersect.cpp).
// Every hit is refined in double precision against its primitive, so hit points are exact to double
// rounding. Scene::instances are Embree instances of one Embree scene per object (the triangles
// stored once); their hits are refined against the primitive placed in world space.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <span>

#include "candela/geometry/accel/traversal_stats.h"
#include "candela/geometry/ray.h"
#include "candela/scene/scene.h"

namespace candela {

namespace accel {
struct BuildReport;  // geometry/accel/structure.h
struct PrimHit;
class Primitives;
class Structure;
}  // namespace accel

struct Bounds3 {
  Vec3 lo{kInfinity};
  Vec3 hi{-kInfinity};
  void extend(const Vec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  bool empty() const { return lo.x > hi.x; }
};

class Accel {
 public:
  // Keeps a reference to `scene`, which must outlive the Accel.
  explicit Accel(const Scene& scene);
  ~Accel();
  Accel(const Accel&) = delete;
  Accel& operator=(const Accel&) = delete;

  std::optional<Hit> intersect(const Ray& ray) const;
  // Any hit in (t_min, t_max): the shadow-ray query.
  bool occluded(const Ray& ray) const;
  // Closest hits of many coherent rays (e.g. one tile's camera rays), traced as Embree packets of
  // 16 with the coherent-ray hint.
  void intersect_coherent(std::span<const Ray> rays, std::span<std::optional<Hit>> hits) const;

  // Embree alone, no refinement: the distance to the closest hit (inf if none), for single rays
  // and for packets of 16. Benchmarks compare integrators against these.
  float raw_intersect(const Ray& ray) const;
  void raw_intersect16(const Ray* rays, float* t_out, int count) const;

  const Scene& scene() const { return scene_; }
  const Bounds3& bounds() const { return bounds_; }
  // Triangles stored in Embree: an instanced object's once, however often it is placed
  // (scene_triangle_count counts the triangles the scene shows). candela's own structures
  // store each placed triangle.
  size_t triangle_count() const { return triangle_count_; }

  // The structure render.accel names ("embree" or one of accel::structure_names()) and, for
  // candela's own, what its build reports (null for Embree).
  const std::string& structure_name() const { return scene_.render.accel; }
  const accel::BuildReport* structure_report() const;
  // The memory the structure holds: what Embree's memory monitor counted for its scenes and
  // buffers, or candela's structure with its flat primitives (geometry/accel/).
  size_t memory_bytes() const;

  // The work of the queries this thread has made on candela's own structures
  // (accel::thread_traversal_stats, geometry/accel/traversal_stats.h).
  static accel::TraversalStats& thread_traversal_stats() { return accel::thread_traversal_stats(); }

 private:
  struct Impl;
  // inst_id: Embree's instance id of the hit (RTC_INVALID_GEOMETRY_ID for an ordinary shape).
  Hit make_hit(const Ray& ray, unsigned inst_id, unsigned geom_id, unsigned prim_id,
               double t_embree, double u, double v) const;
  // candela's own structure: the closest primitive, and its hit refined as make_hit does.
  bool structure_hit(const Ray& ray, accel::PrimHit& hit) const;
  Hit make_structure_hit(const Ray& ray, const accel::PrimHit& h) const;
  const Scene& scene_;
  std::unique_ptr<Impl> impl_;
  Bounds3 bounds_;
  size_t triangle_count_ = 0;
};

// Bounds and triangle count of everything the scene shows, instances included.
Bounds3 scene_bounds(const Scene& scene);
size_t scene_triangle_count(const Scene& scene);

// The shape a hit is on: Scene::shapes[hit.shape], or the instanced object's shape.
const Shape& hit_shape(const Scene& scene, const Hit& hit);

}  // namespace candela
