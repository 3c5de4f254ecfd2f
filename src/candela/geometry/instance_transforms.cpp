#include "candela/geometry/instance_transforms.h"

namespace candela {

std::vector<InstanceXf> instance_transforms(const Scene& scene) {
  std::vector<InstanceXf> out;
  out.reserve(scene.instances.size());
  for (const ShapeInstance& instance : scene.instances) {
    InstanceXf x;
    x.t = make_transform(instance.matrix);
    x.mirror = x.t.swaps_handedness();
    x.sphere_scale = similarity_scale(instance.matrix).value_or(0.0);
    const Mat3 linear(instance.matrix);
    x.rotates = linear != Mat3(linear[0][0]);
    x.object = &scene.objects[static_cast<size_t>(instance.object)];
    out.push_back(x);
  }
  return out;
}

}  // namespace candela
