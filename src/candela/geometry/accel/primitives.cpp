#include "candela/geometry/accel/primitives.h"

#include <cmath>
#include <limits>

#include "candela/geometry/intersect.h"

namespace candela::accel {

namespace {

Vec3f to_float(const Vec3& v) {
  return Vec3f(static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z));
}

// A box corner in float, finite: a coordinate beyond float's range (a sphere of radius 1e300)
// becomes +-FLT_MAX, so that centroids and areas stay numbers.
Vec3f box_corner(const Vec3& v) {
  constexpr double kMax = std::numeric_limits<float>::max();
  return to_float(glm::clamp(v, Vec3(-kMax), Vec3(kMax)));
}

}  // namespace

TraversalRay::TraversalRay(const Ray& r)
    : ray(&r), o(to_float(r.origin)), d(to_float(r.direction)), t_min(static_cast<float>(r.t_min)) {
  for (int a = 0; a < 3; ++a) {
    // A component too small for its reciprocal to be finite counts as 0 (parallel to the axis
    // planes), so that no traversal computes inf * 0.
    if (std::abs(d[a]) < 1e-30f) d[a] = 0.0f;
    inv_d[a] = 1.0f / d[a];
    neg[a] = inv_d[a] < 0.0f;
  }
}

Primitives::Primitives(const Scene& scene, uint32_t first_instance) {
  // Two passes, triangles then spheres, so that the triangles are one contiguous array.
  for (const bool spheres : {false, true}) {
    for (size_t s = 0; s < scene.shapes.size(); ++s)
      add_shape(scene.shapes[s], PrimRef{kNoInstance, static_cast<uint32_t>(s), 0}, nullptr, 1.0,
                spheres);
    for (size_t i = 0; i < scene.instances.size(); ++i) {
      const ShapeInstance& instance = scene.instances[i];
      const Transform t = make_transform(instance.matrix);
      const double scale = similarity_scale(instance.matrix).value_or(0.0);
      const auto& shapes = scene.objects[static_cast<size_t>(instance.object)].shapes;
      for (size_t s = 0; s < shapes.size(); ++s)
        add_shape(shapes[s],
                  PrimRef{first_instance + static_cast<uint32_t>(i), static_cast<uint32_t>(s), 0},
                  &t, scale, spheres);
    }
  }
  for (const BoxF& b : bounds_) scene_bounds_.extend(b);
}

void Primitives::add_shape(const Shape& shape, PrimRef ref, const Transform* t, double sphere_scale,
                           bool spheres) {
  if (const auto* s = std::get_if<SphereShape>(&shape.geometry)) {
    if (!spheres) return;
    // Placed as accel.cpp's sphere callback places an instanced sphere: centre moved, radius
    // scaled by the similarity's scale.
    const Vec3 c = t ? t->point(s->center) : s->center;
    const double r = t ? s->radius * sphere_scale : s->radius;
    spheres_.push_back({c, r});
    // Widened by a relative epsilon so that float rounding never clips the exact sphere (as the
    // Embree bounds callback).
    const double w = r * (1.0 + 1e-6) + 1e-6 * max_component(glm::abs(c));
    BoxF box;
    box.extend(box_corner(c - Vec3(w)));
    box.extend(box_corner(c + Vec3(w)));
    refs_.push_back(ref);
    bounds_.push_back(box);
    return;
  }
  if (spheres) return;
  const auto& mesh = std::get<TriangleMeshShape>(shape.geometry);
  for (size_t k = 0; k < mesh.triangles.size(); ++k) {
    const glm::ivec3& tri = mesh.triangles[k];
    Vec3f v[3];
    for (int j = 0; j < 3; ++j) {
      const Vec3& p = mesh.positions[static_cast<size_t>(tri[j])];
      v[j] = to_float(t ? t->point(p) : p);
    }
    triangles_.push_back({v[0], v[1] - v[0], v[2] - v[0]});
    BoxF box;
    for (int j = 0; j < 3; ++j)
      box.extend(box_corner(t ? t->point(mesh.positions[static_cast<size_t>(tri[j])])
                              : mesh.positions[static_cast<size_t>(tri[j])]));
    ref.prim = static_cast<uint32_t>(k);
    refs_.push_back(ref);
    bounds_.push_back(box);
  }
}

size_t Primitives::memory_bytes() const {
  return refs_.capacity() * sizeof(PrimRef) + bounds_.capacity() * sizeof(BoxF) +
         triangles_.capacity() * sizeof(TriangleF) + spheres_.capacity() * sizeof(Sphere);
}

bool Primitives::intersect(uint32_t i, const TraversalRay& ray, PrimHit& best) const {
  if (i >= triangles_.size()) {
    const Sphere& s = spheres_[i - triangles_.size()];
    const Ray& r = *ray.ray;
    const auto t =
        intersect_sphere(Ray{r.origin, r.direction, r.t_min, best.t}, s.center, s.radius);
    if (!t || *t >= best.t) return false;
    best = PrimHit{i, *t, 0.0f, 0.0f};
    return true;
  }
  float t, u, v;
  if (!intersect_triangle_f(triangles_[i], ray.o, ray.d, ray.t_min, best.t, t, u, v)) return false;
  best = PrimHit{i, static_cast<double>(t), u, v};
  return true;
}

}  // namespace candela::accel
