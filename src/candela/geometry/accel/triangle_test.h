// The float ray-triangle test that candela's own structures share (Moller & Trumbore 1997,
// "Fast, Minimum Storage Ray/Triangle Intersection"; both sides), inline so that the traversal
// loops can test triangles they store themselves in leaf order.
#pragma once

#include <glm/glm.hpp>

namespace candela::accel {

// A triangle as the test wants it: a vertex and the two edges from it.
struct TriangleF {
  glm::vec3 v0, e1, e2;
};

// The hit of the ray o + t d with t in (t_min, t_max): t and the barycentrics (u, v) of the
// second and third vertices.
inline bool intersect_triangle_f(const TriangleF& tri, const glm::vec3& o, const glm::vec3& d,
                                 float t_min, double t_max, float& t, float& u, float& v) {
  const glm::vec3 p = glm::cross(d, tri.e2);
  const float det = glm::dot(tri.e1, p);
  if (det == 0.0f) return false;
  const float inv = 1.0f / det;
  const glm::vec3 s = o - tri.v0;
  u = glm::dot(s, p) * inv;
  if (!(u >= 0.0f && u <= 1.0f)) return false;
  const glm::vec3 q = glm::cross(s, tri.e1);
  v = glm::dot(d, q) * inv;
  if (!(v >= 0.0f && u + v <= 1.0f)) return false;
  t = glm::dot(tri.e2, q) * inv;
  return t > t_min && static_cast<double>(t) < t_max;
}

}  // namespace candela::accel
