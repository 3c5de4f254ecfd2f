// World-space copies of instanced shapes (Scene::objects and Scene::instances, scene.h), for
// what cannot trace Embree instances: radiosity's patches, the OpenGL display list, and emissive
// objects (area lights are not instanced: pbrt-v4 does not support them in object instances
// either, pbrt-v4 scene.cpp "Area lights not supported with object instancing").
#pragma once

#include <vector>

#include "candela/scene/scene.h"
#include "candela/scene/transform.h"

namespace candela {

// `shape` (in object coordinates) placed by `transform`: meshes through transform_mesh (mirroring
// reverses the winding, transform.h); a sphere's centre is transformed and its radius scaled,
// which needs a similarity (checked when the instance is read; CANDELA_CHECK here).
Shape instanced_shape(const Shape& shape, const Transform& transform, const std::string& pointer);

// Every instance's shapes as world-space copies, instance by instance in Scene::instances order.
std::vector<Shape> instanced_shapes(const Scene& scene);

// True if any shape of the object has an emissive material (any face of a mesh).
bool object_emits(const Scene& scene, const SceneObject& object);

// The number of triangles the instances place (each instance counts its object's triangles).
size_t instanced_triangle_count(const Scene& scene);

// A copy of `scene` with every instance replaced by copies appended to `shapes` (indices of the
// existing shapes unchanged) and no objects or instances left.
Scene flatten_instances(const Scene& scene);

}  // namespace candela
