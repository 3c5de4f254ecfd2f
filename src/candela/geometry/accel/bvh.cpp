// Bounding volume hierarchy built with the binned surface area heuristic (Wald 2007, "On fast
// Construction of SAH-based Bounding Volume Hierarchies"): at each node the primitives'
// centroids are binned into 16 intervals along each axis, and the split between two bins that
// minimises C_trav + (A_L N_L + A_R N_R) / A (MacDonald & Booth 1990) is taken, or a leaf where
// that is no cheaper than N tests. Nodes are stored depth first (the left child follows its
// parent) and traversed front to back: both children's boxes are tested, the nearer visited
// first and the farther kept on a stack with its entry distance (skipped if a hit has come
// closer since).
#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "candela/geometry/accel/structure.h"

namespace candela::accel {

namespace {

constexpr int kBins = 16;
constexpr double kTraversalCost = 1.0;  // relative to one primitive test
constexpr uint32_t kMaxLeaf = 8;        // a leaf may hold more only where splitting fails
constexpr int kSahDepth = 48;           // below this depth, median splits bound the depth
constexpr int kStackSize = 128;

struct Node {
  BoxF box;
  uint32_t offset;  // leaf: first index into order_; interior: the right child
  uint32_t count;   // leaf: primitives (> 0); interior: 0
};

class Bvh final : public TraversedStructure<Bvh> {
 public:
  explicit Bvh(const Primitives& prims);
  template <bool kAny>
  bool traverse(const TraversalRay& ray, PrimHit& hit, TraversalStats* stats) const;

 private:
  uint32_t build(uint32_t begin, uint32_t end, int depth);

  const Primitives& prims_;
  std::vector<Node> nodes_;
  std::vector<uint32_t> order_;  // primitive indices, leaf by leaf
  // The triangles in the same order (entries of spheres unused), so that a leaf's triangles are
  // tested from consecutive memory, not through order_.
  std::vector<TriangleF> leaf_triangles_;
  uint32_t triangle_count_ = 0;  // flat primitives below this are triangles (primitives.h)
  std::vector<Vec3f> centroids_;
};

Bvh::Bvh(const Primitives& prims) : prims_(prims) {
  const auto n = static_cast<uint32_t>(prims.size());
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), 0u);
  centroids_.resize(n);
  for (uint32_t i = 0; i < n; ++i) centroids_[i] = prims.bounds(i).centre();
  nodes_.reserve(n > 0 ? 2 * n : 1);
  if (n > 0) build(0, n, 0);
  centroids_ = {};
  nodes_.shrink_to_fit();
  triangle_count_ = static_cast<uint32_t>(prims.triangle_count());
  leaf_triangles_.resize(n);
  for (uint32_t i = 0; i < n; ++i)
    if (const TriangleF* tri = prims.triangle(order_[i])) leaf_triangles_[i] = *tri;

  // The report: SAH cost and shape of the tree (structure.h).
  const double root_area = nodes_.empty() ? 0.0 : nodes_[0].box.area();
  std::vector<int> depth(nodes_.size(), 0);
  for (size_t i = 0; i < nodes_.size(); ++i) {
    const Node& node = nodes_[i];
    const double p = root_area > 0.0 ? node.box.area() / root_area : 1.0;
    if (node.count) {
      ++report_.leaves;
      report_.references += node.count;
      report_.sah_cost += p * node.count;
    } else {
      report_.sah_cost += p * kTraversalCost;
      depth[i + 1] = depth[node.offset] = depth[i] + 1;
    }
    report_.max_depth = std::max(report_.max_depth, depth[i]);
  }
  report_.nodes = nodes_.size();
  report_.memory_bytes = nodes_.capacity() * sizeof(Node) + order_.capacity() * sizeof(uint32_t) +
                         leaf_triangles_.capacity() * sizeof(TriangleF);
  report_.detail = "binned SAH, 16 bins on each axis, leaves of up to 8";
}

