// A PLY cube renders exactly as the same cube written as a candela `mesh` (the same Scene, so
// the same image bit for bit); the ply and gltf shapes of ../shared/conformance/next/files.json
// load.
#include <gtest/gtest.h>

#include <fstream>

#include "candela/job/render_job.h"
#include "candela/scene/importers/ply_reader.h"
#include "scene_test_util.h"

namespace candela::test {
namespace {

const std::string kPly = std::string(CANDELA_SOURCE_DIR) + "/tests/data/import/ply/";

// The cube of tests/data/import/ply/make_ply.py, as candela JSON: its 8 corners and the fan
// triangles (0, 1, 2), (0, 2, 3) of each quad face.
J cube_mesh_shape() {
  const J positions = J::parse(R"([[-0.5,-0.5,-0.5],[0.5,-0.5,-0.5],[0.5,0.5,-0.5],[-0.5,0.5,-0.5],
      [-0.5,-0.5,0.5],[0.5,-0.5,0.5],[0.5,0.5,0.5],[-0.5,0.5,0.5]])");
  const int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                           {3, 7, 6, 2}, {0, 4, 7, 3}, {1, 2, 6, 5}};
  J indices = J::array();
  for (const auto& f : faces) {
    indices.push_back({f[0], f[1], f[2]});
    indices.push_back({f[0], f[2], f[3]});
  }
  return {{"type", "mesh"}, {"positions", positions}, {"indices", indices}, {"material", "red"}};
}

J cube_scene(const J& cube) {
  J scene = J::parse(R"({
    "camera": {"position": [1.5, 2, 3], "look_at": [0, 0, 0], "fov": 40, "resolution": [32, 32]},
    "render": {"integrator": "path", "spp": 4, "max_depth": 4, "seed": 3},
    "materials": {"red": {"type": "diffuse", "albedo": [0.7, 0.2, 0.1]},
                  "floor": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]},
                  "lamp": {"type": "diffuse", "albedo": [0, 0, 0], "emission": [8, 8, 8]}},
    "lights": [{"type": "point", "position": [2, 3, 1], "intensity": [5, 5, 5]}],
    "shapes": [
      {"type": "quad", "vertices": [[-3,-0.5,3],[3,-0.5,3],[3,-0.5,-3],[-3,-0.5,-3]],
       "material": "floor"},
      {"type": "quad", "vertices": [[-0.5,2,-0.5],[0.5,2,-0.5],[0.5,2,0.5],[-0.5,2,0.5]],
       "material": "lamp"}]})");
  J shape = cube;
  shape["transform"] = J::parse(R"({"rotate": [0, 1, 0, 30], "translate": [0, 0.01, 0]})");
  scene["shapes"].push_back(shape);
  return scene;
}

TEST(ImportPlyRender, PlyCubeRendersBitIdenticalToTheSameMesh) {
  const Scene from_mesh = load(cube_scene(cube_mesh_shape()));
  const Scene from_ply =
      load(cube_scene({{"type", "ply"}, {"file", kPly + "cube.ply"}, {"material", "red"}}));
  const auto& a = std::get<TriangleMeshShape>(from_mesh.shapes[2].geometry);
  const auto& b = std::get<TriangleMeshShape>(from_ply.shapes[2].geometry);
  ASSERT_EQ(a.positions, b.positions);
  ASSERT_EQ(a.triangles, b.triangles);
  ASSERT_EQ(a.normals, b.normals);
  ASSERT_EQ(a.uvs, b.uvs);
  for (const char* integrator : {"path", "local"}) {
    Scene s1 = from_mesh, s2 = from_ply;
    s1.render.integrator = s2.render.integrator = integrator;
    RenderControl c1, c2;
    const RenderResult r1 = render_scene(s1, c1);
    const RenderResult r2 = render_scene(s2, c2);
    int lit = 0;
    for (int y = 0; y < 32; ++y)
      for (int x = 0; x < 32; ++x) {
        ASSERT_EQ(r1.film->pixel(x, y), r2.film->pixel(x, y)) << integrator << " " << x << "," << y;
        lit += r1.film->pixel(x, y).r > 0.0;
      }
    EXPECT_GT(lit, 500) << integrator;  // the image is not trivially black
  }
}

// files.json stripped of what other work adds (a non-planar quad and polygon, scalar colours):
// its ply and gltf shapes load.
TEST(ImportPlyRender, ConformanceFilesJsonMeshShapesLoad) {
  const std::string path = std::string(CANDELA_SHARED_DIR) + "/conformance/next/files.json";
  std::ifstream in(path);
  ASSERT_TRUE(in) << path;
  J doc = J::parse(in);
  J shapes = J::array();
  for (const J& s : doc["shapes"])
    if (s["type"] != "quad" && s["type"] != "polygon") shapes.push_back(s);
  doc["shapes"] = shapes;
  for (J* group : {&doc["materials"], &doc["lights"]})
    for (auto& [name, object] : group->items())
      for (auto& [key, value] : object.items())
        if (value.is_number() && key != "shininess") value = J::array({value, value, value});
  const Scene scene = load_scene_document(doc, path, nullptr);
  ASSERT_EQ(scene.shapes.size(), 2u);
  EXPECT_EQ(scene.shapes[0].type, "ply");
  EXPECT_EQ(std::get<TriangleMeshShape>(scene.shapes[0].geometry).triangles.size(), 4u);
  EXPECT_EQ(scene.shapes[1].type, "gltf");
  // triangle.gltf: its unnamed material and its point light (5 cd at (0, 1, 1)).
  EXPECT_EQ(scene.materials.back().name, "triangle/material0");
  ASSERT_EQ(scene.lights.size(), 2u);
  const auto& light = std::get<PointLight>(scene.lights[1]);
  EXPECT_EQ(light.position, Vec3(0, 1, 1));
  EXPECT_EQ(light.intensity, Color(5.0));
}

}  // namespace
}  // namespace candela::test
