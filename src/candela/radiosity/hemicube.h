// The hemicube (Cohen & Greenberg 1985; Cohen & Wallace 1993 section 4.9): half a cube of
// half-width 1 at unit height over a point x, its top face N x N cells, each of its four sides
// N x N/2. Each cell has a delta form factor (FORMULAS.md section 3)
//   top cell at (x, y, 1):   dF = dA / (pi (x^2 + y^2 + 1)^2)
//   side cell at (x, 1, z):  dF = z dA / (pi (x^2 + z^2 + 1)^2)     (the same for all four)
// with dA = (2/N)^2; the form factor from x to a patch is the sum of dF over the cells through
// which x sees that patch. Which patch that is, per cell, is the item buffer. Cohen & Greenberg
// filled it with a z-buffer; here one ray per cell centre is traced against the patch scene,
// which is what a z-buffer computes at the cell centres, without its depth quantisation.
//
// Discretisation error (documented bound, tested): the midpoint sums of dF exceed the exact
// hemisphere by 1.3e-4 (N = 64) to 1e-5 (N = 256) (FORMULAS.md); they are rescaled to sum to 1
// exactly, so the rows of a closed enclosure sum to 1. A cell whose centre sees patch k counts
// wholly for k, so only cells on k's projected outline can be wrong. A straight edge through a
// cell leaves at most half of it on the side its centre is not on (the cell is centrally
// symmetric), so such a cell is wrong by at most dF/2; near each of k's corners a few cells
// may be wrong by up to their whole dF, or covered without their centre or a neighbour's
// seeing k. Hence, per patch k:
//   |F_hemicube - F| <= 1/2 sum of dF over the outline cells of k
//                       + 2 (corners of k) max dF + 2e-5 F,
// the outline cells being those whose 4-neighbours on the same face see another item.
// accumulate() reports this bound.
#pragma once

#include <array>
#include <span>
#include <vector>

#include "candela/geometry/accel.h"
#include "candela/radiosity/patch_mesh.h"

namespace candela {

class Hemicube {
 public:
  // `resolution` N: even, >= 2.
  explicit Hemicube(int resolution);

  int resolution() const { return n_; }
  int cell_count() const { return static_cast<int>(delta_.size()); }
  // Cell c's centre in the local frame (z along the normal; x, y tangent), on the cube.
  const Vec3& cell_point(int c) const { return point_[static_cast<size_t>(c)]; }
  // Normalised delta form factor (all cells sum to 1) and the plain midpoint value.
  double delta(int c) const { return delta_[static_cast<size_t>(c)]; }
  double raw_delta(int c) const { return raw_[static_cast<size_t>(c)]; }
  // Sums of the plain midpoint values over the top face and over one side face.
  double raw_top_sum() const { return raw_top_; }
  double raw_side_sum() const { return raw_side_; }

  // Renders the item buffer seen from x (unit normal n) through `accel` (built on
  // mesh.patch_scene()) and adds weight * dF of every cell to row[leaf] of the leaf seen there;
  // with a non-empty `bound`, also weight * (the outline bound above) to bound[leaf].
  // Returns the rays traced.
  uint64_t accumulate(const Accel& accel, const PatchMesh& mesh, const Vec3& x, const Vec3& n,
                      double weight, std::span<double> row, std::span<double> bound) const;

  // The item buffer alone: for every cell the leaf seen through its centre, or -1. Returns the
  // rays traced.
  uint64_t item_buffer(const Accel& accel, const PatchMesh& mesh, const Vec3& x, const Vec3& n,
                       std::vector<int>& items) const;
  // The in-face 4-neighbours of cell c (-1 past the face's border).
  const std::array<int, 4>& neighbours(int c) const { return neighbours_[static_cast<size_t>(c)]; }
  double max_delta() const { return max_delta_; }  // the top centre's normalised dF

 private:
  int n_;
  std::vector<Vec3> point_;
  std::vector<double> delta_, raw_;
  double raw_top_ = 0.0, raw_side_ = 0.0, max_delta_ = 0.0;
  // For the outline test: the in-face neighbours of a cell (-1 at the face's border).
  std::vector<std::array<int, 4>> neighbours_;
};

}  // namespace candela
