// Scene::instances as the hit refinement needs them (accel.cpp, make_hit), precomputed once per
// Accel: the transform in double (with its normal matrix), whether it mirrors, and for spheres
// its similarity scale.
#pragma once

#include <vector>

#include "candela/scene/scene.h"
#include "candela/scene/transform.h"

namespace candela {

struct InstanceXf {
  Transform t;
  bool mirror = false;        // det < 0: transform_mesh reverses the winding (transform.h)
  bool rotates = false;       // the linear part is not s I: a sphere's uv turns with it
  double sphere_scale = 0.0;  // similarity_scale (checked for objects holding spheres)
  const SceneObject* object = nullptr;
};

// One entry per Scene::instances entry, in order.
std::vector<InstanceXf> instance_transforms(const Scene& scene);

}  // namespace candela
