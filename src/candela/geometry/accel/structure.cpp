#include "candela/geometry/accel/structure.h"

#include <chrono>
#include <stdexcept>

namespace candela::accel {

TraversalStats& thread_traversal_stats() {
  thread_local TraversalStats stats;
  return stats;
}

const std::vector<std::string>& structure_names() {
  static const std::vector<std::string> names = {"bvh", "kdtree", "grid", "brute"};
  return names;
}

std::unique_ptr<Structure> build_structure(const std::string& name, const Primitives& prims) {
  const auto t0 = std::chrono::steady_clock::now();
  std::unique_ptr<Structure> s;
  if (name == "bvh")
    s = build_bvh(prims);
  else if (name == "kdtree")
    s = build_kd_tree(prims);
  else if (name == "grid")
    s = build_grid(prims);
  else if (name == "brute")
    s = build_brute_force(prims);
  else
    throw std::invalid_argument("unknown acceleration structure '" + name + "'");
  s->report_.build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

}  // namespace candela::accel
