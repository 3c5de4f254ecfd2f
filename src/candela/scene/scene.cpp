#include "candela/scene/scene.h"

#include <cstdlib>

#include "candela/core/overloaded.h"

namespace candela {

const char* material_type_name(const MaterialModel& m) {
  return std::visit(Overloaded{[](const DiffuseMaterial&) { return "diffuse"; },
                               [](const PhongMaterial&) { return "phong"; },
                               [](const MirrorMaterial&) { return "mirror"; },
                               [](const DielectricMaterial&) { return "dielectric"; },
                               [](const ConductorMaterial&) { return "conductor"; },
                               [](const RoughMaterial&) { return "rough"; },
                               [](const InterfaceMaterial&) { return "interface"; },
                               [](const SubsurfaceMaterial&) { return "subsurface"; }},
                    m);
}

const char* light_type_name(const Light& l) {
  return std::visit(
      Overloaded{[](const PointLight&) { return "point"; }, [](const SpotLight&) { return "spot"; },
                 [](const DirectionalLight&) { return "directional"; },
                 [](const EnvironmentLight&) { return "environment"; }},
      l);
}

std::string default_accel() {
  const char* env = std::getenv("CANDELA_ACCEL");
  return env && *env ? env : "embree";
}

int material_of_triangle(const TriangleMeshShape& mesh, int triangle) {
  return mesh.face_materials.empty() ? mesh.material : mesh.face_materials[triangle];
}

}  // namespace candela
