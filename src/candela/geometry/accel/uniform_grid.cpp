// Uniform grid (Cleary & Wyvill 1988, "Analysis of an algorithm for fast ray tracing using
// uniform space subdivision"; Fujimoto et al. 1986): the scene's box cut into equal cells,
// lambda N^(1/3) along its longest side with lambda = 3 (pbrt-v1's GridAccel rule; cells as
// close to cubes as the box allows), each cell listing the primitives whose boxes overlap it.
// A ray walks the cells it crosses in order with the 3D-DDA of Amanatides & Woo 1987 ("A Fast
// Voxel Traversal Algorithm for Ray Tracing") and stops in the first cell that holds a hit
// closer than the cell's far side. A primitive in several cells is tested in each (no
// mailboxing: the tests counted are the tests made).
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "candela/core/error.h"
#include "candela/geometry/accel/structure.h"

namespace candela::accel {

namespace {

constexpr double kLambda = 3.0;
constexpr int kMaxCellsPerAxis = 512;
constexpr double kMaxCells = 16.0 * 1024 * 1024;        // 64 MB of cell offsets
constexpr uint64_t kMaxReferences = uint64_t{1} << 28;  // 1 GB of references

class UniformGrid final : public TraversedStructure<UniformGrid> {
 public:
  explicit UniformGrid(const Primitives& prims);
  template <bool kAny>
  bool traverse(const TraversalRay& ray, PrimHit& hit, TraversalStats* stats) const;

 private:
  // The cells overlapping box b: [lo, hi] per axis.
  void cell_range(const BoxF& b, int (&lo)[3], int (&hi)[3]) const;
  size_t cell_index(const int (&c)[3]) const {
    return (static_cast<size_t>(c[2]) * static_cast<size_t>(n_[1]) + static_cast<size_t>(c[1])) *
               static_cast<size_t>(n_[0]) +
           static_cast<size_t>(c[0]);
  }

