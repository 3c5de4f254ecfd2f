// Triangulation of planar polygons (convex or concave, simple) by ear clipping, keeping the front
// side of DESIGN.md section 2: the polygon's vertices are counter-clockwise seen from its front,
// and so is every triangle produced, so (v1 - v0) x (v2 - v0) of each triangle points along the
// polygon's normal.
//
// Errors are values: a Triangulation with a non-empty `error` says what is wrong with the
// polygon (too few vertices, zero area, not planar, not simple); the scene loader adds the file
// and the JSON pointer. A non-planar polygon is an error only with require_planar; otherwise it
// is triangulated in its best-fit plane and `plane_distance` says how far it is from flat (the
// scene loader warns with it: measured data such as the Cornell box's walls are not quite flat).
#pragma once

#include <glm/vec3.hpp>

#include <span>
#include <string>
#include <vector>

#include "candela/core/math.h"

namespace candela {

struct TriangulateOptions {
  // With require_planar, a polygon farther than the tolerance from its best-fit plane is an
  // error. Real files (OBJ faces, measured data) are often slightly non-planar; with
  // require_planar = false they are triangulated in their best-fit plane (the scene loader does
  // so for `polygon` and `quad` shapes, with a warning).
  bool require_planar = true;
  double planar_tolerance = 1e-6;  // distance from the plane, relative to the bounding-box diagonal
};

struct Triangulation {
  std::vector<glm::ivec3> triangles;  // indices into the input points
  Vec3 normal{0.0};                   // unit normal of the front side
  std::string error;                  // empty on success
  // The largest distance of a vertex from the best-fit plane (Newell's normal through the vertex
  // centroid), and the size it is measured against: the bounding-box diagonal.
  double plane_distance = 0.0;
  double size = 0.0;
  bool ok() const { return error.empty(); }
  // Within `planar_tolerance` (relative to `size`) of flat; false only without require_planar.
  bool planar(double planar_tolerance = TriangulateOptions{}.planar_tolerance) const {
    return plane_distance <= planar_tolerance * size;
  }
};

// Newell's method (Tampieri, "Newell's Method for Computing the Plane Equation of a Polygon",
// Graphics Gems III, 1992): for a planar polygon the result is the normal of its
// counter-clockwise side with length twice its area; for a non-planar one, the best-fit normal.
Vec3 newell_normal(std::span<const Vec3> points);

// Twice the area of triangle (a, b, c).
inline double twice_triangle_area(const Vec3& a, const Vec3& b, const Vec3& c) {
  return glm::length(glm::cross(b - a, c - a));
}

// True if the triangle's area is zero up to rounding: its height is below 1e-10 of its longest
// edge (far below what single-precision ray tracing can resolve).
bool is_degenerate_triangle(const Vec3& a, const Vec3& b, const Vec3& c);

// Ear clipping (Eberly, "Triangulation by Ear Clipping", Geometric Tools, 2002; every simple
// polygon with more than 3 vertices has two non-overlapping ears, Meisters 1975). n vertices give
// n - 2 triangles, fewer when some vertices lie on a straight edge (they are skipped).
Triangulation triangulate_polygon(std::span<const Vec3> points,
                                  const TriangulateOptions& options = {});

// A quad as the two triangles (0, 1, 2) and (0, 2, 3) of DESIGN.md section 2; it must have no
// zero-area half, and the diagonal 0-2 must lie inside it (convex, or concave at vertex 0 or 2):
// both halves face along its best-fit normal. A non-planar quad (without require_planar) is split
// along the same diagonal 0-2, so that one rule holds for every quad (it is also the fan that
// Mitsuba 3 and tinyobjloader give a quad face); the other diagonal would give another surface.
Triangulation triangulate_quad(std::span<const Vec3> points,
                               const TriangulateOptions& options = {});

}  // namespace candela