uint32_t Bvh::build(uint32_t begin, uint32_t end, int depth) {
  const auto index = static_cast<uint32_t>(nodes_.size());
  nodes_.push_back({});
  BoxF box, cbox;
  for (uint32_t i = begin; i < end; ++i) {
    box.extend(prims_.bounds(order_[i]));
    cbox.extend(centroids_[order_[i]]);
  }
  const uint32_t n = end - begin;
  nodes_[index].box = box;
  const auto leaf = [&] {
    nodes_[index].offset = begin;
    nodes_[index].count = n;
    return index;
  };
  if (n == 1 || (n <= kMaxLeaf && depth >= kSahDepth)) return leaf();

  // Binned SAH over the three axes.
  int best_axis = -1, best_bin = 0;
  double best_cost = static_cast<double>(n);  // the leaf's cost
  const double area = std::max<double>(box.area(), 1e-30);
  if (depth < kSahDepth) {
    for (int axis = 0; axis < 3; ++axis) {
      const float lo = cbox.lo[axis], extent = cbox.hi[axis] - cbox.lo[axis];
      if (!(extent > 0.0f)) continue;
      const float scale = static_cast<float>(kBins) / extent;
      std::array<BoxF, kBins> bins{};
      std::array<uint32_t, kBins> counts{};
      for (uint32_t i = begin; i < end; ++i) {
        const uint32_t p = order_[i];
        const int b = std::min(kBins - 1, static_cast<int>((centroids_[p][axis] - lo) * scale));
        ++counts[b];
        bins[b].extend(prims_.bounds(p));
      }
      // Sweeps from the right, then from the left (Wald 2007, section 3.2).
      std::array<double, kBins> right_cost{};
      BoxF acc;
      uint32_t count = 0;
      for (int b = kBins - 1; b > 0; --b) {
        acc.extend(bins[b]);
        count += counts[b];
        right_cost[b] = static_cast<double>(acc.area()) * count;
      }
      acc = BoxF{};
      count = 0;
      for (int b = 0; b < kBins - 1; ++b) {
        acc.extend(bins[b]);
        count += counts[b];
        if (count == 0 || count == n) continue;
        const double cost =
            kTraversalCost + (static_cast<double>(acc.area()) * count + right_cost[b + 1]) / area;
        if (cost < best_cost) {
          best_cost = cost;
          best_axis = axis;
          best_bin = b;
        }
      }
    }
    if (best_axis < 0 && n <= kMaxLeaf) return leaf();
  }

  uint32_t mid = begin;
  if (best_axis >= 0) {
    const float lo = cbox.lo[best_axis];
    const float scale = static_cast<float>(kBins) / (cbox.hi[best_axis] - lo);
    mid = static_cast<uint32_t>(
        std::partition(order_.begin() + begin, order_.begin() + end,
                       [&](uint32_t p) {
                         const int b = std::min(
                             kBins - 1, static_cast<int>((centroids_[p][best_axis] - lo) * scale));
                         return b <= best_bin;
                       }) -
        order_.begin());
  }
  if (mid == begin || mid == end) {
    // No SAH split (all centroids in one bin, too deep, or a leaf too large): the median along
    // the largest centroid extent, which bounds the depth by log2 n.
    if (n <= kMaxLeaf) return leaf();
    const Vec3f e = cbox.hi - cbox.lo;
    const int axis = e.x >= e.y && e.x >= e.z ? 0 : (e.y >= e.z ? 1 : 2);
    mid = begin + n / 2;
    std::nth_element(
        order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
        [&](uint32_t a, uint32_t b) { return centroids_[a][axis] < centroids_[b][axis]; });
  }
  build(begin, mid, depth + 1);
  const uint32_t right = build(mid, end, depth + 1);
  nodes_[index].offset = right;
  nodes_[index].count = 0;
  return index;
}

template <bool kAny>
bool Bvh::traverse(const TraversalRay& ray, PrimHit& hit, TraversalStats* stats) const {
  if (nodes_.empty()) return false;
  QueryCount count(stats);
  bool found = false;
  struct Entry {
    uint32_t node;
    float t;
  };
  Entry stack[kStackSize];
  int sp = 0;
  float t0 = 0.0f, t1 = 0.0f;
  if (clip_to_box(ray, nodes_[0].box, static_cast<float>(hit.t), t0, t1)) stack[sp++] = {0, t0};
  while (sp > 0) {
    const Entry e = stack[--sp];
    if (static_cast<double>(e.t) > hit.t) continue;  // a closer hit since it was pushed
    uint32_t index = e.node;
    for (;;) {
      const Node& node = nodes_[index];
      ++count.nodes;
      if (node.count) {
        for (uint32_t i = node.offset; i < node.offset + node.count; ++i) {
          ++count.primitives;
          const uint32_t p = order_[i];
          bool h;
          if (p < triangle_count_) {
            float t, u, v;
            h = intersect_triangle_f(leaf_triangles_[i], ray.o, ray.d, ray.t_min, hit.t, t, u, v);
            if (h) hit = PrimHit{p, static_cast<double>(t), u, v};
          } else {
            h = prims_.intersect(p, ray, hit);
          }
          if (h) {
            found = true;
            if constexpr (kAny) return true;
          }
        }
        break;
      }
      const float t_far = static_cast<float>(hit.t);
      float l0 = 0.0f, l1 = 0.0f, r0 = 0.0f, r1 = 0.0f;
      const bool left = clip_to_box(ray, nodes_[index + 1].box, t_far, l0, l1);
      const bool right = clip_to_box(ray, nodes_[node.offset].box, t_far, r0, r1);
      if (left && right) {
        const bool left_first = l0 <= r0;
        stack[sp++] = left_first ? Entry{node.offset, r0} : Entry{index + 1, l0};
        index = left_first ? index + 1 : node.offset;
      } else if (left) {
        index = index + 1;
      } else if (right) {
        index = node.offset;
      } else {
        break;
      }
    }
  }
  return found;
}

}  // namespace

std::unique_ptr<Structure> build_bvh(const Primitives& prims) {
  return std::make_unique<Bvh>(prims);
}

}  // namespace candela::accel
