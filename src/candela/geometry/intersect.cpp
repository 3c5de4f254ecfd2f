#include "candela/geometry/intersect.h"

#include <algorithm>
#include <cmath>

namespace candela {

Vec2 sphere_uv(const Vec3& n) {
  return Vec2((std::atan2(-n.z, n.x) + kPi) / (2.0 * kPi),
              1.0 - std::acos(std::clamp(n.y, -1.0, 1.0)) / kPi);
}

std::optional<double> intersect_sphere(const Ray& ray, const Vec3& center, double radius) {
  // |o + t d - c|^2 = r^2 with |d| = 1: t^2 - 2 b t + c = 0, b = (c - o).d. The discriminant is
  // computed as r^2 - |f - (f.d) d|^2 (f = o - c) to avoid cancellation for distant spheres
  // (Haines et al., Ray Tracing Gems (2019) ch. 7), and the roots as q and c/q (Press et al.).
  const Vec3 f = ray.origin - center;
  const double b = -glm::dot(f, ray.direction);
  const Vec3 perp = f + b * ray.direction;
  const double disc = radius * radius - glm::dot(perp, perp);
  if (disc < 0.0) return std::nullopt;
  const double c = glm::dot(f, f) - radius * radius;
  const double q = b + std::copysign(std::sqrt(disc), b);
  double t0 = q != 0.0 ? c / q : 0.0;
  double t1 = q;
  if (t0 > t1) std::swap(t0, t1);
  if (t0 > ray.t_min && t0 < ray.t_max) return t0;
  if (t1 > ray.t_min && t1 < ray.t_max) return t1;
  return std::nullopt;
}

std::optional<TriangleHit> solve_triangle(const Ray& ray, const Vec3& v0, const Vec3& v1,
                                          const Vec3& v2) {
  const Vec3 e1 = v1 - v0;
  const Vec3 e2 = v2 - v0;
  const Vec3 pvec = glm::cross(ray.direction, e2);
  const double det = glm::dot(e1, pvec);
  if (det == 0.0) return std::nullopt;
  const double inv_det = 1.0 / det;
  const Vec3 tvec = ray.origin - v0;
  const Vec3 qvec = glm::cross(tvec, e1);
  return TriangleHit{glm::dot(e2, qvec) * inv_det, glm::dot(tvec, pvec) * inv_det,
                     glm::dot(ray.direction, qvec) * inv_det};
}

std::optional<TriangleHit> intersect_triangle(const Ray& ray, const Vec3& v0, const Vec3& v1,
                                              const Vec3& v2) {
  const auto h = solve_triangle(ray, v0, v1, v2);
  if (!h || h->b1 < 0.0 || h->b1 > 1.0 || h->b2 < 0.0 || h->b1 + h->b2 > 1.0) return std::nullopt;
  if (!(h->t > ray.t_min && h->t < ray.t_max)) return std::nullopt;
  return h;
}

std::optional<double> intersect_polygon(const Ray& ray, std::span<const Vec3> vertices) {
  if (vertices.size() < 3) return std::nullopt;
  // Newell's method for the plane normal (robust for concave polygons).
  Vec3 n(0.0);
  for (size_t i = 0; i < vertices.size(); ++i) {
    const Vec3& a = vertices[i];
    const Vec3& b = vertices[(i + 1) % vertices.size()];
    n += Vec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
  }
  const double denom = glm::dot(n, ray.direction);
  if (denom == 0.0) return std::nullopt;
  const double t = glm::dot(n, vertices[0] - ray.origin) / denom;
  if (!(t > ray.t_min && t < ray.t_max)) return std::nullopt;
  const Vec3 p = ray.at(t);
  // Project onto the plane of the two axes other than the normal's dominant one.
  const Vec3 an = glm::abs(n);
  const int drop = an.x > an.y ? (an.x > an.z ? 0 : 2) : (an.y > an.z ? 1 : 2);
  const int u = (drop + 1) % 3, v = (drop + 2) % 3;
  bool inside = false;
  for (size_t i = 0, j = vertices.size() - 1; i < vertices.size(); j = i++) {
    const double yi = vertices[i][v], yj = vertices[j][v];
    if ((yi > p[v]) != (yj > p[v])) {
      const double x = vertices[i][u] + (p[v] - yi) / (yj - yi) * (vertices[j][u] - vertices[i][u]);
      if (p[u] < x) inside = !inside;
    }
  }
  return inside ? std::optional<double>(t) : std::nullopt;
}

}  // namespace candela
