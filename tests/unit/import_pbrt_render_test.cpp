// pbrt-v4 scenes rendered: Bitterli's Cornell box against Tungsten's reference render, a point
// light against candela's own scene of the same content, one- and two-sided area lights, and
// the camera's handedness (what is on the left of pbrt's image is on the left of candela's).
#include <gtest/gtest.h>

#include <cstdio>

#include "candela/image/image_io.h"
#include "film_stats.h"
#include "import_pbrt_test_util.h"
#include "render_util.h"

namespace candela {
namespace {

using test::load_pbrt;
using test::RegionEstimate;
using test::write_pbrt;

std::unique_ptr<Scene> pbrt_scene(const std::string& path) {
  return std::make_unique<Scene>(load_pbrt(path));
}

// --- Bitterli's Cornell box (CC0, ../shared/verify/cornell/bitterli_cc0/) against the
// Tungsten reference in the same folder, box-filtered down to 32 x 32.
TEST(ImportPbrtCornell, LoadsAndMatchesTheTungstenReference) {
  const std::string dir = std::string(CANDELA_SHARED_DIR) + "/verify/cornell/bitterli_cc0/";
  const ImportedScene imported = import_pbrt(dir + "pbrt-v4_scene.pbrt");
  // The file: 8 trianglemeshes (7 walls and boxes, 1 light) with 36 triangles, 8 named materials
  // plus the light's emissive copy; camera at (0, 1, 6.8) looking down -z, fov 19.5, 1024^2.
  ASSERT_EQ(imported.document["shapes"].size(), 8u);
  size_t triangles = 0;
  for (const auto& [file, mesh] : imported.meshes) triangles += mesh.triangles.size();
  EXPECT_EQ(triangles, 36u);
  EXPECT_EQ(imported.document["materials"].size(), 9u);
  const scene_json::Json& cam = imported.document["camera"];
  EXPECT_EQ(cam["position"], scene_json::Json({0.0, 1.0, 6.8}));
  EXPECT_NEAR(cam["look_at"][2].get<double>(), 5.8, 1e-12);
  EXPECT_EQ(cam["fov"], 19.5);
  EXPECT_EQ(cam["resolution"], scene_json::Json({1024, 1024}));
  EXPECT_EQ(imported.document["render"]["spp"], 64);
  EXPECT_EQ(imported.document["render"]["max_depth"], 65);
  const scene_json::Json& light = imported.document["materials"]["Light+emission0"];
  EXPECT_EQ(light["emission"], scene_json::Json({17.0, 12.0, 4.0}));
  EXPECT_EQ(light["two_sided"], false);

  auto scene = std::make_unique<Scene>(test::load_imported(imported, dir + "pbrt-v4_scene.pbrt"));
  scene->camera.width = scene->camera.height = 32;
  const test::Rendered r = test::render(std::move(scene), "path", 1024);

  const Image reference = read_image(dir + "cornell-box_TungstenRender.exr");
  ASSERT_EQ(reference.width % 32, 0);
  ASSERT_EQ(reference.width, reference.height);
  const int f = reference.width / 32;
  const auto ref_block = [&](int x0, int y0, int x1, int y1) {
    Color sum(0.0);
    for (int y = y0 * f; y < y1 * f; ++y)
      for (int x = x0 * f; x < x1 * f; ++x) sum += reference.at(x, y);
    return sum / static_cast<double>((x1 - x0) * (y1 - y0) * f * f);
  };
  const RegionEstimate e = test::image_estimate(r.film());
  const Color ref_mean = ref_block(0, 0, 32, 32);
  std::printf(
      "cornell (pbrt-v4 import) 32x32 1024 spp: mean (%.5f, %.5f, %.5f) +- (%.5f, %.5f, "
      "%.5f), Tungsten (%.5f, %.5f, %.5f)\n",
      e.mean.r, e.mean.g, e.mean.b, e.standard_error.r, e.standard_error.g, e.standard_error.b,
      ref_mean.r, ref_mean.g, ref_mean.b);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(e.mean[c], ref_mean[c], 0.01 * ref_mean[c]) << "image mean, channel " << c;
    EXPECT_LT(e.standard_error[c], 0.005 * ref_mean[c]);  // the 1 % bound means something
  }
  double worst = 0;
  for (int by = 0; by < 32; by += 8)
    for (int bx = 0; bx < 32; bx += 8) {
      const RegionEstimate b = test::region_estimate(r.film(), bx, by, bx + 8, by + 8);
      const Color ref = ref_block(bx, by, bx + 8, by + 8);
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(b.mean[c], ref[c], 0.03 * ref[c] + 5 * b.standard_error[c])
            << "block " << bx << "," << by << " channel " << c;
        if (ref[c] > 0) worst = std::max(worst, std::abs(b.mean[c] / ref[c] - 1));
      }
    }
  std::printf("cornell (pbrt-v4 import): largest 8x8 block difference %.2f %%\n", 100 * worst);
}

