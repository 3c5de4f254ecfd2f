#include "candela/photon/point_grid.h"

#include <algorithm>
#include <cmath>

namespace candela {

size_t PointGrid::bucket(int64_t x, int64_t y, int64_t z) const {
  // Teschner et al. 2003, "Optimized Spatial Hashing for Collision Detection of Deformable
  // Objects": (x p1 xor y p2 xor z p3) mod n.
  const uint64_t h = (static_cast<uint64_t>(x) * 73856093u) ^
                     (static_cast<uint64_t>(y) * 19349663u) ^
                     (static_cast<uint64_t>(z) * 83492791u);
  return static_cast<size_t>(h % (offsets_.size() - 1));
}

PointGrid::PointGrid(std::span<const Vec3> centers, std::span<const double> radii) {
  double max_r = 0.0;
  Vec3 lo(kInfinity);
  for (size_t i = 0; i < centers.size(); ++i)
    if (radii[i] > 0.0) {
      max_r = std::max(max_r, radii[i]);
      lo = glm::min(lo, centers[i] - Vec3(radii[i]));
    }
  if (!(max_r > 0.0)) return;
  lo_ = lo;
  inv_cell_ = 1.0 / max_r;
  offsets_.assign(std::max<size_t>(centers.size(), 1) + 1, 0);
  // Two passes (count, then fill) of every (bucket, point) pair: a counting sort.
  const auto for_cells = [&](size_t i, auto&& fn) {
    const Vec3 a = (centers[i] - Vec3(radii[i]) - lo_) * inv_cell_;
    const Vec3 b = (centers[i] + Vec3(radii[i]) - lo_) * inv_cell_;
    for (int64_t z = static_cast<int64_t>(std::floor(a.z));
         z <= static_cast<int64_t>(std::floor(b.z)); ++z)
      for (int64_t y = static_cast<int64_t>(std::floor(a.y));
           y <= static_cast<int64_t>(std::floor(b.y)); ++y)
        for (int64_t x = static_cast<int64_t>(std::floor(a.x));
             x <= static_cast<int64_t>(std::floor(b.x)); ++x)
          fn(bucket(x, y, z));
  };
  // Calls fn(bucket, point) once per bucket of each point (two of its cells may share one).
  std::vector<size_t> seen;
  const auto for_buckets = [&](auto&& fn) {
    for (size_t i = 0; i < centers.size(); ++i) {
      if (!(radii[i] > 0.0)) continue;
      seen.clear();
      for_cells(i, [&](size_t b) {
        if (std::find(seen.begin(), seen.end(), b) != seen.end()) return;
        seen.push_back(b);
        fn(b, i);
      });
    }
  };
  for_buckets([&](size_t b, size_t) { ++offsets_[b + 1]; });
  for (size_t b = 1; b < offsets_.size(); ++b) offsets_[b] += offsets_[b - 1];
  items_.resize(offsets_.back());
  std::vector<uint32_t> fill(offsets_.begin(), offsets_.end() - 1);
  for_buckets([&](size_t b, size_t i) { items_[fill[b]++] = static_cast<uint32_t>(i); });
}

std::span<const uint32_t> PointGrid::candidates(const Vec3& p) const {
  if (offsets_.empty()) return {};
  const Vec3 c = (p - lo_) * inv_cell_;
  if (!(c.x >= 0.0 && c.y >= 0.0 && c.z >= 0.0)) return {};
  const size_t b =
      bucket(static_cast<int64_t>(std::floor(c.x)), static_cast<int64_t>(std::floor(c.y)),
             static_cast<int64_t>(std::floor(c.z)));
  return std::span<const uint32_t>(items_.data() + offsets_[b], offsets_[b + 1] - offsets_[b]);
}

}  // namespace candela
