#include "candela/scene/triangulate.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace candela {

namespace {

// Orientation tests are on twice-areas; values within this fraction of size^2 count as zero.
constexpr double kAreaEpsilon = 1e-12;

double cross2(const Vec2& a, const Vec2& b) {
  return a.x * b.y - a.y * b.x;
}

// > 0 if a, b, c turn counter-clockwise (twice the signed area of the triangle).
double orient(const Vec2& a, const Vec2& b, const Vec2& c) {
  return cross2(b - a, c - a);
}

double bbox_diagonal(std::span<const Vec3> points) {
  Vec3 lo(kInfinity), hi(-kInfinity);
  for (const Vec3& p : points) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  return glm::length(hi - lo);
}

// Closed-segment intersection with tolerance (Cormen et al., Introduction to Algorithms,
// section 33.1, SEGMENTS-INTERSECT).
class SegmentTest {
 public:
  explicit SegmentTest(double eps) : eps_(eps) {}
  bool intersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) const {
    const int d1 = sign(orient(c, d, a)), d2 = sign(orient(c, d, b));
    const int d3 = sign(orient(a, b, c)), d4 = sign(orient(a, b, d));
    if (d1 * d2 < 0 && d3 * d4 < 0) return true;
    return (d1 == 0 && on_segment(c, d, a)) || (d2 == 0 && on_segment(c, d, b)) ||
           (d3 == 0 && on_segment(a, b, c)) || (d4 == 0 && on_segment(a, b, d));
  }
  int sign(double v) const { return v > eps_ ? 1 : (v < -eps_ ? -1 : 0); }

 private:
  // r is collinear with p-q; is it within the segment's bounding box?
  bool on_segment(const Vec2& p, const Vec2& q, const Vec2& r) const {
    const double tol = std::sqrt(eps_);
    return r.x >= std::min(p.x, q.x) - tol && r.x <= std::max(p.x, q.x) + tol &&
           r.y >= std::min(p.y, q.y) - tol && r.y <= std::max(p.y, q.y) + tol;
  }
  double eps_;
};

// Closed triangle test for a counter-clockwise triangle.
bool in_triangle(const SegmentTest& t, const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {
  return t.sign(orient(a, b, p)) >= 0 && t.sign(orient(b, c, p)) >= 0 &&
         t.sign(orient(c, a, p)) >= 0;
}

// The checks shared by polygons and quads: vertex count, zero area, planarity. Sets the unit
// normal and the plane distance of `result`; returns the error, if any.
std::string check_plane(std::span<const Vec3> points, const TriangulateOptions& options,
                        Triangulation& result) {
  const std::size_t n = points.size();
  if (n < 3) return fmt::format("a polygon needs at least 3 vertices, found {}", n);
  const double diagonal = bbox_diagonal(points);
  const Vec3 normal = newell_normal(points);
  if (!(glm::length(normal) > kAreaEpsilon * diagonal * diagonal))
    return "the polygon has zero area (its vertices are collinear or coincide)";
  result.normal = glm::normalize(normal);
  result.size = diagonal;
  Vec3 centroid(0.0);
  for (const Vec3& p : points) centroid += p / static_cast<double>(n);
  std::size_t farthest = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double distance = std::abs(glm::dot(points[i] - centroid, result.normal));
    if (distance > result.plane_distance) {
      result.plane_distance = distance;
      farthest = i;
    }
  }
  if (options.require_planar && !result.planar(options.planar_tolerance))
    return fmt::format(
        "the polygon is not planar: vertex {} is {:.3g} from its best-fit plane (tolerance "
        "{:.3g})",
        farthest, result.plane_distance, options.planar_tolerance * diagonal);
  return "";
}

}  // namespace

Vec3 newell_normal(std::span<const Vec3> points) {
  Vec3 n(0.0);
  const std::size_t count = points.size();
  // Relative to the first vertex, which keeps the sums small for polygons far from the origin.
  for (std::size_t i = 0; i < count; ++i) {
    const Vec3 a = points[i] - points[0], b = points[(i + 1) % count] - points[0];
    n += Vec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
  }
  return n;
}

bool is_degenerate_triangle(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double longest2 =
      std::max({glm::dot(b - a, b - a), glm::dot(c - a, c - a), glm::dot(c - b, c - b)});
  // twice area = longest * height; degenerate if height <= 1e-10 * longest.
  return !(twice_triangle_area(a, b, c) > 1e-10 * longest2);
}