// load_scene() on a .pbrt file gives the Scene of import_pbrt + load_scene_document.
TEST(ImportPbrtCornell, LoadSceneReadsThePbrtFileDirectly) {
  const std::string path =
      std::string(CANDELA_SHARED_DIR) + "/verify/cornell/bitterli_cc0/pbrt-v4_scene.pbrt";
  const auto direct = std::make_unique<Scene>(load_scene(path));
  const Scene imported = load_pbrt(path);
  EXPECT_EQ(direct->format, "pbrt-v4");
  ASSERT_EQ(direct->shapes.size(), imported.shapes.size());
  EXPECT_EQ(direct->materials.size(), imported.materials.size());
  for (size_t i = 0; i < imported.shapes.size(); ++i) {
    const auto* a = std::get_if<TriangleMeshShape>(&direct->shapes[i].geometry);
    const auto* b = std::get_if<TriangleMeshShape>(&imported.shapes[i].geometry);
    ASSERT_TRUE(a && b);
    EXPECT_EQ(a->positions, b->positions) << "shape " << i;
    EXPECT_EQ(a->triangles, b->triangles) << "shape " << i;
  }
}

// --- A pbrt point light "I" against candela's own scene of the same content.
TEST(ImportPbrtPointLight, EqualsTheHandWrittenCandelaScene) {
  const std::string path = write_pbrt("point.pbrt", R"(
Scale -1 1 1
LookAt 0 3 6  0 0.5 0  0 1 0
Camera "perspective" "float fov" 40
Film "rgb" "integer xresolution" 32 "integer yresolution" 32
Sampler "independent" "integer pixelsamples" 16
Integrator "path" "integer maxdepth" 1
WorldBegin
LightSource "point" "rgb I" [5 4 3] "float scale" 2 "point3 from" [1 3 2]
Material "diffuse" "rgb reflectance" [0.7 0.6 0.5]
Shape "trianglemesh" "point3 P" [-3 0 -3  -3 0 3  3 0 3  3 0 -3] "integer indices" [0 1 2 0 2 3]
AttributeBegin
  Material "diffuse" "rgb reflectance" [0.2 0.5 0.8]
  Translate 0 0.5 0
  Shape "sphere" "float radius" 0.5
AttributeEnd
)");
  const char* candela_json = R"({
    "camera": {"position": [0, 3, 6], "look_at": [0, 0.5, 0], "up": [0, 1, 0], "fov": 40,
               "resolution": [32, 32]},
    "render": {"integrator": "path", "spp": 16, "max_depth": 1},
    "materials": {"floor": {"type": "diffuse", "albedo": [0.7, 0.6, 0.5]},
                  "ball": {"type": "diffuse", "albedo": [0.2, 0.5, 0.8]}},
    "lights": [{"type": "point", "position": [1, 3, 2], "intensity": [10, 8, 6]}],
    "shapes": [{"type": "mesh", "positions": [[-3, 0, -3], [-3, 0, 3], [3, 0, 3], [3, 0, -3]],
                "indices": [[0, 1, 2], [0, 2, 3]], "material": "floor"},
               {"type": "sphere", "center": [0, 0.5, 0], "radius": 0.5, "material": "ball"}]})";
  const test::Rendered a = test::render(pbrt_scene(path), "path", 16);
  const test::Rendered b = test::render_json(candela_json);
  ASSERT_EQ(a.scene->lights.size(), 1u);
  int blocks = 0;
  for (int by = 0; by < 32; by += 8)
    for (int bx = 0; bx < 32; bx += 8) {
      const RegionEstimate p = test::region_estimate(a.film(), bx, by, bx + 8, by + 8);
      const RegionEstimate q = test::region_estimate(b.film(), bx, by, bx + 8, by + 8);
      for (int c = 0; c < 3; ++c) {
        const double se = std::hypot(p.standard_error[c], q.standard_error[c]);
        EXPECT_NEAR(p.mean[c], q.mean[c], std::max(5 * se, 1e-9 * q.mean[c]))
            << "block " << bx << "," << by << " channel " << c;
      }
      blocks += q.mean.r > 0.01;
    }
  EXPECT_GT(blocks, 8);  // the comparison sees lit surfaces
  double largest = 0;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x)
      largest = std::max(largest, glm::length(a.film().pixel(x, y) - b.film().pixel(x, y)));
  std::printf("point light: largest pixel difference %.3g (0 when the Scenes are equal)\n",
              largest);
}

// Centre pixel of a render of a 2 x 2 emitting quad in z = 0, wound counter-clockwise seen from
// +z, seen by a camera at z = -3 (from its back side).
Color centre_of_area_light(const std::string& name, const std::string& attributes) {
  const std::string path = write_pbrt(name, R"(
LookAt 0 0 -3  0 0 0  0 1 0
Camera "perspective" "float fov" 30
Film "rgb" "integer xresolution" 8 "integer yresolution" 8
WorldBegin
AttributeBegin
)" + attributes + R"(
  Shape "trianglemesh" "point3 P" [-1 -1 0  1 -1 0  1 1 0  -1 1 0] "integer indices" [0 1 2 0 2 3]
AttributeEnd
)");
  const test::Rendered r = test::render(pbrt_scene(path), "path", 4);
  return r.film().pixel(4, 4);
}

