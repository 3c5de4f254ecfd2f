// Small scenes for the radiosity tests: quads and boxes written as scene JSON, meshed into
// patches, with an Accel on the patch geometry.
#pragma once

#include <fmt/format.h>

#include <memory>
#include <string>
#include <vector>

#include "candela/geometry/accel.h"
#include "candela/radiosity/patch_mesh.h"
#include "candela/scene/scene_json.h"

namespace candela::test {

using Quad = std::array<Vec3, 4>;

inline std::string point_json(const Vec3& p) {
  return fmt::format("[{}, {}, {}]", p.x, p.y, p.z);
}
inline std::string quad_json(const Quad& q, const std::string& material) {
  return fmt::format(R"({{"type": "quad", "vertices": [{}, {}, {}, {}], "material": "{}"}})",
                     point_json(q[0]), point_json(q[1]), point_json(q[2]), point_json(q[3]),
                     material);
}

// A scene around `shapes` (JSON array items) with `materials` (JSON object items).
inline std::string scene_json(const std::string& materials, const std::string& shapes,
                              const std::string& render = R"({"integrator": "radiosity"})",
                              const std::string& lights = "[]",
                              const std::string& camera =
                                  R"({"position": [0.5, 0.5, 4], "look_at": [0.5, 0.5, 0],
                                      "fov": 40, "resolution": [16, 16]})") {
  return fmt::format(
      R"({{"camera": {}, "render": {}, "materials": {{{}}}, "lights": {}, "shapes": [{}]}})",
      camera, render, materials, lights, shapes);
}

struct MeshedScene {
  std::unique_ptr<Scene> scene;
  std::unique_ptr<PatchMesh> mesh;
  std::unique_ptr<Accel> accel;

  // The leaf whose element normal is closest to n (for scenes of one patch per surface).
  const Element& leaf_facing(const Vec3& n) const {
    int best = -1;
    double best_dot = -2.0;
    for (int e : mesh->leaves()) {
      const double d = glm::dot(mesh->element(e).normal, n);
      if (d > best_dot) {
        best_dot = d;
        best = e;
      }
    }
    return mesh->element(best);
  }
};

inline MeshedScene mesh_scene(const std::string& json, const MeshingOptions& options) {
  MeshedScene m;
  m.scene = std::make_unique<Scene>(load_scene_from_string(json, "test.json"));
  m.mesh = std::make_unique<PatchMesh>(*m.scene, options);
  m.accel = std::make_unique<Accel>(m.mesh->patch_scene());
  return m;
}

// The six inward-facing faces of the axis-aligned box [lo, hi].
inline std::vector<Quad> box_faces_inward(const Vec3& lo, const Vec3& hi) {
  const Vec3 a = lo, b = hi;
  return {
      Quad{Vec3(a.x, a.y, a.z), Vec3(a.x, a.y, b.z), Vec3(b.x, a.y, b.z),
           Vec3(b.x, a.y, a.z)},  // floor, +y
      Quad{Vec3(a.x, b.y, a.z), Vec3(b.x, b.y, a.z), Vec3(b.x, b.y, b.z),
           Vec3(a.x, b.y, b.z)},  // ceiling, -y
      Quad{Vec3(a.x, a.y, a.z), Vec3(b.x, a.y, a.z), Vec3(b.x, b.y, a.z),
           Vec3(a.x, b.y, a.z)},  // back, +z
      Quad{Vec3(a.x, a.y, b.z), Vec3(a.x, b.y, b.z), Vec3(b.x, b.y, b.z),
           Vec3(b.x, a.y, b.z)},  // front, -z
      Quad{Vec3(a.x, a.y, a.z), Vec3(a.x, b.y, a.z), Vec3(a.x, b.y, b.z),
           Vec3(a.x, a.y, b.z)},  // left, +x
      Quad{Vec3(b.x, a.y, a.z), Vec3(b.x, a.y, b.z), Vec3(b.x, b.y, b.z),
           Vec3(b.x, b.y, a.z)},  // right, -x
  };
}

}  // namespace candela::test
