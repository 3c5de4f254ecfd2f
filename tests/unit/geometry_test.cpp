// Embree (accel.cpp) against the plain double-precision intersection functions of the seed's
// exercise 6.4 (intersect.cpp), on random rays through a scene of spheres and polygons.
#include <gtest/gtest.h>

#include <vector>

#include "candela/core/rng.h"
#include "candela/core/sampling.h"
#include "candela/geometry/accel.h"
#include "candela/geometry/intersect.h"

namespace candela {
namespace {

struct Polygon {
  std::vector<Vec3> vertices;
  std::vector<glm::ivec3> triangles;  // a triangulation, for Embree
};

Vec3 random_point(Pcg32& rng, double lo, double hi) {
  return Vec3(lo + (hi - lo) * rng.next_double(), lo + (hi - lo) * rng.next_double(),
              lo + (hi - lo) * rng.next_double());
}

// Distance from p to the closest edge of a polygon.
double distance_to_edges(const Vec3& p, const std::vector<Vec3>& v) {
  double best = kInfinity;
  for (size_t i = 0; i < v.size(); ++i) {
    const Vec3 a = v[i], b = v[(i + 1) % v.size()];
    const double t = std::clamp(glm::dot(p - a, b - a) / glm::dot(b - a, b - a), 0.0, 1.0);
    best = std::min(best, glm::length(p - (a + t * (b - a))));
  }
  return best;
}

class GeometryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    Pcg32 rng(7, 1);
    scene_.materials.push_back(Material{"m", DiffuseMaterial{}, Color(0.0), false});
    for (int i = 0; i < 24; ++i) {
      SphereShape s{random_point(rng, -8, 8), 0.2 + 1.5 * rng.next_double(), 0};
      scene_.shapes.push_back(Shape{"sphere", "", s});
      spheres_.push_back(s);
    }
    for (int i = 0; i < 16; ++i) {  // random planar quads (parallelograms), any orientation
      const Vec3 c = random_point(rng, -8, 8);
      const Vec3 e1 = 2.0 * random_point(rng, -1, 1), e2 = 2.0 * random_point(rng, -1, 1);
      polygons_.push_back({{c, c + e1, c + e1 + e2, c + e2}, {{0, 1, 2}, {0, 2, 3}}});
    }
    // A concave L-shaped hexagon, triangulated by hand.
    polygons_.push_back({{Vec3(-3, -3, 1), Vec3(3, -3, 1), Vec3(3, -1, 1), Vec3(-1, -1, 1),
                          Vec3(-1, 3, 1), Vec3(-3, 3, 1)},
                         {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 5}}});
    for (const Polygon& p : polygons_) {
      TriangleMeshShape mesh;
      mesh.positions = p.vertices;
      mesh.triangles = p.triangles;
      scene_.shapes.push_back(Shape{"polygon", "", mesh});
    }
  }

  // The oracle: nearest hit over all shapes by the plain functions. Returns t and shape index.
  std::pair<double, int> oracle(const Ray& ray) const {
    double best = kInfinity;
    int shape = -1;
    for (size_t i = 0; i < spheres_.size(); ++i)
      if (auto t = intersect_sphere(ray, spheres_[i].center, spheres_[i].radius); t && *t < best) {
        best = *t;
        shape = static_cast<int>(i);
      }
    for (size_t i = 0; i < polygons_.size(); ++i)
      if (auto t = intersect_polygon(ray, polygons_[i].vertices); t && *t < best) {
        best = *t;
        shape = static_cast<int>(spheres_.size() + i);
      }
    return {best, shape};
  }

  // True if the ray passes within `eps` of a boundary of `shape` (a sphere's silhouette or a
  // polygon's edge), where float rounding of the ray may legitimately flip hit and miss.
  bool near_boundary(const Ray& ray, int shape, double t, double eps) const {
    if (shape < static_cast<int>(spheres_.size())) {
      const SphereShape& s = spheres_[shape];
      const Vec3 f = ray.origin - s.center;
      const Vec3 perp = f - glm::dot(f, ray.direction) * ray.direction;
      return std::abs(glm::length(perp) - s.radius) < eps;
    }
    return distance_to_edges(ray.at(t), polygons_[shape - spheres_.size()].vertices) < eps;
  }

  Scene scene_;
  std::vector<SphereShape> spheres_;
  std::vector<Polygon> polygons_;
};

