// The Tungsten importer on small files: transforms against matrices computed by hand from
// Tungsten's formulas (JsonPtr.cpp, Mat4f.cpp), each primitive's geometry and orientation,
// named and inline BSDFs, camera and integrator settings, .wo3 meshes, and bad files.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>

#include "candela/image/image_io.h"
#include "candela/lights/environment.h"
#include "candela/scene/importers/tungsten/tungsten_camera.h"
#include "candela/scene/importers/tungsten/tungsten_mesh.h"
#include "candela/scene/importers/tungsten/tungsten_transform.h"
#include "candela/scene/importers/tungsten/wo3_reader.h"
#include "candela/scene/transform.h"
#include "import_tungsten_test_util.h"

namespace candela::test {
namespace {

using scene_json::Json;

Mat4 transform_of(const std::string& json) {
  ImportedScene scene;
  scene_json::FileContext file;
  file.file = "t.json";
  tungsten::Context context(scene, file);
  const Json j = Json::parse(json);
  return tungsten::read_transform(scene_json::Node(j, "/t", context.file), context);
}

void expect_column(const Mat4& m, int c, const Vec3& v) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(m[c][i], v[i], 1e-12) << "column " << c << " row " << i;
}

Vec3 vec3_of(const Json& j) {
  return Vec3(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
}

// (v1 - v0) x (v2 - v0) of a candela "mesh" shape's first triangle.
Vec3 first_normal(const Json& shape) {
  const Json& i = shape["indices"][0];
  const Vec3 a = vec3_of(shape["positions"][i[0].get<int>()]);
  const Vec3 b = vec3_of(shape["positions"][i[1].get<int>()]);
  const Vec3 c = vec3_of(shape["positions"][i[2].get<int>()]);
  return glm::cross(b - a, c - a);
}

double mesh_area(const Json& shape) {
  double area = 0.0;
  for (const Json& i : shape["indices"]) {
    const Vec3 a = vec3_of(shape["positions"][i[0].get<int>()]);
    const Vec3 b = vec3_of(shape["positions"][i[1].get<int>()]);
    const Vec3 c = vec3_of(shape["positions"][i[2].get<int>()]);
    area += 0.5 * glm::length(glm::cross(b - a, c - a));
  }
  return area;
}

TEST(ImportTungsten, RotationsFollowMat4fRotYXZ) {
  // Mat4f::rotYXZ's entries: rotation about y by 90 turns +x to +z (left-handed about y), about
  // x by 90 turns +y to +z, about z by 90 turns +x to +y.
  const Mat4 ry = transform_of(R"({"rotation": [0, 90, 0]})");
  expect_column(ry, 0, Vec3(0, 0, 1));
  expect_column(ry, 2, Vec3(-1, 0, 0));
  expect_column(transform_of(R"({"rotation": [90, 0, 0]})"), 1, Vec3(0, 0, 1));
  expect_column(transform_of(R"({"rotation": [0, 0, 90]})"), 0, Vec3(0, 1, 0));
  // A general triple: z first, then x, then y (with the y angle negated in the right-handed
  // glRotate convention of candela's rotation_matrix).
  const Mat4 m = transform_of(R"({"rotation": [30, -50, 110]})");
  const Mat4 expected = rotation_matrix(Vec3(0, 1, 0), 50) * rotation_matrix(Vec3(1, 0, 0), 30) *
                        rotation_matrix(Vec3(0, 0, 1), 110);
  for (int c = 0; c < 3; ++c) expect_column(m, c, Vec3(expected[c]));
}

TEST(ImportTungsten, TransformIsTranslateRotateScale) {
  const Mat4 m =
      transform_of(R"({"position": [1, 2, 3], "scale": [2, 3, 4], "rotation": [0, 0, 90]})");
  expect_column(m, 0, Vec3(0, 2, 0));   // R (2, 0, 0)
  expect_column(m, 1, Vec3(-3, 0, 0));  // R (0, 3, 0)
  expect_column(m, 2, Vec3(0, 0, 4));
  expect_column(m, 3, Vec3(1, 2, 3));
  expect_column(transform_of(R"({"scale": 2})"), 1, Vec3(0, 2, 0));  // a number is [2, 2, 2]
  // look_at: z = normalize(look_at - position), y = up, x = y x z (right-handed).
  const Mat4 cam =
      transform_of(R"({"position": [0, 1, 6.8], "look_at": [0, 1, 0], "up": [0, 1, 0]})");
  expect_column(cam, 0, Vec3(-1, 0, 0));
  expect_column(cam, 1, Vec3(0, 1, 0));
  expect_column(cam, 2, Vec3(0, 0, -1));
  // 16 numbers, row-major.
  const Mat4 rows = transform_of("[1,0,0,5, 0,0,-1,6, 0,1,0,7, 0,0,0,1]");
  expect_column(rows, 1, Vec3(0, 0, 1));
  expect_column(rows, 3, Vec3(5, 6, 7));
}

TEST(ImportTungsten, QuadIsTheUnitSquareOfTheXzPlaneFacingPlusY) {
  // Quad.cpp: [-0.5, 0.5]^2 in xz, front normal edge1 x edge0 = M z x M x.
  const ImportedScene s = import_tungsten_text(tungsten_scene(
      R"([{"type": "quad", "transform": {"position": [0, 1, 0], "scale": [2, 1, 4]}},
          {"type": "quad", "transform": {"rotation": [90, 0, 0]}}])"));
  const Json& floor = s.document["shapes"][0];
  EXPECT_EQ(floor["type"], "mesh");
  const Vec3 n = first_normal(floor);
  EXPECT_GT(n.y, 0.0);
  EXPECT_NEAR(mesh_area(floor), 8.0, 1e-12);
  EXPECT_EQ(vec3_of(floor["positions"][0]), Vec3(-1, 1, -2));  // base = M 0 - (e0 + e1) / 2
  EXPECT_GT(first_normal(s.document["shapes"][1]).z, 0.0);     // Rx(90) turns +y to +z
  EXPECT_EQ(s.document["materials"]["tungsten_default"]["albedo"], Json::parse("[1, 1, 1]"));
}

TEST(ImportTungsten, CubeSphereDiskPointAndEnvironment) {
  const ImportedScene s = import_tungsten_text(tungsten_scene(R"([
      {"type": "cube", "transform": {"position": [0, 0.5, 0], "scale": [1, 2, 3]}},
      {"type": "sphere", "transform": {"position": [1, 2, 3], "scale": 0.5}},
      {"type": "disk", "transform": {"position": [0, 2, 0], "scale": 0.25, "rotation": [180, 0, 0]},
       "emission": 4},
      {"type": "point", "transform": {"position": [0, 3, 0]}, "power": 12.566370614359172},
      {"type": "infinite_sphere", "emission": [0.1, 0.2, 0.3]}])"));
  const Json& shapes = s.document["shapes"];
  ASSERT_EQ(shapes.size(), 3u);
  const Json& cube = shapes[0];
  EXPECT_EQ(cube["indices"].size(), 12u);
  EXPECT_NEAR(mesh_area(cube), 2 * (1 * 2 + 2 * 3 + 1 * 3), 1e-12);
  // Every face points away from the centre (0, 0.5, 0).
  for (const Json& i : cube["indices"]) {
    const Vec3 a = vec3_of(cube["positions"][i[0].get<int>()]);
    const Vec3 b = vec3_of(cube["positions"][i[1].get<int>()]);
    const Vec3 c = vec3_of(cube["positions"][i[2].get<int>()]);
    EXPECT_GT(glm::dot(glm::cross(b - a, c - a), (a + b + c) / 3.0 - Vec3(0, 0.5, 0)), 0.0);
  }
  EXPECT_EQ(vec3_of(shapes[1]["center"]), Vec3(1, 2, 3));
  EXPECT_EQ(shapes[1]["radius"], 0.5);
  const Json& disk = shapes[2];
  EXPECT_NEAR(mesh_area(disk), kPi * 0.25 * 0.25, 1e-12);  // the 64-gon keeps pi r^2
  EXPECT_LT(first_normal(disk).y, 0.0);                    // Rx(180): facing down
  const Json& lights = s.document["lights"];
  ASSERT_EQ(lights.size(), 2u);
  EXPECT_EQ(lights[0]["type"], "point");
  EXPECT_NEAR(lights[0]["intensity"][0].get<double>(), 1.0, 1e-12);  // power / (4 pi)
  EXPECT_EQ(lights[1]["type"], "environment");
  EXPECT_EQ(lights[1]["radiance"], Json::parse("[0.1, 0.2, 0.3]"));
  EXPECT_NO_THROW((void)load_scene_document(s.document, "s.json", &s.meshes));
}

TEST(ImportTungsten, PowerIsRadianceTimesPiTimesArea) {
  // Primitive::prepareForRender: emission = power * powerToRadianceFactor = power / (pi A).
  const ImportedScene s = import_tungsten_text(
      tungsten_scene(R"([
      {"type": "quad", "transform": {"scale": [2, 1, 0.5]}, "power": [10, 20, 30], "bsdf": "lamp"},
      {"type": "sphere", "transform": {"scale": 2}, "power": 1, "bsdf": {"type": "null"}}])",
                     R"([{"name": "lamp", "type": "lambert", "albedo": 0.5}])"));
  const Json& quad_material = s.document["materials"]["lamp_emitter0"];
  EXPECT_EQ(quad_material["type"], "diffuse");
  EXPECT_EQ(quad_material["albedo"], Json::parse("[0.5, 0.5, 0.5]"));
  EXPECT_NEAR(quad_material["emission"][2].get<double>(), 30.0 / (kPi * 1.0), 1e-12);
  const Json& sphere_material = s.document["materials"]["primitive1_emitter1"];
  EXPECT_EQ(sphere_material["albedo"], Json::parse("[0, 0, 0]"));  // null: black
  EXPECT_NEAR(sphere_material["emission"][0].get<double>(), 1.0 / (kPi * 4 * kPi * 4), 1e-15);
}

