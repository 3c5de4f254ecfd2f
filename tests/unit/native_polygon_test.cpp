// Non-planar `quad` and `polygon` shapes are triangulated with one warning giving their deviation
// from flat (measured data, such as the Cornell box's, is not exactly planar).
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

#include "candela/job/render_job.h"
#include "scene_test_util.h"

namespace candela::test {
namespace {

const TriangleMeshShape& mesh_of(const Scene& s, size_t i) {
  return std::get<TriangleMeshShape>(s.shapes.at(i).geometry);
}

double mesh_area(const TriangleMeshShape& m) {
  double a = 0.0;
  for (const glm::ivec3& t : m.triangles)
    a += 0.5 * glm::length(glm::cross(m.positions[t.y] - m.positions[t.x],
                                      m.positions[t.z] - m.positions[t.x]));
  return a;
}

TEST(NativePolygon, NonPlanarQuadIsTriangulatedWithOneWarning) {
  // A saddle: by symmetry its Newell normal is +z and its best-fit plane z = h/2, from which every
  // vertex is h/2 away; its size (bounding-box diagonal) is sqrt(2 + h^2).
  const double h = 0.1;
  const J scene = with("/shapes/0", R"({"type": "quad", "material": "white",
      "vertices": [[0, 0, 0], [1, 0, 0.1], [1, 1, 0], [0, 1, 0.1]]})");
  Scene s;
  const std::string log = warnings_of(scene, &s);
  const double percent = 100.0 * (h / 2) / std::sqrt(2.0 + h * h);
  EXPECT_NEAR(percent, 3.5267, 1e-4);
  EXPECT_TRUE(contains(log,
                       "scene.json: /shapes/0: quad is not planar (max distance from its best-fit "
                       "plane 0.05 = 3.53 % of its size); triangulated"));
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 1);  // one warning
  const TriangleMeshShape& m = mesh_of(s, 0);
  // Split along the diagonal 0-2, as every quad (DESIGN.md section 2).
  EXPECT_EQ(m.triangles, (std::vector<glm::ivec3>{{0, 1, 2}, {0, 2, 3}}));
  EXPECT_EQ(s.shapes[0].type, "quad");
}

TEST(NativePolygon, NonPlanarPolygonIsTriangulatedWithOneWarning) {
  Scene s;
  const std::string log = warnings_of(with("/shapes/0", R"({"type": "polygon", "material": "white",
      "vertices": [[0, 0, 0], [2, 0, 0], [2, 1, 0.2], [1, 2, 0], [0, 1, 0.2]]})"),
                                      &s);
  EXPECT_TRUE(contains(log,
                       "scene.json: /shapes/0: polygon is not planar (max distance from its "
                       "best-fit plane "));
  EXPECT_TRUE(contains(log, "% of its size); triangulated"));
  EXPECT_EQ(mesh_of(s, 0).triangles.size(), 3u);
  // Each triangle faces the polygon's front (+z, counter-clockwise seen from above).
  for (const glm::ivec3& t : mesh_of(s, 0).triangles) {
    const auto& p = mesh_of(s, 0).positions;
    EXPECT_GT(glm::cross(p[t.y] - p[t.x], p[t.z] - p[t.x]).z, 0.0);
  }
}

TEST(NativePolygon, PlanarShapesLoadWithoutWarning) {
  const std::string log = warnings_of(with("/shapes/0", R"({"type": "quad", "material": "white",
      "vertices": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]})"));
  EXPECT_EQ(log, "");
  // A quad folded so far that one half faces backwards is still refused.
  EXPECT_TRUE(contains(error_of(with("/shapes/0", R"({"type": "quad", "material": "white",
      "vertices": [[0, 0, 0], [2, 1, 0], [0, 2, 0], [0.5, 1, 0.3]]})")),
                       "the quad is not convex or crosses itself"));
}

// The measured Cornell box (../shared/verify/cornell/cornell_geometry.json): 16 quads, some not
// planar (the measured box is out of square), loads as polygons and as quads, and renders with
// radiosity (which merges two triangles into one patch only where they form a planar
// parallelogram).
J measured_cornell_box(const std::string& type) {
  std::ifstream in(CANDELA_SHARED_DIR "/verify/cornell/cornell_geometry.json");
  EXPECT_TRUE(in.good());
  const nlohmann::json data = nlohmann::json::parse(in);
  const nlohmann::json& box = data.at("original_cornell_box");
  J scene = J::parse(R"({
    "camera": {"position": [278, 273, -800], "look_at": [278, 273, 0], "fov": 39.3076,
               "resolution": [16, 16]},
    "materials": {
      "white": {"type": "diffuse", "albedo": [0.7339, 0.7358, 0.6978]},
      "green": {"type": "diffuse", "albedo": [0.1329, 0.3508, 0.1136]},
      "red": {"type": "diffuse", "albedo": [0.5761, 0.0832, 0.0562]},
      "light": {"type": "diffuse", "albedo": 0, "emission": 15}
    },
    "shapes": []
  })");
  for (const nlohmann::json& surface : box.at("surfaces")) {
    J shape = {{"type", type}, {"material", surface.at("material").get<std::string>()}};
    J vertices = J::parse(surface.at("quad").dump());
    if (surface.at("material") == "light")  // 1 mm below the ceiling, as renderers usually put it
      for (J& v : vertices) v[1] = v[1].get<double>() - 1.0;
    shape["vertices"] = vertices;
    scene["shapes"].push_back(shape);
  }
  return scene;
}

TEST(NativePolygon, MeasuredCornellBoxLoadsAsPolygonsAndQuads) {
  for (const std::string type : {"polygon", "quad"}) {
    SCOPED_TRACE(type);
    Scene s;
    const std::string log = warnings_of(measured_cornell_box(type), &s);
    std::printf("%s", log.c_str());
    ASSERT_EQ(s.shapes.size(), 16u);
    EXPECT_TRUE(contains(log, type + " is not planar"));  // the left wall, at least
    // The floor is planar (y = 0): its triangles add up to its area, the trapezoid
    // (552.8 + 549.6) / 2 x 559.2.
    EXPECT_NEAR(mesh_area(mesh_of(s, 0)), (552.8 + 549.6) / 2 * 559.2, 1e-6);
    for (size_t i = 0; i < s.shapes.size(); ++i) EXPECT_EQ(mesh_of(s, i).triangles.size(), 2u);
  }
}

TEST(NativePolygon, MeasuredCornellBoxRendersWithRadiosity) {
  J scene = measured_cornell_box("polygon");
  scene["render"] = J::parse(R"({"integrator": "radiosity", "spp": 1,
                                 "radiosity": {"patches": 300, "display": "flat"}})");
  Scene s = load(scene);
  RenderControl control;
  const auto film = std::move(render_scene(s, control).film);
  double total = 0.0;
  for (int y = 0; y < film->height(); ++y)
    for (int x = 0; x < film->width(); ++x) {
      const Color c = film->pixel(x, y);
      ASSERT_TRUE(std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b));
      EXPECT_GE(min_component(c), 0.0);
      total += c.r + c.g + c.b;
    }
  EXPECT_GT(total, 0.0);
}

}  // namespace
}  // namespace candela::test
