// Plain ray-primitive intersection in double precision (the seed chapter's exercise 6.4:
// "calculate the intersection point of a ray with sphere and ray with polygon"). Used to refine
// Embree's float hits and as the test oracle for the Embree results.
#pragma once

#include <optional>
#include <span>

#include "candela/geometry/ray.h"

namespace candela {

// Nearest t in (ray.t_min, ray.t_max) where the ray meets the sphere, if any.
std::optional<double> intersect_sphere(const Ray& ray, const Vec3& center, double radius);

// Texture coordinates of the point of a sphere with unit outward normal n (docs/SCENE_FORMAT.md,
// "Texture coordinates"): u is the longitude about +y, 0 at -x and growing counter-clockwise seen
// from +y (-x, +z, +x, -z at 0, 1/4, 1/2, 3/4); v = 0 at the bottom pole (-y) and 1 at the top
// (+y), so an image (v = 0 its bottom row) stands upright.
Vec2 sphere_uv(const Vec3& n);

// Ray-triangle (Moller & Trumbore 1997, "Fast, Minimum Storage Ray/Triangle Intersection"),
// both sides. Returns t and the barycentrics (b1, b2) of v1 and v2.
struct TriangleHit {
  double t;
  double b1;
  double b2;
};
// The same solve without any range test: where the ray meets the triangle's plane, in t and
// barycentrics (which may lie outside [0, 1]); nullopt only if the ray is parallel to it.
std::optional<TriangleHit> solve_triangle(const Ray& ray, const Vec3& v0, const Vec3& v1,
                                          const Vec3& v2);
std::optional<TriangleHit> intersect_triangle(const Ray& ray, const Vec3& v0, const Vec3& v1,
                                              const Vec3& v2);

// Ray-polygon for a planar simple polygon (convex or concave): the ray meets the plane, then the
// point is tested against the polygon with the even-odd (crossing number) rule in the plane's
// dominant projection (Haines 1994, "Point in Polygon Strategies", Graphics Gems IV).
std::optional<double> intersect_polygon(const Ray& ray, std::span<const Vec3> vertices);

}  // namespace candela
