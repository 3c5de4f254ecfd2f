#include "candela/geometry/accel/structure.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "candela/core/error.h"
#include "candela/core/log.h"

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

std::unique_ptr<Structure> build_logged_structure(const std::string& name,
                                                  const Primitives& prims) {
  const std::vector<std::string>& names = structure_names();
  if (std::find(names.begin(), names.end(), name) == names.end())
    throw InputError(fmt::format(
        "unknown acceleration structure '{}' (render.accel, --accel or CANDELA_ACCEL); valid "
        "choices: embree, {}",
        name, fmt::join(names, ", ")));
  std::unique_ptr<Structure> s = build_structure(name, prims);
  const BuildReport& r = s->report();
  log_info(
      "accel {}: {} primitives, built in {:.3f} s, {:.1f} MB; {} nodes, {} leaves, {} "
      "references, depth {}, SAH cost {:.1f}; {}",
      name, prims.size(), r.build_s,
      static_cast<double>(r.memory_bytes + prims.memory_bytes()) / 1e6, r.nodes, r.leaves,
      r.references, r.max_depth, r.sah_cost, r.detail);
  return s;
}

}  // namespace candela::accel
