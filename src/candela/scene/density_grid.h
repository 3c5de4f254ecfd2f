// A scalar density on a regular lattice: the data of a `grid` medium (DESIGN.md section 5), read
// from an OpenVDB file (scene/vdb_file.h) or given inline as "density": [[[...]]] with "bounds".
// Plain data plus its trilinear lookup; media/majorant_grid.h builds the majorants that delta
// and ratio tracking step through.
#pragma once

#include <vector>

#include "candela/core/math.h"

namespace candela {

// pbrt-v4 SampledGrid (util/containers.h): nx*ny*nz samples at the CENTRES of the cells of a
// regular lattice over [lo, hi] (medium space); values[(z*ny + y)*nx + x], x fastest (the
// inline JSON form is density[z][y][x]). lookup() interpolates trilinearly between sample
// centres and takes 0 for samples outside the lattice, so over the half cell at the boundary the
// density blends towards 0 (half the boundary sample at the bound); it is 0 outside [lo, hi]
// (pbrt-v4's GridMedium clips rays to its bounds).
struct DensityGrid {
  int nx = 0, ny = 0, nz = 0;
  std::vector<float> values;
  Vec3 lo{0.0}, hi{1.0};

  bool empty() const { return values.empty(); }
  float at(int x, int y, int z) const;  // 0 outside [0,nx) x [0,ny) x [0,nz)
  double lookup(const Vec3& p) const;   // p in medium space
  double max_value() const;             // the largest sample (0 for an empty grid)
  // The largest value lookup() takes anywhere in the box [a, b] (medium space): the largest
  // sample among those whose trilinear support overlaps the box.
  double max_in_box(const Vec3& a, const Vec3& b) const;
};

}  // namespace candela
