#include <fmt/format.h>

#include <cstdio>
#include <map>
#include <vector>

#include "candela/geometry/accel.h"
#include "candela/job/settings_check.h"
#include "candela/scene/instances.h"
#include "candela/scene/scene_json.h"
#include "commands.h"

namespace candela::cli {

void add_info_command(CLI::App& app, InfoOptions& o) {
  CLI::App* cmd = app.add_subcommand("info", "load a scene and print what it holds");
  cmd->add_option("scene", o.scene, "scene file")->required();
}

int run_info(const InfoOptions& o) {
  const Scene scene = load_scene(o.scene);
  validate_integrator_settings(scene);
  std::map<std::string, int> shape_types, light_types, material_types;
  size_t spheres = 0;
  for (const Shape& s : scene.shapes) {
    ++shape_types[s.type];
    if (std::holds_alternative<SphereShape>(s.geometry)) ++spheres;
  }
  for (const Light& l : scene.lights) ++light_types[light_type_name(l)];
  int emissive = 0;
  for (const Material& m : scene.materials) {
    ++material_types[material_type_name(m.model)];
    if (!is_black(m.emission)) ++emissive;
  }
  const auto list = [](const std::map<std::string, int>& m) {
    std::string s;
    for (const auto& [k, v] : m) s += fmt::format("{}{} {}", s.empty() ? "" : ", ", v, k);
    return s.empty() ? std::string("none") : s;
  };
  const Bounds3 b = scene_bounds(scene);
  const CameraDesc& c = scene.camera;
  std::printf("%s", fmt::format("scene      {} ({})\n", scene.path, scene.format).c_str());
  std::printf("%s",
              fmt::format("shapes     {} ({})\n", scene.shapes.size(), list(shape_types)).c_str());
  std::printf(
      "%s",
      fmt::format("triangles  {}\nspheres    {}\n", scene_triangle_count(scene), spheres).c_str());
  if (!scene.objects.empty()) {  // instancing (docs/SCENE_FORMAT.md, "Objects and instances")
    size_t stored = 0, instanced_spheres = 0;
    std::vector<size_t> object_spheres(scene.objects.size(), 0);
    for (size_t i = 0; i < scene.objects.size(); ++i)
      for (const Shape& s : scene.objects[i].shapes) {
        if (const auto* m = std::get_if<TriangleMeshShape>(&s.geometry))
          stored += m->triangles.size();
        else
          ++object_spheres[i];
      }
    for (const ShapeInstance& instance : scene.instances)
      instanced_spheres += object_spheres[static_cast<size_t>(instance.object)];
    std::printf("%s", fmt::format("instances  {} of {} objects ({} triangles and {} spheres "
                                  "instanced; {} triangles stored once in the objects)\n",
                                  scene.instances.size(), scene.objects.size(),
                                  instanced_triangle_count(scene), instanced_spheres, stored)
                          .c_str());
  }
  std::printf("%s", fmt::format("lights     {} ({}), emissive materials {}\n", scene.lights.size(),
                                list(light_types), emissive)
                        .c_str());
  std::printf(
      "%s",
      fmt::format("materials  {} ({})\n", scene.materials.size(), list(material_types)).c_str());
  std::printf("%s", fmt::format("bounds     [{:.6g}, {:.6g}, {:.6g}] .. [{:.6g}, {:.6g}, {:.6g}]\n",
                                b.lo.x, b.lo.y, b.lo.z, b.hi.x, b.hi.y, b.hi.z)
                        .c_str());
  std::printf(
      "%s",
      fmt::format("camera     {} at [{:.6g}, {:.6g}, {:.6g}] looking at [{:.6g}, {:.6g}, {:.6g}], "
                  "{}, {}x{}\n",
                  c.type == CameraDesc::Type::kPerspective ? "perspective" : "orthographic",
                  c.position.x, c.position.y, c.position.z, c.look_at.x, c.look_at.y, c.look_at.z,
                  c.type == CameraDesc::Type::kPerspective
                      ? fmt::format("fov {:.6g} deg", c.fov_deg)
                      : fmt::format("height {:.6g}", c.ortho_height),
                  c.width, c.height)
          .c_str());
  std::printf("%s",
              fmt::format("render     integrator {}, spp {}, seed {}\n", scene.render.integrator,
                          scene.render.spp ? std::to_string(*scene.render.spp) : "default",
                          scene.render.seed)
                  .c_str());
  if (!scene.import_notes.empty()) {
    std::printf("%s",
                fmt::format("imported   {} construct{} not mapped exactly:\n",
                            scene.import_notes.size(), scene.import_notes.size() == 1 ? "" : "s")
                    .c_str());
    for (const std::string& note : scene.import_notes) std::printf("  %s\n", note.c_str());
  }
  return 0;
}

}  // namespace candela::cli