TEST_F(GeometryTest, EmbreeMatchesPlainIntersectionOn100kRandomRays) {
  const Accel accel(scene_);
  Pcg32 rng(11, 3);
  int hits = 0, boundary_cases = 0;
  for (int i = 0; i < 100000; ++i) {
    const Ray ray{random_point(rng, -12, 12),
                  sample_uniform_sphere(Vec2(rng.next_double(), rng.next_double())), 0.0,
                  kInfinity};
    const auto [t_ref, shape_ref] = oracle(ray);
    const float t_raw = accel.raw_intersect(ray);
    const auto hit = accel.intersect(ray);
    const bool ref_hit = shape_ref >= 0;
    if (ref_hit != std::isfinite(t_raw) || ref_hit != hit.has_value()) {
      // Only rays grazing a boundary within float rounding may disagree.
      const int s = ref_hit ? shape_ref : hit->shape;
      const double t = ref_hit ? t_ref : hit->t;
      ASSERT_TRUE(near_boundary(ray, s, t, 1e-5 * (1.0 + t))) << "ray " << i;
      ++boundary_cases;
      continue;
    }
    if (!ref_hit) continue;
    ++hits;
    // Relative 1e-4, plus the float rounding of an origin of magnitude <= 12 (12 * 2^-24),
    // which dominates for hits very close to the origin.
    EXPECT_NEAR(t_raw, t_ref, 1e-4 * t_ref + 1e-5) << "ray " << i;
    EXPECT_NEAR(hit->t, t_ref, 1e-9 * (1.0 + t_ref)) << "ray " << i;
    if (hit->shape != shape_ref) {
      // Two shapes at (nearly) the same distance: either is a correct nearest hit.
      EXPECT_NEAR(hit->t, t_ref, 1e-6 * t_ref);
    }
    EXPECT_NEAR(glm::length(hit->n_geo), 1.0, 1e-12);
    EXPECT_NEAR(glm::length(hit->p - ray.at(t_ref)), 0.0, 1e-8 * (1.0 + t_ref));
  }
  EXPECT_GT(hits, 5000);  // the scene is dense enough that the test exercises hits
  EXPECT_LT(boundary_cases, 5);
}

TEST_F(GeometryTest, PacketsEqualSingleRays) {
  const Accel accel(scene_);
  Pcg32 rng(5, 9);
  std::vector<Ray> rays(1000);
  for (Ray& r : rays)
    r = Ray{random_point(rng, -12, 12),
            sample_uniform_sphere(Vec2(rng.next_double(), rng.next_double())), 0.0, kInfinity};
  std::vector<std::optional<Hit>> hits(rays.size());
  accel.intersect_coherent(rays, hits);
  for (size_t i = 0; i < rays.size(); ++i) {
    const auto single = accel.intersect(rays[i]);
    ASSERT_EQ(single.has_value(), hits[i].has_value()) << i;
    if (single) {
      EXPECT_EQ(single->shape, hits[i]->shape);
      EXPECT_DOUBLE_EQ(single->t, hits[i]->t);
    }
  }
}

TEST_F(GeometryTest, OcclusionAgreesWithClosestHit) {
  const Accel accel(scene_);
  Pcg32 rng(3, 4);
  for (int i = 0; i < 20000; ++i) {
    Ray ray{random_point(rng, -12, 12),
            sample_uniform_sphere(Vec2(rng.next_double(), rng.next_double())), 0.0,
            1.0 + 10.0 * rng.next_double()};
    const auto [t_ref, shape_ref] = oracle(ray);
    if (shape_ref >= 0 && near_boundary(ray, shape_ref, t_ref, 1e-5 * (1.0 + t_ref))) continue;
    if (shape_ref >= 0 && std::abs(t_ref - ray.t_max) < 1e-5 * ray.t_max) continue;
    EXPECT_EQ(accel.occluded(ray), shape_ref >= 0) << i;
  }
}

TEST(IntersectTest, SphereFromInsideAndBehind) {
  const Ray inside{Vec3(0.0), Vec3(0, 0, 1), 0.0, kInfinity};
  EXPECT_DOUBLE_EQ(*intersect_sphere(inside, Vec3(0.0), 2.0), 2.0);
  const Ray behind{Vec3(0, 0, 5), Vec3(0, 0, 1), 0.0, kInfinity};
  EXPECT_FALSE(intersect_sphere(behind, Vec3(0.0), 2.0).has_value());
  // A sphere of radius 1 at distance 1e4: t = 1e4 - 1 to double precision (no cancellation).
  const Ray far{Vec3(0.0), Vec3(0, 0, 1), 0.0, kInfinity};
  EXPECT_NEAR(*intersect_sphere(far, Vec3(0, 0, 1e4), 1.0), 1e4 - 1.0, 1e-9);
}

TEST(IntersectTest, ConcavePolygonNotch) {
  // The L-shape's notch (x, y in (-1, 3)) is outside the polygon.
  const std::vector<Vec3> l = {Vec3(-3, -3, 0), Vec3(3, -3, 0), Vec3(3, -1, 0),
                               Vec3(-1, -1, 0), Vec3(-1, 3, 0), Vec3(-3, 3, 0)};
  EXPECT_FALSE(intersect_polygon(Ray{Vec3(1, 1, 5), Vec3(0, 0, -1), 0, kInfinity}, l));
  EXPECT_DOUBLE_EQ(*intersect_polygon(Ray{Vec3(-2, 2, 5), Vec3(0, 0, -1), 0, kInfinity}, l), 5.0);
  EXPECT_DOUBLE_EQ(*intersect_polygon(Ray{Vec3(2, -2, 5), Vec3(0, 0, -1), 0, kInfinity}, l), 5.0);
}

TEST(IntersectTest, TriangleBarycentrics) {
  const auto h = intersect_triangle(Ray{Vec3(0.25, 0.5, 1), Vec3(0, 0, -1), 0, kInfinity},
                                    Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0));
  ASSERT_TRUE(h);
  EXPECT_DOUBLE_EQ(h->t, 1.0);
  EXPECT_DOUBLE_EQ(h->b1, 0.25);
  EXPECT_DOUBLE_EQ(h->b2, 0.5);
}

}  // namespace
}  // namespace candela