  const Primitives& prims_;
  BoxF bounds_;
  int n_[3] = {1, 1, 1};
  Vec3 cell_size_{1.0};
  std::vector<uint32_t> first_;  // cell c's primitives: refs_[first_[c], first_[c + 1])
  std::vector<uint32_t> refs_;
};

UniformGrid::UniformGrid(const Primitives& prims) : prims_(prims) {
  bounds_ = prims.scene_bounds();
  const size_t count = prims.size();
  if (count > 0) {
    const Vec3 extent = Vec3(bounds_.hi) - Vec3(bounds_.lo);
    const double longest = max_component(extent);
    double per_unit =
        longest > 0.0 ? kLambda * std::cbrt(static_cast<double>(count)) / longest : 0.0;
    for (;;) {
      for (int a = 0; a < 3; ++a)
        n_[a] =
            std::clamp(static_cast<int>(std::lround(extent[a] * per_unit)), 1, kMaxCellsPerAxis);
      if (static_cast<double>(n_[0]) * n_[1] * n_[2] <= kMaxCells) break;
      per_unit *= 0.9;
    }
    for (int a = 0; a < 3; ++a) cell_size_[a] = extent[a] > 0.0 ? extent[a] / n_[a] : 1.0;
  }
  const size_t cells = static_cast<size_t>(n_[0]) * n_[1] * n_[2];
  // Two passes: count the references of each cell, then fill them (compressed rows).
  std::vector<uint32_t> counts(cells + 1, 0);
  uint64_t total = 0;
  for (uint32_t i = 0; i < count; ++i) {
    int lo[3], hi[3];
    cell_range(prims.bounds(i), lo, hi);
    total += static_cast<uint64_t>(hi[0] - lo[0] + 1) * static_cast<uint64_t>(hi[1] - lo[1] + 1) *
             static_cast<uint64_t>(hi[2] - lo[2] + 1);
    if (total > kMaxReferences)
      throw InputError(fmt::format(
          "render.accel \"grid\": the {}x{}x{} grid would hold more than {} primitive references "
          "(primitives much larger than its cells); use \"bvh\" or \"kdtree\"",
          n_[0], n_[1], n_[2], kMaxReferences));
    for (int z = lo[2]; z <= hi[2]; ++z)
      for (int y = lo[1]; y <= hi[1]; ++y)
        for (int x = lo[0]; x <= hi[0]; ++x) ++counts[cell_index({x, y, z}) + 1];
  }
  first_.resize(cells + 1);
  first_[0] = 0;
  for (size_t c = 0; c < cells; ++c) first_[c + 1] = first_[c] + counts[c + 1];
  refs_.resize(total);
  std::vector<uint32_t> fill(first_.begin(), first_.end() - 1);
  for (uint32_t i = 0; i < count; ++i) {
    int lo[3], hi[3];
    cell_range(prims.bounds(i), lo, hi);
    for (int z = lo[2]; z <= hi[2]; ++z)
      for (int y = lo[1]; y <= hi[1]; ++y)
        for (int x = lo[0]; x <= hi[0]; ++x) refs_[fill[cell_index({x, y, z})]++] = i;
  }
  report_.nodes = cells;
  report_.references = refs_.size();
  const double cell_area = 2.0 * (cell_size_.x * cell_size_.y + cell_size_.y * cell_size_.z +
                                  cell_size_.z * cell_size_.x);
  const double root_area = std::max<double>(bounds_.area(), 1e-30);
  for (size_t c = 0; c < cells; ++c) {
    const uint32_t n = first_[c + 1] - first_[c];
    report_.leaves += n > 0;
    report_.sah_cost += cell_area / root_area * (1.0 + n);
  }
  report_.memory_bytes = first_.capacity() * sizeof(uint32_t) + refs_.capacity() * sizeof(uint32_t);
  report_.detail = fmt::format("{} x {} x {} cells (lambda = 3)", n_[0], n_[1], n_[2]);
}

void UniformGrid::cell_range(const BoxF& b, int (&lo)[3], int (&hi)[3]) const {
  for (int a = 0; a < 3; ++a) {
    const auto cell = [&](float x) {
      const double f = (static_cast<double>(x) - bounds_.lo[a]) / cell_size_[a];
      return std::clamp(static_cast<int>(std::floor(std::clamp(f, -1.0, 1e9))), 0, n_[a] - 1);
    };
    lo[a] = cell(b.lo[a]);
    hi[a] = cell(b.hi[a]);
  }
}

template <bool kAny>
bool UniformGrid::traverse(const TraversalRay& ray, PrimHit& hit, TraversalStats* stats) const {
  float f0 = 0.0f, f1 = 0.0f;
  if (refs_.empty() || !clip_to_box(ray, bounds_, static_cast<float>(hit.t), f0, f1)) return false;
  // The DDA in double: its distances accumulate over hundreds of cells.
  const Ray& r = *ray.ray;
  const double t0 = f0, t1 = f1;
  int cell[3], step[3], out[3];
  double t_next[3], t_delta[3];
  for (int a = 0; a < 3; ++a) {
    const double p = r.origin[a] + t0 * r.direction[a];
    const double lo = bounds_.lo[a];
    cell[a] = std::clamp(static_cast<int>(std::floor((p - lo) / cell_size_[a])), 0, n_[a] - 1);
    const double d = ray.d[a] == 0.0f ? 0.0 : r.direction[a];
    if (d > 0.0) {
      step[a] = 1;
      out[a] = n_[a];
      t_next[a] = (lo + (cell[a] + 1) * cell_size_[a] - r.origin[a]) / d;
      t_delta[a] = cell_size_[a] / d;
    } else if (d < 0.0) {
      step[a] = -1;
      out[a] = -1;
      t_next[a] = (lo + cell[a] * cell_size_[a] - r.origin[a]) / d;
      t_delta[a] = -cell_size_[a] / d;
    } else {
      step[a] = 0;
      out[a] = -2;
      t_next[a] = kInfinity;
      t_delta[a] = 0.0;
    }
  }
  QueryCount count(stats);
  bool found = false;
  for (;;) {
    ++count.nodes;
    const size_t c = cell_index(cell);
    for (uint32_t i = first_[c]; i < first_[c + 1]; ++i) {
      ++count.primitives;
      if (prims_.intersect(refs_[i], ray, hit)) {
        found = true;
        if constexpr (kAny) return true;
      }
    }
    {
      const int a =
          t_next[0] < t_next[1] ? (t_next[0] < t_next[2] ? 0 : 2) : (t_next[1] < t_next[2] ? 1 : 2);
      // A hit before the cell's far side is the closest: later cells lie beyond it.
      if (hit.t <= t_next[a] || t_next[a] > t1) break;
      cell[a] += step[a];
      if (cell[a] == out[a]) break;
      t_next[a] += t_delta[a];
    }
  }
  return found;
}

}  // namespace

std::unique_ptr<Structure> build_grid(const Primitives& prims) {
  return std::make_unique<UniformGrid>(prims);
}

}  // namespace candela::accel