TEST(ImportTungsten, NamedAndInlineBsdfs) {
  const ImportedScene s = import_tungsten_text(tungsten_scene(
      R"([
      {"type": "quad", "bsdf": "gold"}, {"type": "quad", "bsdf": "copper_oxide"},
      {"type": "quad", "bsdf": "glass"}, {"type": "quad", "bsdf": "shiny"},
      {"type": "quad", "bsdf": "gold"},
      {"type": "quad", "bsdf": {"type": "mirror", "albedo": [0.9, 0.8, 0.7]}},
      {"type": "quad", "bsdf": {"type": "lambert", "albedo": {"type": "checker",
        "on_color": 1, "off_color": 0, "res_u": 4, "res_v": 2}}}])",
      R"([{"name": "gold", "type": "rough_conductor", "material": "Au", "roughness": 0.25},
          {"name": "copper_oxide", "type": "conductor", "material": "Cu2O"},
          {"name": "glass", "type": "dielectric", "ior": 1.33},
          {"name": "shiny", "type": "rough_plastic", "roughness": 0.04, "albedo": [0.2, 0.3, 0.4]}])"));
  const Json& m = s.document["materials"];
  EXPECT_EQ(m["gold"]["preset"], "gold");
  EXPECT_NEAR(m["gold"]["roughness"].get<double>(), 0.5, 1e-12);  // candela alpha = r^2 = 0.25
  EXPECT_NEAR(m["copper_oxide"]["eta"][0].get<double>(), 3.5492833755, 1e-9);
  EXPECT_EQ(m["glass"]["type"], "dielectric");
  EXPECT_EQ(m["glass"]["ior"], 1.33);
  EXPECT_EQ(m["shiny"]["type"], "rough");
  EXPECT_NEAR(m["shiny"]["roughness"].get<double>(), 0.2, 1e-12);
  EXPECT_EQ(m["primitive5"]["reflectance"], Json::parse("[0.9, 0.8, 0.7]"));
  EXPECT_EQ(m["primitive6"]["albedo"]["odd"], Json::parse("[1, 1, 1]"));  // on_color
  EXPECT_EQ(m["primitive6"]["albedo"]["scale"], Json::parse("[4.0, 2.0]"));
  EXPECT_EQ(s.document["shapes"][4]["material"], "gold");  // shared by name
  EXPECT_FALSE(s.notes.empty());                           // rough_plastic is approximate
  EXPECT_NO_THROW((void)load_scene_document(s.document, "s.json", &s.meshes));
}