TEST(ImportPbrtAreaLight, OneSidedEmitsOnTheSideOfItsNormal) {
  const Color back =
      centre_of_area_light("area_back.pbrt", R"(AreaLightSource "diffuse" "rgb L" [2 3 4])");
  const Color reversed = centre_of_area_light(
      "area_reversed.pbrt", "ReverseOrientation\nAreaLightSource \"diffuse\" \"rgb L\" [2 3 4]");
  const Color two = centre_of_area_light(
      "area_two.pbrt", R"(AreaLightSource "diffuse" "rgb L" [2 3 4] "bool twosided" true
                          "float scale" 0.5)");
  EXPECT_EQ(back, Color(0.0));  // the camera sees the back: pbrt-v4 emits along n only
  EXPECT_NEAR(reversed.r, 2.0, 1e-6);
  EXPECT_NEAR(reversed.b, 4.0, 1e-6);
  EXPECT_NEAR(two.g, 1.5, 1e-6);
}

// Red emitting sphere at x = red_x, blue at -red_x; returns (L - R) / (L + R) of the red in the
// left (L) and right (R) halves of the image: 1 if all red is on the left, -1 if on the right.
double red_left_minus_right(const std::string& name, const std::string& camera, double red_x) {
  const std::string path = write_pbrt(name, camera + R"(
Camera "perspective" "float fov" 50
Film "rgb" "integer xresolution" 32 "integer yresolution" 16
WorldBegin
AttributeBegin
  AreaLightSource "diffuse" "rgb L" [1 0 0]
  Translate )" + std::to_string(red_x) + R"( 0 0
  Shape "sphere" "float radius" 0.6
AttributeEnd
AttributeBegin
  AreaLightSource "diffuse" "rgb L" [0 0 1]
  Translate )" + std::to_string(-red_x) + R"( 0 0
  Shape "sphere" "float radius" 0.6
AttributeEnd
)");
  const test::Rendered r = test::render(pbrt_scene(path), "path", 1);
  const RegionEstimate left = test::region_estimate(r.film(), 0, 0, 16, 16);
  const RegionEstimate right = test::region_estimate(r.film(), 16, 0, 32, 16);
  EXPECT_GT(left.mean.r + right.mean.r, 0.02);  // the spheres are in view
  return (left.mean.r - right.mean.r) / (left.mean.r + right.mean.r);
}

TEST(ImportPbrtCamera, WhatIsLeftInPbrtIsLeftInCandela) {
  // pbrt-v4: raster x grows along camera +x = normalize(cross(up, dir)) (transform.cpp LookAt,
  // cameras.h rasterFromScreen). Looking down +z with y up, that is world +x: -x is on the left.
  EXPECT_GT(red_left_minus_right("left_y_up.pbrt", "LookAt 0 0 -5  0 0 0  0 1 0", -1.5), 0.9);
  // Looking down +y with z up, camera +x = cross(z, y) = -x: +x is on the left.
  EXPECT_GT(red_left_minus_right("left_z_up.pbrt", "LookAt 0 -5 0  0 0 0  0 0 1", 1.5), 0.9);
  // "Scale -1 1 1" before LookAt mirrors pbrt's image: -x is now on the right.
  EXPECT_LT(
      red_left_minus_right("left_flipped.pbrt", "Scale -1 1 1\nLookAt 0 0 -5  0 0 0  0 1 0", -1.5),
      -0.9);
}

// Instancing needs the loader's "objects" (another part of issue 14): skipped until it lands.
TEST(ImportPbrtInstancing, InstancesRenderLikeCopies) {
  const std::string body = R"(
Scale -1 1 1
LookAt 0 0 -6  0 0 0  0 1 0
Camera "perspective" "float fov" 50
Film "rgb" "integer xresolution" 16 "integer yresolution" 16
WorldBegin
LightSource "point" "rgb I" [10 10 10] "point3 from" [0 0 -4]
)";
  const std::string inst = write_pbrt("inst_render.pbrt", body + R"(
ObjectBegin "ball"
  Shape "sphere" "float radius" 0.7
ObjectEnd
AttributeBegin
  Translate 1 0 0
  ObjectInstance "ball"
AttributeEnd
AttributeBegin
  Translate -1 0.5 0
  ObjectInstance "ball"
AttributeEnd
)");
  const std::string copies = write_pbrt("copies_render.pbrt", body + R"(
AttributeBegin
  Translate 1 0 0
  Shape "sphere" "float radius" 0.7
AttributeEnd
AttributeBegin
  Translate -1 0.5 0
  Shape "sphere" "float radius" 0.7
AttributeEnd
)");
  std::unique_ptr<Scene> scene = pbrt_scene(inst);
  const test::Rendered a = test::render(std::move(scene), "path", 4);
  const test::Rendered b = test::render(pbrt_scene(copies), "path", 4);
  test::expect_agreement(b.film(), a.film(), "instances vs copies");
}

}  // namespace
}  // namespace candela
