// Majorants of a grid medium's density for delta tracking and ratio tracking (pbrt 4e section
// 11.4.3, MajorantGrid and DDAMajorantIterator; Novak et al. 2018, "Monte Carlo methods for
// volumetric light transport simulation", section 3): a coarse grid over the density's bounds
// holding, per cell, the largest density anywhere in it; a ray is cut into the segments where
// it crosses each cell, and over each segment sigma_maj = max_density * sigma_t is a bound on
// the medium's extinction.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "candela/core/math.h"
#include "candela/scene/density_grid.h"

namespace candela {

struct MajorantGrid {
  std::array<int, 3> res{1, 1, 1};
  std::vector<float> max_density;  // [(z*res[1] + y)*res[0] + x]
  Vec3 lo{0.0}, hi{1.0};           // the density grid's bounds (medium space)

  // pbrt-v4 uses 16^3 cells; each holds DensityGrid::max_in_box over its box.
  static MajorantGrid build(const DensityGrid& density, int resolution = 16);
  float at(int x, int y, int z) const { return max_density[(z * res[1] + y) * res[0] + x]; }
};

// A piece [t0, t1] of a ray over which the majorant density is constant.
struct MajorantSegment {
  double t0 = 0.0, t1 = 0.0;
  double max_density = 0.0;
};

// The cells of `grid` that the ray o + t d (medium space; d need not be unit) crosses within
// [t_min, t_max], in order, by a 3-D DDA (Amanatides & Woo 1987; pbrt 4e DDAMajorantIterator).
// Parts of the ray outside the grid's bounds yield nothing (the density is 0 there).
class MajorantIterator {
 public:
  MajorantIterator(const MajorantGrid& grid, const Vec3& o, const Vec3& d, double t_min,
                   double t_max);
  std::optional<MajorantSegment> next();

 private:
  const MajorantGrid* grid_;
  double t_min_ = 0.0, t_max_ = 0.0;
  std::array<double, 3> next_crossing_{}, delta_t_{};
  std::array<int, 3> step_{}, voxel_limit_{}, voxel_{};
  bool done_ = true;
};

}  // namespace candela