TEST(ImportTungsten, CameraFovIsHorizontalAndSettingsMap) {
  EXPECT_NEAR(tungsten::vertical_fov_degrees(90.0, 64, 32), 2 * std::atan(0.5) * 180 / kPi, 1e-12);
  const ImportedScene s = import_tungsten_text(
      R"({"primitives": [{"type": "quad"}],
          "camera": {"type": "thinlens", "fov": 90, "resolution": [64, 32], "aperture_size": 0.1,
                     "focus_distance": 4, "transform": {"position": [0, 0, 3], "look_at": [0, 0, 0]}},
          "integrator": {"type": "path_tracer", "max_bounces": 2}, "renderer": {"spp": 9}})");
  const Json& cam = s.document["camera"];
  EXPECT_NEAR(cam["fov"].get<double>(), 2 * std::atan(0.5) * 180 / kPi, 1e-12);
  EXPECT_EQ(cam["resolution"], Json::parse("[64, 32]"));
  EXPECT_EQ(cam["lens_radius"], 0.1);
  EXPECT_EQ(cam["focus_distance"], 4.0);
  // max_bounces 2 = camera segment + one bounce: direct light only = candela max_depth 1.
  EXPECT_EQ(s.document["render"]["max_depth"], 1);
  EXPECT_EQ(s.document["render"]["spp"], 9);
}

