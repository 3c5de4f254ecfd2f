// "objects" and the "instance" shape (docs/SCENE_FORMAT.md, "Objects and instances"): named
// groups of ordinary shapes that render only where an instance places them (pbrt-v4
// ObjectBegin/ObjectEnd/ObjectInstance, pbrt-v4 file format documentation "Object
// Instancing"; Mitsuba 3 `shapegroup` + `instance`). Geometry is traced through Embree instances
// (geometry/accel.cpp), so an object's triangles are stored once however often it is placed.
#include <fmt/format.h>

#include <algorithm>

#include "candela/core/log.h"
#include "candela/scene/instances.h"
#include "candela/scene/scene_json_parts.h"

namespace candela::scene_json {

namespace {

bool is_instance(const Json& shape) {
  if (!shape.is_object()) return false;
  const auto type = shape.find("type");
  return type != shape.end() && type->is_string() && type->get<std::string>() == "instance";
}

bool has_sphere(const SceneObject& object) {
  return std::any_of(object.shapes.begin(), object.shapes.end(), [](const Shape& s) {
    return std::holds_alternative<SphereShape>(s.geometry);
  });
}

}  // namespace

void read_objects(const Node& node, Scene& scene, int file_material_count) {
  node.expect_object();
  for (const std::string& name : node.keys()) {
    const Node shapes = node.child(name);
    const std::size_t count = shapes.expect_array("an array of shapes");
    if (count == 0)
      shapes.fail_expected("a non-empty array of shapes (an object with no shapes places nothing)");
    // pbrt-v4 allows no ObjectInstance inside ObjectBegin/End either (pbrt-v4 scene.cpp:
    // "ObjectInstance can't be called inside instance definition").
    for (std::size_t i = 0; i < count; ++i)
      if (is_instance(shapes.at(i).json()))
        shapes.at(i).child("type").fail(
            "an instance inside an object is not supported (nested instancing); place the "
            "inner object's shapes in this object, or instance both objects at the top level");
    SceneObject object;
    object.name = name;
    object.pointer = shapes.pointer();
    // The object's shapes go through the ordinary shape reader (materials, transforms, OBJ
    // files), into a vector of their own.
    std::vector<Shape> outer = std::move(scene.shapes);
    scene.shapes.clear();
    read_shapes(shapes, scene, file_material_count);
    object.shapes = std::move(scene.shapes);
    scene.shapes = std::move(outer);
    for (std::size_t i = 0; i < count; ++i)
      for (const char* key : {"interior", "exterior"})
        if (shapes.at(i).has(key))
          shapes.at(i).child(key).fail(
              "media in instanced objects are not supported; place this shape under \"shapes\"");
    object.emissive = object_emits(scene, object);
    if (object.emissive)
      shapes.warn(fmt::format(
          "object '{}' has an emissive material: area lights are not instanced (pbrt-v4 does not "
          "support them in instances either), so each instance of it is loaded as a copy",
          name));
    scene.objects.push_back(std::move(object));
  }
}

void read_instance(const Node& shape, Scene& scene) {
  shape.check_keys({"type", "object", "transform"});
  const Node object_node = shape.required("object");
  const std::string name = object_node.string();
  std::vector<std::string> names;
  int object = -1;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (scene.objects[i].name == name) object = static_cast<int>(i);
    names.push_back(scene.objects[i].name);
  }
  if (object < 0) {
    if (names.empty())
      object_node.fail(fmt::format("unknown object '{}'; the scene defines no \"objects\"", name));
    object_node.fail(fmt::format("unknown object '{}'; {}defined objects: {}", name,
                                 did_you_mean(name, names), join(names)));
  }
  const SceneObject& o = scene.objects[static_cast<std::size_t>(object)];
  const Transform transform = shape.has("transform")
                                  ? read_shape_transform(shape.child("transform"))
                                  : make_transform(Mat4(1.0));
  // A sphere stays analytic (SphereShape: centre and radius), so it takes similarities only,
  // as a sphere shape's own transform does (scene_json_shapes.cpp).
  if (has_sphere(o) && !similarity_scale(transform.matrix))
    shape.child("transform")
        .fail_expected(fmt::format(
            "a similarity (uniform scale, rotation, translation): object '{}' holds a sphere",
            name));
  if (o.emissive) {
    for (const Shape& s : o.shapes)
      scene.shapes.push_back(instanced_shape(s, transform, shape.pointer()));
    return;
  }
  scene.instances.push_back(ShapeInstance{object, transform.matrix, shape.pointer()});
}

}  // namespace candela::scene_json
