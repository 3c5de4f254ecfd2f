// Ear-clipping triangulation: the triangles tile the polygon exactly (checked by area and by
// point sampling against an independent point-in-polygon test) and all face the polygon's front.
#include "candela/scene/triangulate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "candela/scene/transform.h"

namespace candela {
namespace {

::testing::AssertionResult contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "' lacks '" << part << "'";
}

std::vector<Vec3> xy(const std::vector<Vec2>& points, double z = 0.0) {
  std::vector<Vec3> out;
  for (const Vec2& p : points) out.emplace_back(p.x, p.y, z);
  return out;
}

// Shoelace formula: signed area, positive when counter-clockwise seen from +z.
double shoelace(const std::vector<Vec2>& p) {
  double a = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2 &u = p[i], &v = p[(i + 1) % p.size()];
    a += u.x * v.y - v.x * u.y;
  }
  return a / 2.0;
}

// Crossing-number point-in-polygon test (Haines, "Point in Polygon Strategies", Graphics Gems IV).
bool inside_polygon(const std::vector<Vec2>& poly, const Vec2& q) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2 &a = poly[i], &b = poly[j];
    if ((a.y > q.y) != (b.y > q.y) && q.x < (b.x - a.x) * (q.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

bool inside_triangle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& q) {
  auto side = [](const Vec2& u, const Vec2& v, const Vec2& w) {
    return (v.x - u.x) * (w.y - u.y) - (v.y - u.y) * (w.x - u.x);
  };
  const double d1 = side(a, b, q), d2 = side(b, c, q), d3 = side(c, a, q);
  return (d1 >= 0 && d2 >= 0 && d3 >= 0) || (d1 <= 0 && d2 <= 0 && d3 <= 0);
}

// The triangulation of a planar polygon in z = 0 must: face +z (counter-clockwise input), sum to
// the polygon's area, and cover each sample point inside the polygon exactly once and points
// outside never. Sample points are on an irrational-offset grid, off every edge.
void expect_exact_tiling(const std::vector<Vec2>& poly, std::size_t expected_triangles) {
  const std::vector<Vec3> points = xy(poly);
  const Triangulation t = triangulate_polygon(points);
  ASSERT_TRUE(t.ok()) << t.error;
  EXPECT_EQ(t.triangles.size(), expected_triangles);
  EXPECT_NEAR(glm::length(t.normal - Vec3(0, 0, 1)), 0.0, 1e-12);
  double area = 0.0;
  for (const glm::ivec3& tri : t.triangles) {
    const Vec3 n = glm::cross(points[tri.y] - points[tri.x], points[tri.z] - points[tri.x]);
    EXPECT_GT(glm::dot(glm::normalize(n), t.normal), 1.0 - 1e-12);
    area += glm::length(n) / 2.0;
  }
  EXPECT_NEAR(area, shoelace(poly), 1e-12 * std::abs(shoelace(poly)));
  Vec2 lo(kInfinity), hi(-kInfinity);
  for (const Vec2& p : poly) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const int n = 60;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Vec2 q = lo + (hi - lo) * Vec2((i + 0.5 + 0.0137) / n, (j + 0.5 + 0.0291) / n);
      int covered = 0;
      for (const glm::ivec3& tri : t.triangles)
        covered += inside_triangle(poly[tri.x], poly[tri.y], poly[tri.z], q);
      EXPECT_EQ(covered, inside_polygon(poly, q) ? 1 : 0) << "at " << q.x << ", " << q.y;
    }
}

TEST(Triangulate, Triangle) {
  expect_exact_tiling({{0, 0}, {1, 0}, {0, 1}}, 1);
}

TEST(Triangulate, ConvexRegularPolygon) {
  std::vector<Vec2> octagon;
  for (int i = 0; i < 8; ++i) octagon.emplace_back(std::cos(i * kPi / 4), std::sin(i * kPi / 4));
  expect_exact_tiling(octagon, 6);
  // Area of a regular n-gon of circumradius 1: n/2 sin(2 pi / n).
  EXPECT_NEAR(shoelace(octagon), 4.0 * std::sin(kPi / 4), 1e-12);
}