TEST(ImportTungsten, Wo3MeshIsHeldInMemoryInLocalCoordinates) {
  tungsten::Wo3Mesh mesh;
  mesh.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  mesh.normals = {Vec3(0, 0, 1), Vec3(0, 0, 1), Vec3(0, 0, 1), Vec3(1, 0, 0)};
  mesh.uvs = {Vec2(0, 0), Vec2(1, 0), Vec2(0, 1), Vec2(0.1, 0.2)};
  mesh.triangles = {glm::ivec3(0, 1, 2), glm::ivec3(0, 2, 3)};
  mesh.materials = {0, 5};  // clamped to the last bsdf
  tungsten::write_wo3((tungsten_temp_dir() / "tet.wo3").string(), mesh);
  const ImportedScene s = import_tungsten_text(
      tungsten_scene(R"([
      {"type": "mesh", "file": "tet.wo3", "smooth": true, "bsdf": ["a", "b"],
       "transform": {"position": [1, 0, 0], "scale": [-1, 1, 1]}},
      {"type": "mesh", "file": "tet.wo3"}])",
                     R"([{"name": "a", "type": "lambert"}, {"name": "b", "type": "mirror"}])"));
  const std::string file = (tungsten_temp_dir() / "tet.wo3").lexically_normal().string();
  ASSERT_EQ(s.meshes.size(), 3u);
  const TriangleMeshShape& part_b = s.meshes.at(file + "#bsdf1,reversed");
  EXPECT_EQ(part_b.triangles.size(), 1u);
  EXPECT_EQ(part_b.triangles[0], glm::ivec3(0, 2, 1));  // mirrored: winding reversed
  EXPECT_EQ(part_b.normals.size(), 3u);
  EXPECT_TRUE(s.meshes.at(file + "#flat").normals.empty());  // smooth defaults to false
  const Json& shape = s.document["shapes"][1];
  EXPECT_EQ(shape["type"], "ply");
  EXPECT_EQ(shape["material"], "b");
  EXPECT_EQ(shape["transform"]["matrix"][0], Json::parse("[-1.0, 0.0, 0.0, 1.0]"));
}

