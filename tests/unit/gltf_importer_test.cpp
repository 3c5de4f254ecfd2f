// glTF 2.0 (src/candela/scene/importers/gltf_importer.h, the `gltf` shape): node transforms,
// primitives, materials, textures, lights, the camera, .glb, bad files. The expected values are
// worked out by hand from tests/data/import/gltf/make_gltf.py.
#include <gtest/gtest.h>

#include <cmath>

#include "candela/image/image_io.h"
#include "candela/materials/texture.h"
#include "scene_test_util.h"

namespace candela::test {
namespace {

const std::string kGltf = std::string(CANDELA_SOURCE_DIR) + "/tests/data/import/gltf/";

J gltf_scene(const std::string& file, const std::string& extra = "{}") {
  J scene = base_scene();
  J shape = {{"type", "gltf"}, {"file", file}};
  shape.update(J::parse(extra));
  scene["shapes"].push_back(shape);
  return scene;
}

const TriangleMeshShape& mesh_of(const Scene& scene, std::size_t shape) {
  return std::get<TriangleMeshShape>(scene.shapes.at(shape).geometry);
}

void expect_near(const Vec3& a, const Vec3& b, const char* what) {
  EXPECT_NEAR(glm::length(a - b), 0.0, 1e-12)
      << what << ": (" << a.x << ", " << a.y << ", " << a.z << ") vs (" << b.x << ", " << b.y
      << ", " << b.z << ")";
}

TEST(ImportGltf, NodeHierarchyAndPrimitives) {
  Scene scene;
  warnings_of(gltf_scene(kGltf + "scene.gltf"), &scene);
  // The sphere of base_scene, then the triangle, the quad and the strip (the lines are left out).
  ASSERT_EQ(scene.shapes.size(), 4u);
  for (std::size_t i = 1; i < 4; ++i) {
    EXPECT_EQ(scene.shapes[i].type, "gltf");
    EXPECT_EQ(scene.shapes[i].pointer, "/shapes/1");
  }
  // Triangle: T(1, 2, 3) R_z(90 degrees) S(2) applied to (0,0,0), (1,0,0), (0,1,0).
  const TriangleMeshShape& tri = mesh_of(scene, 1);
  expect_near(tri.positions[0], Vec3(1, 2, 3), "tri 0");
  expect_near(tri.positions[1], Vec3(1, 4, 3), "tri 1");
  expect_near(tri.positions[2], Vec3(-1, 2, 3), "tri 2");
  EXPECT_EQ(tri.triangles, std::vector<glm::ivec3>{glm::ivec3(0, 1, 2)});
  // Quad: T(1, 2, 3) times the matrix that mirrors x and moves to z = -1.
  const TriangleMeshShape& quad = mesh_of(scene, 2);
  expect_near(quad.positions[0], Vec3(1, 2, 2), "quad 0");
  expect_near(quad.positions[1], Vec3(0, 2, 2), "quad 1");
  expect_near(quad.positions[2], Vec3(0, 3, 2), "quad 2");
  ASSERT_EQ(quad.triangles.size(), 2u);
  // A mirroring transform keeps the front side (+z) in front (specification 3.7.2.1): the
  // winding is reversed so that (v1 - v0) x (v2 - v0) still points along +z.
  for (const glm::ivec3& t : quad.triangles) {
    const Vec3 n = glm::cross(quad.positions[t.y] - quad.positions[t.x],
                              quad.positions[t.z] - quad.positions[t.x]);
    EXPECT_GT(n.z, 0.0);
  }
  ASSERT_EQ(quad.normals.size(), 4u);
  for (const Vec3& n : quad.normals) expect_near(n, Vec3(0, 0, 1), "quad normal");  // (0,0,2)
  // Normalized unsigned short uvs (0, 1), (1, 1), (1, 0), (0, 0), v flipped to candela's.
  ASSERT_EQ(quad.uvs.size(), 4u);
  EXPECT_EQ(quad.uvs[0], Vec2(0, 0));
  EXPECT_EQ(quad.uvs[1], Vec2(1, 0));
  EXPECT_EQ(quad.uvs[2], Vec2(1, 1));
  EXPECT_EQ(quad.uvs[3], Vec2(0, 1));
  // Strip with unsigned int indices 0 1 3 2: triangles (0, 1, 3) and (1, 2, 3), both front +z.
  const TriangleMeshShape& strip = mesh_of(scene, 3);
  ASSERT_EQ(strip.triangles.size(), 2u);
  for (const glm::ivec3& t : strip.triangles) {
    const Vec3 n = glm::cross(strip.positions[t.y] - strip.positions[t.x],
                              strip.positions[t.z] - strip.positions[t.x]);
    EXPECT_NEAR(n.z, 1.0, 1e-12);  // area 1/2 each, front still +z after the mirror
  }
  EXPECT_TRUE(strip.normals.empty());
}

TEST(ImportGltf, MaterialsMapToRoughDielectricAndTheDefault) {
  Scene scene;
  const std::string warnings = warnings_of(gltf_scene(kGltf + "scene.gltf"), &scene);
  const Material& red = scene.materials[mesh_of(scene, 1).material];
  EXPECT_EQ(red.name, "scene/red");
  const auto& r = std::get<RoughMaterial>(red.model);
  EXPECT_EQ(r.base.value, Color(0.8, 0.2, 0.1));
  EXPECT_EQ(r.roughness, 0.3);
  EXPECT_EQ(r.metallic, 0.1);
  EXPECT_EQ(red.emission, Color(4, 2, 1));  // emissiveFactor x emissiveStrength 4
  EXPECT_TRUE(red.two_sided);
  const Material& glass = scene.materials[mesh_of(scene, 2).material];
  EXPECT_EQ(glass.name, "scene/glass");
  const auto& d = std::get<DielectricMaterial>(glass.model);
  EXPECT_EQ(d.ior, 1.33);
  EXPECT_EQ(d.tint.value, Color(0.9, 1, 0.9));
  EXPECT_FALSE(glass.two_sided);
  EXPECT_TRUE(contains(warnings,
                       "/materials/1: KHR_materials_transmission 1 mapped to a smooth "
                       "dielectric of ior 1.33"));
  // No material: the specification's default (base 1, metallic 1, roughness 1).
  const Material& fallback = scene.materials[mesh_of(scene, 3).material];
  EXPECT_EQ(fallback.name, "scene/default");
  const auto& f = std::get<RoughMaterial>(fallback.model);
  EXPECT_EQ(f.base.value, Color(1.0));
  EXPECT_EQ(f.metallic, 1.0);
  EXPECT_EQ(f.roughness, 1.0);
  EXPECT_TRUE(contains(warnings,
                       "/meshes/1/primitives/2: mode 1 (points or lines) is not a "
                       "surface; left out"));
}

TEST(ImportGltf, PunctualLights) {
  Scene scene;
  const std::string warnings = warnings_of(gltf_scene(kGltf + "scene.gltf"), &scene);
  ASSERT_EQ(scene.lights.size(), 3u);
  const auto& point = std::get<PointLight>(scene.lights[0]);
  expect_near(point.position, Vec3(0, 4, 0), "point");
  EXPECT_EQ(point.intensity, Color(8, 4, 2));   // colour x intensity (candela), passed through
  EXPECT_EQ(point.attenuation, Vec3(0, 0, 1));  // inverse square, as the extension says
  const auto& spot = std::get<SpotLight>(scene.lights[1]);
  expect_near(spot.position, Vec3(1, 5, 0), "spot");
  expect_near(spot.direction, Vec3(0, -1, 0), "spot direction");
  EXPECT_EQ(spot.intensity, Color(2.0));
  EXPECT_NEAR(spot.cutoff_deg, 0.6 * 180 / kPi, 1e-12);
  // cos^e equals the extension's squared ramp halfway between the cones (angle 0.4).
  const double ramp = (std::cos(0.4) - std::cos(0.6)) / (std::cos(0.2) - std::cos(0.6));
  EXPECT_NEAR(std::pow(std::cos(0.4), spot.exponent), ramp * ramp, 1e-12);
  EXPECT_TRUE(contains(warnings, "range 10 is ignored"));
  const auto& sun = std::get<DirectionalLight>(scene.lights[2]);
  expect_near(sun.direction, Vec3(0, -1, 0), "directional");
  EXPECT_EQ(sun.intensity, Color(1.5, 1.5, 3));
}

TEST(ImportGltf, CameraOnlyWhenTheSceneHasNone) {
  Scene with_camera;
  warnings_of(gltf_scene(kGltf + "scene.gltf"), &with_camera);
  EXPECT_EQ(with_camera.camera.position, Vec3(0, 0, 5));  // base_scene's own camera
  EXPECT_EQ(with_camera.camera.width, 8);

  Scene from_gltf;
  warnings_of(without("/camera", gltf_scene(kGltf + "scene.gltf")), &from_gltf);
  expect_near(from_gltf.camera.position, Vec3(0, 1, 10), "camera position");
  expect_near(from_gltf.camera.look_at, Vec3(-1, 1, 10), "camera looks along -x");
  expect_near(from_gltf.camera.up, Vec3(0, 1, 0), "camera up");
  EXPECT_NEAR(from_gltf.camera.fov_deg, 0.5 * 180 / kPi, 1e-12);
  EXPECT_EQ(from_gltf.camera.height, 512);
  EXPECT_EQ(from_gltf.camera.width, 768);  // aspectRatio 1.5

  // The shape's transform moves the camera too.
  Scene moved;
  warnings_of(without("/camera", gltf_scene(kGltf + "scene.gltf",
                                            R"({"transform": {"translate": [0, 0, -4]}})")),
              &moved);
  expect_near(moved.camera.position, Vec3(0, 1, 6), "moved camera");

  // Neither the scene nor its glTF files have a camera: the loader's usual message.
  EXPECT_EQ(error_of(without("/camera", gltf_scene(kGltf + "textured.gltf"))),
            "scene.json: missing required key 'camera'");
  EXPECT_EQ(error_of(without("/camera")), "scene.json: missing required key 'camera'");
}

TEST(ImportGltf, GlbLoadsTheSameSceneAsGltf) {
  Scene a, b;
  warnings_of(gltf_scene(kGltf + "scene.gltf"), &a);
  warnings_of(gltf_scene(kGltf + "scene.glb"), &b);
  ASSERT_EQ(a.shapes.size(), b.shapes.size());
  for (std::size_t i = 1; i < a.shapes.size(); ++i) {
    const TriangleMeshShape &ma = mesh_of(a, i), &mb = mesh_of(b, i);
    EXPECT_EQ(ma.positions, mb.positions);
    EXPECT_EQ(ma.triangles, mb.triangles);
    EXPECT_EQ(ma.normals, mb.normals);
    EXPECT_EQ(ma.uvs, mb.uvs);
    EXPECT_EQ(a.materials[ma.material].name, b.materials[mb.material].name);
    EXPECT_EQ(a.materials[ma.material].emission, b.materials[mb.material].emission);
  }
  ASSERT_EQ(a.lights.size(), b.lights.size());
  for (std::size_t i = 0; i < a.lights.size(); ++i)
    EXPECT_EQ(light_type_name(a.lights[i]), light_type_name(b.lights[i]));
}

TEST(ImportGltf, BaseColourTextureIsDecodedFromSrgbAndScaledByTheFactor) {
  Scene scene;
  warnings_of(gltf_scene(kGltf + "textured.gltf"), &scene);
  const Material& m = scene.materials[mesh_of(scene, 1).material];
  EXPECT_EQ(m.name, "textured/checker");
  const auto& r = std::get<RoughMaterial>(m.model);
  ASSERT_TRUE(r.base.textured());
  const Texture& t = scene.textures[r.base.texture];
  ASSERT_EQ(t.type, Texture::Type::kImage);
  const Image& image = scene.texture_images[t.image];
  ASSERT_EQ(image.width, 2);
  ASSERT_EQ(image.height, 2);
  const Color factor(0.5, 1, 1);
  EXPECT_EQ(image.at(0, 0), Color(0.5, 0, 0));  // code 255 red, top left
  EXPECT_EQ(image.at(1, 0), Color(0, 1, 0));
  EXPECT_EQ(image.at(0, 1), Color(0, 0, 1));
  const double grey = srgb_to_linear(128.0 / 255.0);
  for (int c = 0; c < 3; ++c)  // images hold floats
    EXPECT_FLOAT_EQ(static_cast<float>(image.at(1, 1)[c]), static_cast<float>(grey * factor[c]));
  // glTF uv (0, 1) is the image's lower left (blue); candela's uv there is (0, 0): the centre
  // of the lower-left texel, candela uv (0.25, 0.25), evaluates to blue.
  const TriangleMeshShape& quad = mesh_of(scene, 1);
  EXPECT_EQ(quad.uvs[0], Vec2(0, 0));
  EXPECT_EQ(eval_texture(r.base.texture, scene, Vec2(0.25, 0.25)), Color(0, 0, 1));
  EXPECT_EQ(eval_texture(r.base.texture, scene, Vec2(0.25, 0.75)), Color(0.5, 0, 0));
}

TEST(ImportGltf, MaterialOverrideTransformAndSceneMaterialsOfTheSameName) {
  Scene scene;
  warnings_of(gltf_scene(kGltf + "scene.gltf",
                         R"({"material": "white", "transform": {"translate": [10, 0, 0]}})"),
              &scene);
  EXPECT_EQ(scene.materials.size(), 1u);  // no glTF material added
  for (std::size_t i = 1; i < scene.shapes.size(); ++i) EXPECT_EQ(mesh_of(scene, i).material, 0);
  expect_near(mesh_of(scene, 1).positions[0], Vec3(11, 2, 3), "moved triangle");
  expect_near(std::get<PointLight>(scene.lights[0]).position, Vec3(10, 4, 0), "moved light");

  // A scene material named "<stem>/<name>" replaces the glTF one.
  J doc = gltf_scene(kGltf + "scene.gltf");
  doc["materials"]["scene/red"] = J::parse(R"({"type": "diffuse", "albedo": [0.1, 0.2, 0.3]})");
  Scene replaced;
  warnings_of(doc, &replaced);
  const Material& red = replaced.materials[mesh_of(replaced, 1).material];
  EXPECT_EQ(red.name, "scene/red");
  EXPECT_TRUE(std::holds_alternative<DiffuseMaterial>(red.model));
  EXPECT_TRUE(contains(error_of(gltf_scene(kGltf + "scene.gltf", R"({"material": "whte"})")),
                       "/shapes/1/material: unknown material 'whte'; did you mean 'white'?"));
}

TEST(ImportGltf, BadFilesNameTheFileAndTheJsonPointer) {
  const std::string prefix = "scene.json: /shapes/1/file: " + kGltf;
  EXPECT_EQ(error_of(gltf_scene(kGltf + "missing.gltf")),
            prefix + "missing.gltf: glTF file not found");
  EXPECT_TRUE(contains(error_of(gltf_scene(kGltf + "not_json.gltf")),
                       prefix + "not_json.gltf: invalid glTF file: "));
  EXPECT_EQ(error_of(gltf_scene(kGltf + "overrun.gltf")),
            prefix +
                "overrun.gltf: /meshes/0/primitives/0 indices (/accessors/1): 300 elements "
                "of 1 bytes from byte 0 overrun its bufferView of 3 bytes");
  EXPECT_EQ(error_of(gltf_scene(kGltf + "bad_index.gltf")),
            prefix + "bad_index.gltf: /meshes/0/primitives/0: index 3 is outside the 3 vertices");
  const std::string error = error_of(gltf_scene(kGltf + "not_json.gltf"));
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
}

}  // namespace
}  // namespace candela::test
