#include "candela/geometry/triangle_hit.h"

#include <algorithm>
#include <utility>

#include "candela/geometry/intersect.h"

namespace candela {

void refine_triangle_hit(const Ray& ray, const TriangleMeshShape& mesh, unsigned prim,
                         const Transform* x, bool mirror, double t_embree, double u, double v,
                         Hit& hit) {
  glm::ivec3 tri = mesh.triangles[prim];
  if (mirror) {
    std::swap(tri.y, tri.z);
    std::swap(u, v);
  }
  Vec3 v0 = mesh.positions[tri[0]], v1 = mesh.positions[tri[1]], v2 = mesh.positions[tri[2]];
  if (x) {
    v0 = x->point(v0);
    v1 = x->point(v1);
    v2 = x->point(v2);
  }
  // Moller-Trumbore in double on the primitive Embree found, without the edge rejections, so
  // a hit Embree reports on an edge keeps its (clamped) barycentrics.
  const Vec3 e1 = v1 - v0, e2 = v2 - v0;
  double b1 = u, b2 = v, t = t_embree;
  if (const auto exact = solve_triangle(ray, v0, v1, v2)) {
    t = exact->t;
    b1 = exact->b1;
    b2 = exact->b2;
  }
  b1 = std::clamp(b1, 0.0, 1.0);
  b2 = std::clamp(b2, 0.0, 1.0 - b1);
  const double b0 = 1.0 - b1 - b2;
  hit.t = t;
  hit.p = ray.at(t);
  hit.n_geo = glm::normalize(glm::cross(e1, e2));
  if (!mesh.normals.empty()) {
    Vec3 n0 = mesh.normals[tri[0]], n1 = mesh.normals[tri[1]], n2 = mesh.normals[tri[2]];
    if (x) {
      n0 = x->normal(n0);
      n1 = x->normal(n1);
      n2 = x->normal(n2);
    }
    const Vec3 ns = b0 * n0 + b1 * n1 + b2 * n2;
    const double len = glm::length(ns);
    hit.n_shading = len > 0.0 ? ns / len : hit.n_geo;
  } else {
    hit.n_shading = hit.n_geo;
  }
  hit.uv = mesh.uvs.empty() ? Vec2(b1, b2)
                            : b0 * mesh.uvs[tri[0]] + b1 * mesh.uvs[tri[1]] + b2 * mesh.uvs[tri[2]];
  hit.material = material_of_triangle(mesh, static_cast<int>(prim));
}

void refine_shape_hit(const Ray& ray, const Shape& shape, const InstanceXf* x, unsigned prim,
                      double t_found, double u, double v, Hit& hit) {
  if (const auto* s = std::get_if<SphereShape>(&shape.geometry)) {
    // An instanced sphere is placed in world space as instanced_shape places its copy.
    const Vec3 center = x ? x->t.point(s->center) : s->center;
    const double radius = x ? s->radius * x->sphere_scale : s->radius;
    const auto t =
        intersect_sphere(Ray{ray.origin, ray.direction, ray.t_min, kInfinity}, center, radius);
    hit.t = t ? *t : t_found;
    const Vec3 n = glm::normalize(ray.at(hit.t) - center);
    hit.p = center + radius * n;
    hit.n_geo = hit.n_shading = n;
    // Texture coordinates in object space (pbrt-v4 Sphere: (phi, theta) of the object-space
    // point): the world normal turned back by the similarity's rotation, Q^T n = A^T n / s.
    hit.uv = sphere_uv(x && x->rotates ? glm::normalize(glm::transpose(Mat3(x->t.matrix)) * n) : n);
    hit.material = s->material;
  } else {
    refine_triangle_hit(ray, std::get<TriangleMeshShape>(shape.geometry), prim, x ? &x->t : nullptr,
                        x && x->mirror, t_found, u, v, hit);
  }
}

}  // namespace candela
