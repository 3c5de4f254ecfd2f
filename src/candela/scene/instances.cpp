#include "candela/scene/instances.h"

#include <algorithm>

#include "candela/core/error.h"

namespace candela {

Shape instanced_shape(const Shape& shape, const Transform& transform, const std::string& pointer) {
  Shape out;
  out.type = shape.type;
  out.pointer = pointer + " " + shape.pointer;
  if (const auto* s = std::get_if<SphereShape>(&shape.geometry)) {
    const std::optional<double> scale = similarity_scale(transform.matrix);
    CANDELA_CHECK(scale.has_value());
    SphereShape w = *s;
    w.center = transform.point(s->center);
    w.radius = s->radius * *scale;
    out.geometry = w;
  } else {
    TriangleMeshShape mesh = std::get<TriangleMeshShape>(shape.geometry);
    transform_mesh(mesh, transform);
    out.geometry = std::move(mesh);
  }
  return out;
}

std::vector<Shape> instanced_shapes(const Scene& scene) {
  std::vector<Shape> out;
  for (const ShapeInstance& instance : scene.instances) {
    const Transform t = make_transform(instance.matrix);
    for (const Shape& shape : scene.objects[static_cast<size_t>(instance.object)].shapes)
      out.push_back(instanced_shape(shape, t, instance.pointer));
  }
  return out;
}

bool object_emits(const Scene& scene, const SceneObject& object) {
  const auto emits = [&](int m) {
    return !is_black(scene.materials[static_cast<size_t>(m)].emission);
  };
  for (const Shape& shape : object.shapes) {
    if (const auto* s = std::get_if<SphereShape>(&shape.geometry)) {
      if (emits(s->material)) return true;
      continue;
    }
    const auto& mesh = std::get<TriangleMeshShape>(shape.geometry);
    if (mesh.face_materials.empty()
            ? emits(mesh.material)
            : std::any_of(mesh.face_materials.begin(), mesh.face_materials.end(), emits))
      return true;
  }
  return false;
}

size_t instanced_triangle_count(const Scene& scene) {
  std::vector<size_t> per_object(scene.objects.size(), 0);
  for (size_t i = 0; i < scene.objects.size(); ++i)
    for (const Shape& shape : scene.objects[i].shapes)
      if (const auto* m = std::get_if<TriangleMeshShape>(&shape.geometry))
        per_object[i] += m->triangles.size();
  size_t n = 0;
  for (const ShapeInstance& instance : scene.instances)
    n += per_object[static_cast<size_t>(instance.object)];
  return n;
}

Scene flatten_instances(const Scene& scene) {
  Scene flat = scene;
  for (Shape& shape : instanced_shapes(scene)) flat.shapes.push_back(std::move(shape));
  flat.objects.clear();
  flat.instances.clear();
  return flat;
}

}  // namespace candela