Triangulation triangulate_polygon(std::span<const Vec3> points, const TriangulateOptions& options) {
  Triangulation result;
  result.error = check_plane(points, options, result);
  if (!result.ok()) return result;
  const int n = static_cast<int>(points.size());
  // Failures below keep the plane's normal and distance for the message's context.
  const auto failure = [&](std::string error) {
    Triangulation f = result;
    f.triangles.clear();
    f.error = std::move(error);
    return f;
  };

  // Project onto the plane with a right-handed basis (s, t, normal): the polygon is then
  // counter-clockwise in 2D, as it is seen from its front in 3D.
  Vec3 s, t;
  orthonormal_basis(result.normal, s, t);
  std::vector<Vec2> p(n);
  for (int i = 0; i < n; ++i) {
    const Vec3 d = points[i] - points[0];
    p[i] = Vec2(glm::dot(d, s), glm::dot(d, t));
  }
  const double diagonal = bbox_diagonal(points);
  const SegmentTest test(kAreaEpsilon * diagonal * diagonal);

  // Simple: no zero-length edge, no edge folding back onto its neighbour, no two non-adjacent
  // edges touching (which also rules out repeated vertices).
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n, k = (i + 2) % n;
    if (glm::length(p[j] - p[i]) <= 1e-12 * diagonal)
      return failure(fmt::format("vertices {} and {} coincide", i, j));
    if (n > 3 && test.sign(orient(p[i], p[j], p[k])) == 0 && glm::dot(p[j] - p[i], p[k] - p[j]) < 0)
      return failure(
          fmt::format("the polygon is not simple: it folds back on itself at vertex {}", j));
  }
  for (int i = 0; i < n; ++i)
    for (int j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through the closing edge
      if (test.intersect(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n]))
        return failure(fmt::format("the polygon is not simple: edges {}-{} and {}-{} intersect", i,
                                   (i + 1) % n, j, (j + 1) % n));
    }

  std::vector<int> prev(n), next(n);
  for (int i = 0; i < n; ++i) {
    prev[i] = (i + n - 1) % n;
    next[i] = (i + 1) % n;
  }
  auto remove = [&](int i) {
    next[prev[i]] = next[i];
    prev[next[i]] = prev[i];
  };
  auto is_ear = [&](int i) {
    const int a = prev[i], c = next[i];
    if (test.sign(orient(p[a], p[i], p[c])) <= 0) return false;  // reflex or straight
    for (int j = next[c]; j != a; j = next[j])
      if (in_triangle(test, p[j], p[a], p[i], p[c])) return false;
    return true;
  };

  int remaining = n, current = 0;
  while (remaining > 3) {
    bool clipped = false;
    for (int tries = 0; tries < remaining; ++tries, current = next[current]) {
      const int a = prev[current], c = next[current];
      const bool straight = test.sign(orient(p[a], p[current], p[c])) == 0;
      if (!straight && !is_ear(current)) continue;
      // A vertex on a straight edge encloses no area: drop it without a triangle.
      if (!straight) result.triangles.emplace_back(a, current, c);
      remove(current);
      --remaining;
      current = a;  // its neighbours are the likeliest next ears (Eberly 2002)
      clipped = true;
      break;
    }
    if (!clipped) return failure("the polygon could not be triangulated (numerically degenerate)");
  }
  const int a = prev[current], c = next[current];
  if (test.sign(orient(p[a], p[current], p[c])) > 0) result.triangles.emplace_back(a, current, c);

  // The triangles must tile the polygon exactly: their areas add up to the polygon's.
  double polygon_area = 0.0, triangles_area = 0.0;
  for (int i = 0; i < n; ++i) polygon_area += cross2(p[i], p[(i + 1) % n]) / 2.0;
  for (const glm::ivec3& tri : result.triangles)
    triangles_area += orient(p[tri.x], p[tri.y], p[tri.z]) / 2.0;
  if (result.triangles.empty() || std::abs(triangles_area - polygon_area) > 1e-9 * polygon_area)
    return failure("the polygon could not be triangulated (numerically degenerate)");
  return result;
}

Triangulation triangulate_quad(std::span<const Vec3> points, const TriangulateOptions& options) {
  Triangulation result;
  if (points.size() != 4) {
    result.error = fmt::format("a quad needs exactly 4 vertices, found {}", points.size());
    return result;
  }
  result.error = check_plane(points, options, result);
  if (!result.ok()) return result;
  const glm::ivec3 halves[2] = {{0, 1, 2}, {0, 2, 3}};
  for (const glm::ivec3& h : halves) {
    const Vec3 &a = points[h.x], &b = points[h.y], &c = points[h.z];
    if (is_degenerate_triangle(a, b, c)) {
      result.error = fmt::format(
          "the quad's triangle ({}, {}, {}) has zero area; use a 'polygon' or a 'mesh' for a "
          "triangle",
          h.x, h.y, h.z);
      return result;
    }
    // For a non-planar quad too: a half facing away from the best-fit normal folds over.
    if (glm::dot(glm::cross(b - a, c - a), result.normal) <= 0.0) {
      result.error =
          "the quad is not convex or crosses itself: its diagonal from vertex 0 to vertex 2 "
          "lies outside it (reorder the vertices, or use a 'polygon')";
      return result;
    }
  }
  result.triangles = {halves[0], halves[1]};
  return result;
}

}  // namespace candela
