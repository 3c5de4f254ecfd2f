// What the scene shows, instances included: bounds, triangle count, the shape of a hit
// (declared in accel.h).
#include "candela/geometry/accel.h"
#include "candela/scene/instances.h"
#include "candela/scene/transform.h"

namespace candela {

namespace {

void extend_bounds(Bounds3& b, const Shape& shape, const Transform* t) {
  if (const auto* s = std::get_if<SphereShape>(&shape.geometry)) {
    // As instanced_shape (scene/instances.cpp) places a sphere: centre moved, radius scaled.
    const Vec3 c = t ? t->point(s->center) : s->center;
    const double r = t ? s->radius * similarity_scale(t->matrix).value_or(1.0) : s->radius;
    b.extend(c - Vec3(r));
    b.extend(c + Vec3(r));
  } else {
    for (const Vec3& p : std::get<TriangleMeshShape>(shape.geometry).positions)
      b.extend(t ? t->point(p) : p);
  }
}

}  // namespace

// Instances count with every vertex transformed, as a copy would be (exact, and equal to the
// bounds of the flattened scene; one pass over the instanced vertices).
Bounds3 scene_bounds(const Scene& scene) {
  Bounds3 b;
  for (const Shape& shape : scene.shapes) extend_bounds(b, shape, nullptr);
  for (const ShapeInstance& instance : scene.instances) {
    const Transform t = make_transform(instance.matrix);
    for (const Shape& shape : scene.objects[static_cast<size_t>(instance.object)].shapes)
      extend_bounds(b, shape, &t);
  }
  return b;
}

size_t scene_triangle_count(const Scene& scene) {
  size_t n = 0;
  for (const Shape& shape : scene.shapes)
    if (const auto* m = std::get_if<TriangleMeshShape>(&shape.geometry)) n += m->triangles.size();
  return n + instanced_triangle_count(scene);
}

const Shape& hit_shape(const Scene& scene, const Hit& hit) {
  if (hit.instance < 0) return scene.shapes[static_cast<size_t>(hit.shape)];
  const ShapeInstance& instance = scene.instances[static_cast<size_t>(hit.instance)];
  return scene.objects[static_cast<size_t>(instance.object)]
      .shapes[static_cast<size_t>(hit.object_shape)];
}

}  // namespace candela
