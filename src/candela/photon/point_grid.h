// A hashed uniform grid over points with per-point radii, for SPPM's photon pass (Hachisuka &
// Jensen 2009 section 4.2; pbrt 3e section 16.2.5): each point is listed in every cell its
// sphere's bounding box overlaps (cells as large as the largest radius, so at most 8), in a
// table of as many buckets as points, indexed by a spatial hash (Teschner et al. 2003). A query
// returns the candidates of the one cell holding a position; hash collisions only add candidates
// that the caller's distance test rejects.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "candela/core/math.h"

namespace candela {

class PointGrid {
 public:
  PointGrid() = default;
  // centers[i] with radius radii[i]; points with radius 0 are left out.
  PointGrid(std::span<const Vec3> centers, std::span<const double> radii);
  // The indices of the points whose sphere may contain p.
  std::span<const uint32_t> candidates(const Vec3& p) const;
  bool empty() const { return offsets_.empty(); }

 private:
  size_t bucket(int64_t x, int64_t y, int64_t z) const;
  Vec3 lo_{0.0};
  double inv_cell_ = 1.0;
  std::vector<uint32_t> offsets_;  // bucket b's points: items_[offsets_[b] .. offsets_[b + 1])
  std::vector<uint32_t> items_;
};

}  // namespace candela
