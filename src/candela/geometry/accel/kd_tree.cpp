// kd-tree built with the surface area heuristic in O(N log N) (Wald & Havran 2006, "On building
// fast kd-Trees for Ray Tracing, and on doing that in O(N log N)"): the primitives' box edges
// ("events": start, end, or planar for a box flat in that axis) are sorted once per axis; each
// node sweeps its sorted events to find the plane of least cost
//   C = lambda (K_T + K_I (P_L N_L + P_R N_R)),  P = A(V_side) / A(V),
// lambda = 0.8 when one side is empty (the bonus for cutting off empty space), planar
// primitives put on the cheaper side, and stops where C > K_I N. Splitting keeps the events'
// order: events of primitives on one side go to that side unchanged; those of straddling
// primitives are made again from their boxes clipped to each child, sorted and merged. Here the
// box is clipped, not the triangle (Wald & Havran's "perfect splits"), so a straddling triangle
// may be kept in a child it only touches by its box.
// Traversal is pbrt-v3's (KdTreeAccel::Intersect, after Jansen 1986 and Arvo 1988): the ray's
// parametric range is cut at each split plane, the near child visited first, the far one kept
// with its range, and the walk ends when the closest hit lies before the next range.
#include <algorithm>
#include <cmath>

#include "candela/geometry/accel/structure.h"

namespace candela::accel {

namespace {

constexpr double kTraversal = 15.0;  // K_T, Wald & Havran 2006, section 6
constexpr double kIntersect = 20.0;  // K_I
constexpr double kEmptyBonus = 0.8;  // lambda for a split with an empty side
constexpr int kStackSize = 64;

enum EventType : uint8_t { kEnd = 0, kPlanar = 1, kStart = 2 };  // sorted in this order
struct Event {
  float pos;
  uint32_t prim;
  EventType type;
  bool operator<(const Event& o) const { return pos < o.pos || (pos == o.pos && type < o.type); }
};
using Events = std::vector<Event>;

enum Side : uint8_t { kBoth = 0, kLeftOnly = 1, kRightOnly = 2 };

// 8 bytes a node as pbrt-v3's KdAccelNode: an interior node's split position, or a leaf's
// first index into prims_; bits 0-1 the axis (3: leaf), bits 2-31 the above child or the
// leaf's primitive count.
struct Node {
  union {
    float split;
    uint32_t first;
  };
  uint32_t bits;
  bool leaf() const { return (bits & 3u) == 3u; }
  int axis() const { return static_cast<int>(bits & 3u); }
  uint32_t above() const { return bits >> 2; }
  uint32_t count() const { return bits >> 2; }
};

void add_events(Events (&events)[3], uint32_t prim, const BoxF& b) {
  for (int k = 0; k < 3; ++k) {
    if (b.lo[k] == b.hi[k]) {
      events[k].push_back({b.lo[k], prim, kPlanar});
    } else {
      events[k].push_back({b.lo[k], prim, kStart});
      events[k].push_back({b.hi[k], prim, kEnd});
    }
  }
}

BoxF clip(const BoxF& a, const BoxF& b) {
  BoxF c;
  c.lo = glm::max(a.lo, b.lo);
  c.hi = glm::min(a.hi, b.hi);
  return c;
}

class KdTree final : public TraversedStructure<KdTree> {
 public:
  explicit KdTree(const Primitives& prims);
  template <bool kAny>
  bool traverse(const TraversalRay& ray, PrimHit& hit, TraversalStats* stats) const;

 private:
  struct Plane {
    int axis = -1;
    float pos = 0.0f;
    bool planar_left = true;
    double cost = kInfinity;
  };
  Plane find_plane(const Events (&events)[3], const BoxF& v, size_t n) const;
  void build(Events (&events)[3], const BoxF& v, size_t n, int depth);
  void make_leaf(const Events& events, size_t n);

