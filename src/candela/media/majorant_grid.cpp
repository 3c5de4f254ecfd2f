// MajorantGrid and its DDA iterator: pbrt-v4 media.h (MajorantGrid, DDAMajorantIterator) and
// media.cpp (GridMedium's constructor fills the majorant grid), pbrt 4e section 11.4.3; the DDA is
// Amanatides & Woo 1987, "A fast voxel traversal algorithm for ray tracing".
#include "candela/media/majorant_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace candela {

MajorantGrid MajorantGrid::build(const DensityGrid& density, int resolution) {
  MajorantGrid grid;
  const int n = std::max(resolution, 1);
  grid.res = {n, n, n};
  grid.lo = density.lo;
  grid.hi = density.hi;
  grid.max_density.assign(static_cast<size_t>(n) * n * n, 0.0f);
  const Vec3 extent = density.hi - density.lo;
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        // Cell (x, y, z) covers [lo + extent * (x, y, z) / n, lo + extent * (x+1, y+1, z+1) / n].
        const Vec3 a = density.lo + extent * Vec3(x, y, z) / double(n);
        const Vec3 b = density.lo + extent * Vec3(x + 1, y + 1, z + 1) / double(n);
        grid.max_density[(static_cast<size_t>(z) * n + y) * n + x] =
            static_cast<float>(density.max_in_box(a, b));
      }
  return grid;
}

MajorantIterator::MajorantIterator(const MajorantGrid& grid, const Vec3& o, const Vec3& d,
                                   double t_min, double t_max)
    : grid_(&grid) {
  // Clip [t_min, t_max] to the grid's bounds by the slab test (pbrt-v4 GridMedium::SampleRay
  // intersects the ray with the bounds before it builds the DDA iterator).
  double t0 = t_min, t1 = t_max;
  for (int axis = 0; axis < 3; ++axis) {
    const double inv = 1.0 / d[axis];
    double ta = (grid.lo[axis] - o[axis]) * inv;
    double tb = (grid.hi[axis] - o[axis]) * inv;
    if (std::isnan(ta) || std::isnan(tb)) {
      // d[axis] == 0 with o on a slab plane: inside when o is within [lo, hi].
      if (o[axis] < grid.lo[axis] || o[axis] > grid.hi[axis]) return;
      continue;
    }
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (!(t0 < t1)) return;
  t_min_ = t0;
  t_max_ = t1;
  done_ = false;

  // The ray in grid space, where the bounds are [0, 1]^3 (pbrt-v4 DDAMajorantIterator).
  const Vec3 diag = grid.hi - grid.lo;
  const Vec3 o_grid = (o - grid.lo) / diag;
  Vec3 d_grid = d / diag;
  const Vec3 p = o_grid + t_min_ * d_grid;
  for (int axis = 0; axis < 3; ++axis) {
    const int n = grid.res[axis];
    voxel_[axis] = std::clamp(static_cast<int>(p[axis] * n), 0, n - 1);
    delta_t_[axis] = 1.0 / (std::abs(d_grid[axis]) * n);  // +inf for d == 0
    if (d_grid[axis] == -0.0) d_grid[axis] = 0.0;         // -0 steps like +0
    if (d_grid[axis] >= 0.0) {
      const double next = double(voxel_[axis] + 1) / n;
      next_crossing_[axis] = d_grid[axis] == 0.0 ? std::numeric_limits<double>::infinity()
                                                 : t_min_ + (next - p[axis]) / d_grid[axis];
      step_[axis] = 1;
      voxel_limit_[axis] = n;
    } else {
      const double next = double(voxel_[axis]) / n;
      next_crossing_[axis] = t_min_ + (next - p[axis]) / d_grid[axis];
      step_[axis] = -1;
      voxel_limit_[axis] = -1;
    }
  }
}

std::optional<MajorantSegment> MajorantIterator::next() {
  if (done_ || t_min_ >= t_max_) {
    done_ = true;
    return std::nullopt;
  }
  // The axis whose cell boundary the ray crosses first (pbrt-v4's comparison table).
  const int bits = ((next_crossing_[0] < next_crossing_[1]) << 2) +
                   ((next_crossing_[0] < next_crossing_[2]) << 1) +
                   (next_crossing_[1] < next_crossing_[2]);
  static constexpr int kCmpToAxis[8] = {2, 1, 2, 1, 2, 2, 0, 0};
  const int axis = kCmpToAxis[bits];
  // max(t_min_, ...) keeps the segments ordered when rounding puts a crossing behind t_min_.
  const double t_exit = std::max(t_min_, std::min(t_max_, next_crossing_[axis]));
  MajorantSegment seg{t_min_, t_exit, grid_->at(voxel_[0], voxel_[1], voxel_[2])};

  t_min_ = t_exit;
  if (next_crossing_[axis] > t_max_) t_min_ = t_max_;
  voxel_[axis] += step_[axis];
  if (voxel_[axis] == voxel_limit_[axis]) {
    // The ray leaves the grid: the last segment ends at the clipped t_max_, so that rounding in
    // the crossings leaves no gap before the bounds (pbrt-v4 ends it at the crossing).
    seg.t1 = t_max_;
    t_min_ = t_max_;
  }
  next_crossing_[axis] += delta_t_[axis];
  return seg;
}

}  // namespace candela