TEST(Triangulate, ConcaveL) {
  expect_exact_tiling({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}, 4);
}

TEST(Triangulate, ConcaveStar) {
  std::vector<Vec2> star;  // 5 points, radii 1 and 0.4
  for (int i = 0; i < 10; ++i) {
    const double r = i % 2 ? 0.4 : 1.0, a = kPi / 2 + i * kPi / 5;
    star.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  expect_exact_tiling(star, 8);
  // 10 triangles (centre, outer, inner), each 1/2 * 1 * 0.4 * sin(36 degrees).
  EXPECT_NEAR(shoelace(star), 10 * 0.5 * 0.4 * std::sin(kPi / 5), 1e-12);
}

TEST(Triangulate, ConcaveComb) {
  expect_exact_tiling({{0, 0},
                       {5, 0},
                       {5, 3},
                       {4, 3},
                       {4, 1},
                       {3, 1},
                       {3, 3},
                       {2, 3},
                       {2, 1},
                       {1, 1},
                       {1, 3},
                       {0, 3}},
                      10);
}

TEST(Triangulate, SpiralNeedsManyReflexVertices) {
  expect_exact_tiling({{0, 0},
                       {6, 0},
                       {6, 6},
                       {1, 6},
                       {1, 2},
                       {4, 2},
                       {4, 4},
                       {3, 4},
                       {3, 3},
                       {2, 3},
                       {2, 5},
                       {5, 5},
                       {5, 1},
                       {0, 1}},
                      12);
}

TEST(Triangulate, VerticesOnStraightEdgesAreSkipped) {
  // A 2x2 square with midpoints on every edge: the tiling is exact, no zero-area triangle.
  const std::vector<Vec2> square = {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}};
  const std::vector<Vec3> points = xy(square);
  const Triangulation t = triangulate_polygon(points);
  ASSERT_TRUE(t.ok()) << t.error;
  for (const glm::ivec3& tri : t.triangles)
    EXPECT_FALSE(is_degenerate_triangle(points[tri.x], points[tri.y], points[tri.z]));
  expect_exact_tiling(square, t.triangles.size());
}

TEST(Triangulate, ClockwiseInputFacesTheOtherWay) {
  const std::vector<Vec3> cw = xy({{0, 2}, {1, 1}, {2, 2}, {2, 0}, {0, 0}});  // concave, clockwise
  const Triangulation t = triangulate_polygon(cw);
  ASSERT_TRUE(t.ok()) << t.error;
  EXPECT_NEAR(glm::length(t.normal - Vec3(0, 0, -1)), 0.0, 1e-12);
  double area = 0.0;
  for (const glm::ivec3& tri : t.triangles) {
    const Vec3 n = glm::cross(cw[tri.y] - cw[tri.x], cw[tri.z] - cw[tri.x]);
    EXPECT_LT(n.z, 0.0);
    area += glm::length(n) / 2;
  }
  EXPECT_NEAR(area, 3.0, 1e-12);
}

TEST(Triangulate, PolygonInAnArbitraryPlane) {
  // The L, rotated about an oblique axis and moved far from the origin.
  const Transform m = make_transform(compose_srt(Vec3(1), Vec3(1, 2, 3), 70, Vec3(100, -50, 20)));
  std::vector<Vec3> points;
  for (const Vec3& p : xy({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}))
    points.push_back(m.point(p));
  const Triangulation t = triangulate_polygon(points);
  ASSERT_TRUE(t.ok()) << t.error;
  EXPECT_NEAR(glm::length(t.normal - m.normal(Vec3(0, 0, 1))), 0.0, 1e-9);
  double area = 0.0;
  for (const glm::ivec3& tri : t.triangles) {
    const Vec3 n = glm::cross(points[tri.y] - points[tri.x], points[tri.z] - points[tri.x]);
    EXPECT_GT(glm::dot(glm::normalize(n), t.normal), 1.0 - 1e-9);
    area += glm::length(n) / 2;
  }
  EXPECT_NEAR(area, 3.0, 1e-9);
}

