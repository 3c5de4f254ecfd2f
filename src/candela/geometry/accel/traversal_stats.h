// The work counts of candela's own acceleration structures (render.accel other than "embree";
// geometry/accel/structure.h): what a query, a pixel or a render cost them.
#pragma once

#include <cstdint>

namespace candela::accel {

struct TraversalStats {
  uint64_t nodes = 0;       // interior and leaf nodes (kd-tree, BVH) or grid cells visited
  uint64_t primitives = 0;  // primitive intersection tests
};

// The running totals of this thread's queries on candela's structures, over every Accel
// (Embree's queries count nothing): a per-pixel driver reads them before and after a sample
// (render/pixel_driver.h; the EXR layer "traversal" and --accel-heatmap).
TraversalStats& thread_traversal_stats();

}  // namespace candela::accel
