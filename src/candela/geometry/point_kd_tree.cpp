#include "candela/geometry/point_kd_tree.h"

#include <algorithm>
#include <tuple>

#include "candela/core/parallel.h"
#include "candela/core/render_control.h"

namespace candela {

namespace {

// Levels split one level at a time in parallel before the subtrees below become tasks of their
// own: 2^6 = 64 subtrees, enough to balance any thread count this renderer runs with.
constexpr int kParallelLevels = 6;

}  // namespace

PointKdTree::PointKdTree(std::span<const glm::vec3> points) {
  points_.resize(points.size());
  for (size_t i = 0; i < points.size(); ++i)
    points_[i] = Point{{points[i].x, points[i].y, points[i].z}, static_cast<uint32_t>(i)};
  if (points_.size() <= kLeaf) return;
  // The deepest node: ranges halve (the right half takes the odd point) until <= kLeaf.
  size_t s = points_.size();
  int depth = 0;
  while (s > kLeaf) {
    s = (s + 1) / 2;
    ++depth;
  }
  nodes_.resize((size_t{1} << depth) - 1);                 // the inner nodes, depths 0 .. depth - 1
  using Range = std::tuple<uint32_t, uint32_t, uint32_t>;  // node, begin, end
  std::vector<Range> level{{0u, 0u, static_cast<uint32_t>(points_.size())}};
  for (int l = 0; l < kParallelLevels && !level.empty(); ++l) {
    parallel_for(static_cast<int>(level.size()), [&](int i) {
      const auto [node, begin, end] = level[i];
      split_node(node, begin, end);
    });
    std::vector<Range> next;
    for (const auto& [node, begin, end] : level) {
      const uint32_t mid = begin + (end - begin) / 2;
      if (mid - begin > kLeaf) next.emplace_back(2 * node + 1, begin, mid);
      if (end - mid > kLeaf) next.emplace_back(2 * node + 2, mid, end);
    }
    level = std::move(next);
  }
  const std::atomic<bool>* stop = current_stop_flag();  // Ctrl-C or --time: the render won't run
  parallel_for(static_cast<int>(level.size()), [&](int i) {
    if (stop->load()) return;
    const auto [node, begin, end] = level[i];
    build(node, begin, end);
  });
}

void PointKdTree::split_node(uint32_t node, uint32_t begin, uint32_t end) {
  float lo[3] = {points_[begin].p[0], points_[begin].p[1], points_[begin].p[2]};
  float hi[3] = {lo[0], lo[1], lo[2]};
  for (uint32_t i = begin + 1; i < end; ++i)
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], points_[i].p[a]);
      hi[a] = std::max(hi[a], points_[i].p[a]);
    }
  uint32_t axis = 0;
  for (uint32_t a = 1; a < 3; ++a)
    if (hi[a] - lo[a] > hi[axis] - lo[axis]) axis = a;
  const uint32_t mid = begin + (end - begin) / 2;
  std::nth_element(points_.begin() + begin, points_.begin() + mid, points_.begin() + end,
                   [axis](const Point& a, const Point& b) { return a.p[axis] < b.p[axis]; });
  nodes_[node] = Node{points_[mid].p[axis], axis};
}

void PointKdTree::build(uint32_t node, uint32_t begin, uint32_t end) {
  if (end - begin <= kLeaf) return;
  split_node(node, begin, end);
  const uint32_t mid = begin + (end - begin) / 2;
  build(2 * node + 1, begin, mid);
  build(2 * node + 2, mid, end);
}

// Points before mid lie at or below the split, points from mid at or above: the far side is
// at least |q - split| away, so it is skipped when diff^2 >= the current worst distance (float
// subtraction and squaring are monotonic, so the test is exact for the float distances).
template <class Visit>
void PointKdTree::descend(uint32_t node, uint32_t begin, uint32_t end, const float* q, Visit& visit,
                          const float& worst) const {
  if (end - begin <= kLeaf) {
    for (uint32_t i = begin; i < end; ++i) {
      const Point& p = points_[i];
      const float dx = p.p[0] - q[0], dy = p.p[1] - q[1], dz = p.p[2] - q[2];
      const float d2 = dx * dx + dy * dy + dz * dz;
      if (d2 < worst) visit(d2, p.index);
    }
    return;
  }
  const uint32_t mid = begin + (end - begin) / 2;
  const Node& n = nodes_[node];
  const float diff = q[n.axis] - n.split;
  if (diff < 0.0f) {
    descend(2 * node + 1, begin, mid, q, visit, worst);
    if (diff * diff < worst) descend(2 * node + 2, mid, end, q, visit, worst);
  } else {
    descend(2 * node + 2, mid, end, q, visit, worst);
    if (diff * diff < worst) descend(2 * node + 1, begin, mid, q, visit, worst);
  }
}

void PointKdTree::nearest(const glm::vec3& q, uint32_t k, float max_d2,
                          std::vector<KdNeighbor>* out, float hint_d2) const {
  out->clear();
  if (points_.empty() || k == 0) return;
  const auto less = [](const KdNeighbor& a, const KdNeighbor& b) { return a.d2 < b.d2; };
  if (hint_d2 > 0.0f) {
    const float r2 = std::min(max_d2, 1.5f * hint_d2);
    within(q, r2, out);
    if (out->size() >= k || r2 >= max_d2) {
      // Every point nearer than the k-th lies within r2: select the k nearest.
      if (out->size() > k) {
        std::nth_element(out->begin(), out->begin() + (k - 1), out->end(), less);
        out->resize(k);
        std::swap(out->front(), out->back());
      } else if (!out->empty()) {
        std::swap(out->front(), *std::max_element(out->begin(), out->end(), less));
      }
      return;
    }
    out->clear();
  }
  const float qa[3] = {q.x, q.y, q.z};
  float worst = max_d2;
  auto visit = [&](float d2, uint32_t index) {
    if (out->size() == k) {
      std::pop_heap(out->begin(), out->end(), less);
      out->back() = KdNeighbor{index, d2};
    } else {
      out->push_back(KdNeighbor{index, d2});
    }
    std::push_heap(out->begin(), out->end(), less);
    if (out->size() == k) worst = out->front().d2;
  };
  descend(0, 0, static_cast<uint32_t>(points_.size()), qa, visit, worst);
}

std::vector<uint32_t> PointKdTree::renumber_in_tree_order() {
  std::vector<uint32_t> old(points_.size());
  for (size_t i = 0; i < points_.size(); ++i) {
    old[i] = points_[i].index;
    points_[i].index = static_cast<uint32_t>(i);
  }
  return old;
}

void PointKdTree::within(const glm::vec3& q, float r2, std::vector<KdNeighbor>* out) const {
  out->clear();
  if (points_.empty()) return;
  const float qa[3] = {q.x, q.y, q.z};
  const float worst = r2;
  auto visit = [&](float d2, uint32_t index) { out->push_back(KdNeighbor{index, d2}); };
  descend(0, 0, static_cast<uint32_t>(points_.size()), qa, visit, worst);
}

}  // namespace candela