TEST(ImportTungsten, EnvironmentImageKeepsTungstensOrientation) {
  // An 8 x 4 image, bright in column 4, whose centre u = 4.5/8 is Tungsten's direction
  // d = (cos(pi/8), 0, sin(pi/8)) (InfiniteSphere::directionToUV: u = 0.5 + atan2(z, x)/(2 pi)).
  Image image(8, 4);
  for (int y = 0; y < 4; ++y) image.set(4, y, Color(1, 0, 0));
  const std::string exr = (tungsten_temp_dir() / "env.exr").string();
  write_image(exr, image);
  const ImportedScene s = import_tungsten_text(
      tungsten_scene(R"([{"type": "quad"}, {"type": "infinite_sphere", "emission": "env.exr"}])"));
  const Scene scene = load_scene_document(s.document, "s.json", &s.meshes);
  const Environment env(scene);
  // The scene was rotated by W = Ry(90) (x, y, z) -> (z, y, -x): candela sees d at W d.
  const Vec3 d(std::cos(kPi / 8), 0, std::sin(kPi / 8));
  EXPECT_GT(env.radiance(Vec3(d.z, 0, -d.x)).r, 0.99);
  EXPECT_LT(env.radiance(d).r, 0.01);  // unrotated, it would be dark
  // The camera moved with the scene: Tungsten's (0, 0, 5) is candela's W (0, 0, 5) = (5, 0, 0).
  const Vec3 p = vec3_of(s.document["camera"]["position"]);
  EXPECT_NEAR(p.x, 5.0, 1e-12);
  EXPECT_NEAR(p.z, 0.0, 1e-12);
  EXPECT_FALSE(s.notes.empty());
}

TEST(ImportTungsten, EveryPrimitiveSceneLoadsAndRenders) {
  const std::string path =
      std::string(CANDELA_SOURCE_DIR) + "/tests/data/import/tungsten/all_primitives.json";
  const Scene scene = load_scene(path);
  EXPECT_EQ(scene.format, "tungsten");
  EXPECT_EQ(scene.shapes.size(), 5u);  // 2 quads, cube, sphere, disk
  EXPECT_EQ(scene.lights.size(), 2u);  // point, environment
  EXPECT_EQ(scene.render.max_depth, 15);
  for (const std::string& note : scene.import_notes)
    EXPECT_EQ(note.find('\n'), std::string::npos) << note;
}

// Loading the in-memory mesh needs the `ply` shape (the meshfiles branch of issue 14); skipped
// where this build does not have it yet.
TEST(ImportTungsten, Wo3MeshLoadsThroughThePlyShape) {
  tungsten::Wo3Mesh mesh;
  mesh.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  mesh.normals = {Vec3(0, 0, 1), Vec3(0, 0, 1), Vec3(0, 0, 1)};
  mesh.uvs = {Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)};
  mesh.triangles = {glm::ivec3(0, 1, 2)};
  mesh.materials = {0};
  tungsten::write_wo3((tungsten_temp_dir() / "tri.wo3").string(), mesh);
  const ImportedScene s = import_tungsten_text(tungsten_scene(
      R"([{"type": "mesh", "file": "tri.wo3", "smooth": true, "emission": 2,
           "transform": {"position": [0, 0, 1], "scale": [2, 1, 1]}}])"));
  const Scene scene = load_scene_document(s.document, "s.json", &s.meshes);
  ASSERT_EQ(scene.shapes.size(), 1u);
  const auto& tri = std::get<TriangleMeshShape>(scene.shapes[0].geometry);
  ASSERT_EQ(tri.positions.size(), 3u);
  EXPECT_EQ(tri.positions[1], Vec3(2, 0, 1));  // the transform applied on loading
  EXPECT_EQ(tri.normals.size(), 3u);
  EXPECT_EQ(scene.materials[static_cast<size_t>(tri.material)].emission, Color(2.0));
}

TEST(ImportTungsten, RecomputedNormalsSplitAtCreases) {
  // TriangleMesh::calcSmoothVertexNormals: faces within 27 degrees share (area-weighted) vertex
  // normals; across a sharper crease a vertex is split and keeps its face's normal.
  tungsten::Wo3Mesh fold;
  fold.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  fold.normals.assign(4, Vec3(0.0));
  fold.uvs.assign(4, Vec2(0.0));
  fold.triangles = {glm::ivec3(0, 1, 2), glm::ivec3(0, 2, 3)};  // normals +z and +x: 90 degrees
  fold.materials = {0, 0};
  tungsten::recompute_smooth_normals(fold);
  ASSERT_EQ(fold.positions.size(), 6u);  // vertices 0 and 2 split for the second face
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(fold.normals[fold.triangles[0][k]], Vec3(0, 0, 1));
    EXPECT_EQ(fold.normals[fold.triangles[1][k]], Vec3(1, 0, 0));
  }
  tungsten::Wo3Mesh gentle = fold;
  gentle.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(-1, 0, 0.2)};
  gentle.normals.assign(4, Vec3(0.0));
  gentle.uvs.assign(4, Vec2(0.0));
  gentle.triangles = {glm::ivec3(0, 1, 2), glm::ivec3(0, 2, 3)};  // 11 degrees apart
  tungsten::recompute_smooth_normals(gentle);
  ASSERT_EQ(gentle.positions.size(), 4u);
  const Vec3 n1(0, 0, 1), n2 = glm::cross(gentle.positions[2], gentle.positions[3]);
  const Vec3 shared = glm::normalize(n1 * 1.0 + n2);  // both faces' area-weighted normals
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(gentle.normals[0][i], shared[i], 1e-12);
  EXPECT_NEAR(gentle.normals[1].z, 1.0, 1e-12);  // only on the first face
}

