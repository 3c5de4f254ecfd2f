// candela's own acceleration structures (render.accel; the seed chapter's exercise 6.5,
// docs/ACCELERATION.md): one interface over a Primitives list, so that Accel (accel.h) can hand
// any of them the queries it hands Embree. Each query can count its work: the nodes (or grid
// cells) it visited and the primitives it tested.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "candela/geometry/accel/primitives.h"
#include "candela/geometry/accel/traversal_stats.h"

namespace candela::accel {

// What a structure reports once built, for the log and docs/ACCELERATION.md.
struct BuildReport {
  double build_s = 0.0;
  size_t memory_bytes = 0;  // the structure's own arrays (not the Primitives)
  size_t nodes = 0;         // interior + leaf nodes, or grid cells
  size_t leaves = 0;        // leaves, or non-empty cells
  size_t references = 0;    // primitive references stored in leaves or cells
  int max_depth = 0;        // tree depth (0 for the grid and brute force)
  // The SAH cost of the tree, C_trav sum(A(n)/A(root)) over interior nodes + C_isect
  // sum(A(l)/A(root) N(l)) over leaves (MacDonald & Booth 1990), with C_trav = C_isect = 1:
  // the expected number of node visits and primitive tests for a random ray through the root
  // box. Computed the same way for the grid (cells as leaves) and brute force (one leaf).
  double sah_cost = 0.0;
  std::string detail;  // the structure's own parameters (grid resolution, leaf size, ...)
};

class Structure {
 public:
  virtual ~Structure() = default;
  // Closest hit in (t_min, hit.t): hit.t holds the ray's t_max on entry. stats may be null.
  virtual bool intersect(const TraversalRay& ray, PrimHit& hit, TraversalStats* stats) const = 0;
  // Any hit in (t_min, t_max).
  virtual bool occluded(const TraversalRay& ray, double t_max, TraversalStats* stats) const = 0;
  const BuildReport& report() const { return report_; }

 protected:
  friend std::unique_ptr<Structure> build_structure(const std::string&, const Primitives&);
  BuildReport report_;
};

// The queries of a structure whose `template <bool kAny> bool traverse(ray, hit, stats) const`
// does both walks: the closest hit in (t_min, hit.t), or (kAny) the first hit found there.
template <class Derived>
class TraversedStructure : public Structure {
 public:
  bool intersect(const TraversalRay& ray, PrimHit& hit, TraversalStats* stats) const final {
    return static_cast<const Derived*>(this)->template traverse<false>(ray, hit, stats);
  }
  bool occluded(const TraversalRay& ray, double t_max, TraversalStats* stats) const final {
    PrimHit hit;
    hit.t = t_max;
    return static_cast<const Derived*>(this)->template traverse<true>(ray, hit, stats);
  }
};

// Counts one query's work and adds it to `stats` (if any) when the query returns.
struct QueryCount {
  explicit QueryCount(TraversalStats* s) : stats(s) {}
  ~QueryCount() {
    if (stats) {
      stats->nodes += nodes;
      stats->primitives += primitives;
    }
  }
  QueryCount(const QueryCount&) = delete;
  QueryCount& operator=(const QueryCount&) = delete;
  TraversalStats* stats;
  uint64_t nodes = 0, primitives = 0;
};

// The structures render.accel names besides "embree", in docs/SCENE_FORMAT.md's order.
const std::vector<std::string>& structure_names();

// Builds the named structure ("bvh", "kdtree", "grid", "brute") over `prims`, which must
// outlive it.
std::unique_ptr<Structure> build_structure(const std::string& name, const Primitives& prims);

// build_structure for a render: an unknown name is an InputError that lists the choices
// (render.accel, --accel or CANDELA_ACCEL), and the build's report goes to the log.
std::unique_ptr<Structure> build_logged_structure(const std::string& name, const Primitives& prims);

std::unique_ptr<Structure> build_brute_force(const Primitives& prims);
std::unique_ptr<Structure> build_bvh(const Primitives& prims);
std::unique_ptr<Structure> build_kd_tree(const Primitives& prims);
std::unique_ptr<Structure> build_grid(const Primitives& prims);

}  // namespace candela::accel