  const Primitives& prims_;
  BoxF bounds_;
  std::vector<Node> nodes_;
  std::vector<uint32_t> prims_in_leaves_;
  std::vector<Side> side_;  // build scratch, by primitive
  int max_depth_ = 0;
  double sah_ = 0.0, root_area_ = 0.0;
};

KdTree::KdTree(const Primitives& prims) : prims_(prims) {
  const auto n = static_cast<uint32_t>(prims.size());
  bounds_ = prims.scene_bounds();
  Events events[3];
  for (Events& e : events) e.reserve(2 * static_cast<size_t>(n));
  for (uint32_t i = 0; i < n; ++i) add_events(events, i, prims.bounds(i));
  for (Events& e : events) std::sort(e.begin(), e.end());
  side_.assign(n, kBoth);
  // pbrt-v3's depth limit, 8 + 1.3 log2 N (within the traversal stack).
  max_depth_ =
      std::min(kStackSize - 1,
               static_cast<int>(std::lround(8.0 + 1.3 * std::log2(std::max<double>(n, 1.0)))));
  root_area_ = bounds_.area();
  if (n > 0) build(events, bounds_, n, 0);
  side_ = {};
  nodes_.shrink_to_fit();
  prims_in_leaves_.shrink_to_fit();
  report_.nodes = nodes_.size();
  report_.references = prims_in_leaves_.size();
  report_.sah_cost = sah_;
  report_.memory_bytes =
      nodes_.capacity() * sizeof(Node) + prims_in_leaves_.capacity() * sizeof(uint32_t);
  report_.detail =
      "SAH, K_T = 15, K_I = 20, empty bonus 0.8, depth limit " + std::to_string(max_depth_);
}

KdTree::Plane KdTree::find_plane(const Events (&events)[3], const BoxF& v, size_t n) const {
  Plane best;
  const double area = v.area();
  if (!(area > 0.0)) return best;
  const Vec3f d = v.hi - v.lo;
  for (int k = 0; k < 3; ++k) {
    const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
    // A(V_L) = 2 (d1 d2 + (d1 + d2) x) for the plane at x from v.lo[k].
    const double face = static_cast<double>(d[k1]) * d[k2],
                 rim = static_cast<double>(d[k1]) + d[k2];
    size_t nl = 0, nr = n;
    const Events& e = events[k];
    for (size_t i = 0; i < e.size();) {
      const float p = e[i].pos;
      size_t ends = 0, planars = 0, starts = 0;
      while (i < e.size() && e[i].pos == p && e[i].type == kEnd) ++ends, ++i;
      while (i < e.size() && e[i].pos == p && e[i].type == kPlanar) ++planars, ++i;
      while (i < e.size() && e[i].pos == p && e[i].type == kStart) ++starts, ++i;
      nr -= planars + ends;
      if (p > v.lo[k] && p < v.hi[k]) {
        const double x = static_cast<double>(p) - v.lo[k];
        const double pl = 2.0 * (face + rim * x) / area;
        const double pr = 2.0 * (face + rim * (static_cast<double>(d[k]) - x)) / area;
        const auto cost = [&](size_t l, size_t r) {
          const double lambda = (l == 0 || r == 0) ? kEmptyBonus : 1.0;
          return lambda * (kTraversal + kIntersect * (pl * static_cast<double>(l) +
                                                      pr * static_cast<double>(r)));
        };
        const double left = cost(nl + planars, nr), right = cost(nl, nr + planars);
        if (left < best.cost) best = {k, p, true, left};
        if (right < best.cost) best = {k, p, false, right};
      }
      nl += starts + planars;
    }
  }
  return best;
}

void KdTree::make_leaf(const Events& events, size_t n) {
  Node node;
  node.first = static_cast<uint32_t>(prims_in_leaves_.size());
  node.bits = (static_cast<uint32_t>(n) << 2) | 3u;
  // Each primitive once: its start or planar event (an end always has a start before it).
  for (const Event& e : events)
    if (e.type != kEnd) prims_in_leaves_.push_back(e.prim);
  nodes_.push_back(node);
  ++report_.leaves;
}

void KdTree::build(Events (&events)[3], const BoxF& v, size_t n, int depth) {
  report_.max_depth = std::max(report_.max_depth, depth);
  const double p = root_area_ > 0.0 ? v.area() / root_area_ : 1.0;
  const Plane plane = depth < max_depth_ ? find_plane(events, v, n) : Plane{};
  if (plane.axis < 0 || plane.cost > kIntersect * static_cast<double>(n)) {
    sah_ += p * static_cast<double>(n);
    make_leaf(events[0], n);
    return;
  }
  sah_ += p * 1.0;

  // Classify (Wald & Havran, section 5.3): both, unless an event on the split axis puts the
  // primitive wholly on one side.
  const int k = plane.axis;
  for (const Event& e : events[k]) side_[e.prim] = kBoth;
  for (const Event& e : events[k]) {
    if (e.type == kEnd && e.pos <= plane.pos)
      side_[e.prim] = kLeftOnly;
    else if (e.type == kStart && e.pos >= plane.pos)
      side_[e.prim] = kRightOnly;
    else if (e.type == kPlanar) {
      if (e.pos < plane.pos || (e.pos == plane.pos && plane.planar_left))
        side_[e.prim] = kLeftOnly;
      else
        side_[e.prim] = kRightOnly;
    }
  }
  BoxF vl = v, vr = v;
  vl.hi[k] = vr.lo[k] = plane.pos;

  // Split the sorted lists; the straddling primitives' events are made anew from their boxes
  // clipped to each child.
  Events left[3], right[3], new_left[3], new_right[3];
  std::vector<uint32_t> both;
  size_t nl = 0, nr = 0;
  for (const Event& e : events[k]) {
    if (e.type == kEnd) continue;
    if (side_[e.prim] == kLeftOnly)
      ++nl;
    else if (side_[e.prim] == kRightOnly)
      ++nr;
    else
      both.push_back(e.prim);
  }
  for (int a = 0; a < 3; ++a) {
    left[a].reserve(2 * (nl + both.size()));
    right[a].reserve(2 * (nr + both.size()));
    for (const Event& e : events[a]) {
      if (side_[e.prim] == kLeftOnly)
        left[a].push_back(e);
      else if (side_[e.prim] == kRightOnly)
        right[a].push_back(e);
    }
    Events().swap(events[a]);  // this node's lists are not needed any more
  }
  for (const uint32_t prim : both) {
    const BoxF& b = prims_.bounds(prim);
    add_events(new_left, prim, clip(b, vl));
    add_events(new_right, prim, clip(b, vr));
  }
  for (int a = 0; a < 3; ++a) {
    for (auto [list, extra] :
         {std::pair{&left[a], &new_left[a]}, std::pair{&right[a], &new_right[a]}}) {
      std::sort(extra->begin(), extra->end());
      const auto mid = static_cast<std::ptrdiff_t>(list->size());
      list->insert(list->end(), extra->begin(), extra->end());
      std::inplace_merge(list->begin(), list->begin() + mid, list->end());
      Events().swap(*extra);
    }
  }

  const auto index = static_cast<uint32_t>(nodes_.size());
  nodes_.push_back({});
  nodes_[index].split = plane.pos;
  build(left, vl, nl + both.size(), depth + 1);
  nodes_[index].bits = (static_cast<uint32_t>(nodes_.size()) << 2) | static_cast<uint32_t>(k);
  build(right, vr, nr + both.size(), depth + 1);
}

template <bool kAny>
bool KdTree::traverse(const TraversalRay& ray, PrimHit& hit, TraversalStats* stats) const {
  float t_min = 0.0f, t_max = 0.0f;
  if (nodes_.empty() || !clip_to_box(ray, bounds_, static_cast<float>(hit.t), t_min, t_max))
    return false;
  struct Todo {
    uint32_t node;
    float t_min, t_max;
  };
  Todo todo[kStackSize];
  int sp = 0;
  QueryCount count(stats);
  bool found = false;
  uint32_t index = 0;
  for (;;) {
    if (hit.t < static_cast<double>(t_min)) break;
    const Node& node = nodes_[index];
    ++count.nodes;
    if (!node.leaf()) {
      const int a = node.axis();
      const uint32_t below = index + 1, above = node.above();
      if (ray.d[a] == 0.0f) {  // parallel to the plane: stays on its side
        index = ray.o[a] <= node.split ? below : above;
        continue;
      }
      const float t_plane = (node.split - ray.o[a]) * ray.inv_d[a];
      const bool below_first =
          ray.o[a] < node.split || (ray.o[a] == node.split && ray.d[a] <= 0.0f);
      const uint32_t first = below_first ? below : above, second = below_first ? above : below;
      if (t_plane > t_max || t_plane <= 0.0f) {
        index = first;
      } else if (t_plane < t_min) {
        index = second;
      } else {
        todo[sp++] = {second, t_plane, t_max};  // depth <= max_depth_ < kStackSize
        index = first;
        t_max = t_plane;
      }
      continue;
    }
    const uint32_t end = node.first + node.count();
    for (uint32_t i = node.first; i < end; ++i) {
      ++count.primitives;
      if (prims_.intersect(prims_in_leaves_[i], ray, hit)) {
        found = true;
        if constexpr (kAny) return true;
      }
    }
    if (sp == 0) break;
    --sp;
    index = todo[sp].node;
    t_min = todo[sp].t_min;
    t_max = todo[sp].t_max;
  }
  return found;
}

}  // namespace

std::unique_ptr<Structure> build_kd_tree(const Primitives& prims) {
  return std::make_unique<KdTree>(prims);
}

}  // namespace candela::accel