TEST(ImportTungsten, BadFilesGiveOneLineWithThePointer) {
  const std::string unknown_primitive = tungsten_error(tungsten_scene(R"([{"type": "quadd"}])"));
  EXPECT_NE(unknown_primitive.find("bad.json: /primitives/0/type: unknown primitive type 'quadd'; "
                                   "did you mean 'quad'?"),
            std::string::npos)
      << unknown_primitive;
  const std::string unknown_bsdf = tungsten_error(tungsten_scene(
      R"([{"type": "quad", "bsdf": "m"}])", R"([{"name": "m", "type": "lambertt"}])"));
  EXPECT_NE(unknown_bsdf.find("bad.json: /bsdfs/0/type: unknown bsdf type 'lambertt'; did you "
                              "mean 'lambert'?"),
            std::string::npos)
      << unknown_bsdf;
  const std::string missing_bsdf = tungsten_error(tungsten_scene(
      R"([{"type": "quad", "bsdf": "whte"}])", R"([{"name": "white", "type": "lambert"}])"));
  EXPECT_NE(missing_bsdf.find("/primitives/0/bsdf: unknown bsdf 'whte'; did you mean 'white'? "
                              "defined bsdfs: white"),
            std::string::npos)
      << missing_bsdf;
  const std::string missing_mesh =
      tungsten_error(tungsten_scene(R"([{"type": "mesh", "file": "nowhere.wo3"}])"));
  EXPECT_NE(missing_mesh.find("bad.json: /primitives/0/file: mesh file 'nowhere.wo3' not found"),
            std::string::npos)
      << missing_mesh;
  const std::string wrong_type =
      tungsten_error(tungsten_scene(R"([{"type": "quad", "transform": {"position": "here"}}])"));
  EXPECT_NE(wrong_type.find("bad.json: /primitives/0/transform/position: expected a number or an "
                            "array of 3 numbers, found \"here\""),
            std::string::npos)
      << wrong_type;
  const std::string skydome = tungsten_error(tungsten_scene(R"([{"type": "skydome"}])"));
  EXPECT_NE(skydome.find("/primitives/0/type: skydome"), std::string::npos) << skydome;
  // A "type" that is not a string (libFuzzer, fuzz/regressions/tungsten): the look for an
  // environment image before the conversion threw nlohmann's type_error, an internal error.
  const std::string object_type = tungsten_error(tungsten_scene(R"([{"type": {"a": 1}}])"));
  EXPECT_NE(object_type.find("bad.json: /primitives/0/type: expected a string"), std::string::npos)
      << object_type;
  std::ifstream found(std::string(CANDELA_SOURCE_DIR) +
                      "/fuzz/regressions/tungsten/primitive_type_not_a_string.json");
  const std::string found_text((std::istreambuf_iterator<char>(found)),
                               std::istreambuf_iterator<char>());
  const std::string fuzz_find = tungsten_error(found_text);
  EXPECT_NE(fuzz_find.find("bad.json: /primitives/1/type: expected a string"), std::string::npos)
      << fuzz_find;
  for (const std::string& m :
       {unknown_primitive, unknown_bsdf, missing_mesh, wrong_type, object_type, fuzz_find})
    EXPECT_EQ(m.find('\n'), std::string::npos) << "one line: " << m;
}

}  // namespace
}  // namespace candela::test