TEST(Triangulate, NewellNormalOfATriangleIsItsCrossProduct) {
  const Vec3 a(1, 2, 3), b(4, 0, 1), c(-1, 5, 2);
  const std::vector<Vec3> tri = {a, b, c};
  EXPECT_NEAR(glm::length(newell_normal(tri) - glm::cross(b - a, c - a)), 0.0, 1e-12);
}

TEST(Triangulate, Errors) {
  EXPECT_EQ(triangulate_polygon(xy({{0, 0}, {1, 0}})).error,
            "a polygon needs at least 3 vertices, found 2");
  EXPECT_TRUE(contains(triangulate_polygon(xy({{0, 0}, {1, 0}, {3, 0}})).error, "zero area"));
  std::vector<Vec3> bent = xy({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  bent[2].z = 0.1;
  EXPECT_TRUE(contains(triangulate_polygon(bent).error, "the polygon is not planar: vertex"));
  EXPECT_TRUE(triangulate_polygon(bent, {.require_planar = false}).ok());
  EXPECT_EQ(triangulate_polygon(xy({{0, 0}, {2, 2}, {2, 0}, {0, 1}})).error,
            "the polygon is not simple: edges 0-1 and 2-3 intersect");
  EXPECT_EQ(triangulate_polygon(xy({{0, 0}, {1, 0}, {1, 0}, {0, 1}})).error,
            "vertices 1 and 2 coincide");
  EXPECT_EQ(triangulate_polygon(xy({{0, 0}, {2, 0}, {1, 0}, {1, 1}})).error,
            "the polygon is not simple: it folds back on itself at vertex 1");
  // A figure eight touching itself at a vertex: (1, 1) is visited twice.
  EXPECT_TRUE(
      contains(triangulate_polygon(xy({{0, 0}, {1, 1}, {2, 0}, {2, 2}, {1, 1}, {0, 2}})).error,
               "the polygon is not simple"));
}

TEST(TriangulateQuad, FanAndErrors) {
  const Triangulation t = triangulate_quad(xy({{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
  ASSERT_TRUE(t.ok());
  EXPECT_EQ(t.triangles, (std::vector<glm::ivec3>{{0, 1, 2}, {0, 2, 3}}));
  EXPECT_TRUE(
      contains(triangulate_quad(xy({{0, 0}, {2, 1}, {0, 2}, {0.5, 1}})).error, "not convex"));
  EXPECT_TRUE(contains(triangulate_quad(xy({{0, 0}, {1, 1}, {1, 0}, {0, 1}})).error, "zero area"));
  EXPECT_TRUE(contains(triangulate_quad(xy({{0, 0}, {2, 2}, {2, 0}, {0, 1}})).error,
                       "not convex or crosses itself"));
}

TEST(Triangulate, DegenerateTriangleTest) {
  EXPECT_TRUE(is_degenerate_triangle(Vec3(0), Vec3(1, 0, 0), Vec3(2, 0, 0)));
  EXPECT_TRUE(is_degenerate_triangle(Vec3(0), Vec3(0), Vec3(0)));
  EXPECT_TRUE(is_degenerate_triangle(Vec3(0), Vec3(1, 0, 0), Vec3(0.5, 1e-12, 0)));
  EXPECT_FALSE(is_degenerate_triangle(Vec3(0), Vec3(1, 0, 0), Vec3(0.5, 1e-6, 0)));
  // Scale-independent: a tiny but well-shaped triangle is fine.
  EXPECT_FALSE(is_degenerate_triangle(Vec3(0), Vec3(1e-9, 0, 0), Vec3(0, 1e-9, 0)));
}

}  // namespace
}  // namespace candela
