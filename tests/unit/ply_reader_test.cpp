// PLY files (src/candela/scene/importers/ply_reader.h, ply_writer.h): write -> read bit for bit,
// ascii and binary files, polygons, the `ply` shape (transform, in-memory meshes), bad files.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <fstream>
#include <random>

#include "candela/scene/importers/ply_reader.h"
#include "candela/scene/importers/ply_writer.h"
#include "candela/scene/transform.h"
#include "scene_test_util.h"

namespace candela::test {
namespace {

const std::string kPly = std::string(CANDELA_SOURCE_DIR) + "/tests/data/import/ply/";

uint32_t bits(double v) {
  return std::bit_cast<uint32_t>(static_cast<float>(v));
}

// A mesh whose every value is a float, so that a float PLY can hold it exactly.
TriangleMeshShape random_float_mesh(bool normals, bool uvs, int vertices, int triangles) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> value(-1000.0f, 1000.0f);
  std::uniform_int_distribution<int> vertex(0, vertices - 1);
  TriangleMeshShape mesh;
  for (int i = 0; i < vertices; ++i) {
    mesh.positions.emplace_back(value(rng), value(rng) * 1e-3f, value(rng) * 1e7f);
    if (normals) mesh.normals.emplace_back(value(rng), value(rng), value(rng));
    if (uvs) mesh.uvs.emplace_back(value(rng) * 1e-6f, value(rng));
  }
  for (int t = 0; t < triangles; ++t)
    mesh.triangles.emplace_back(vertex(rng), vertex(rng), vertex(rng));
  return mesh;
}

TEST(ImportPly, WriteThenReadIsBitExact) {
  TempDir dir;
  for (const bool normals : {false, true})
    for (const bool uvs : {false, true}) {
      const TriangleMeshShape mesh = random_float_mesh(normals, uvs, 500, 900);
      const std::string path = (dir.path() / "m.ply").string();
      write_ply(path, mesh);
      const PlyMesh back = read_ply(path);
      ASSERT_EQ(back.mesh.positions.size(), mesh.positions.size());
      ASSERT_EQ(back.mesh.normals.size(), mesh.normals.size());
      ASSERT_EQ(back.mesh.uvs.size(), mesh.uvs.size());
      EXPECT_EQ(back.mesh.triangles, mesh.triangles);
      EXPECT_EQ(back.dropped_faces, 0);
      for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        for (int c = 0; c < 3; ++c) {
          EXPECT_EQ(bits(back.mesh.positions[i][c]), bits(mesh.positions[i][c]));
          EXPECT_EQ(back.mesh.positions[i][c], mesh.positions[i][c]);  // double == float value
          if (normals) {
            EXPECT_EQ(back.mesh.normals[i][c], mesh.normals[i][c]);
          }
        }
        if (uvs) {
          EXPECT_EQ(back.mesh.uvs[i], mesh.uvs[i]);
        }
      }
    }
}

TEST(ImportPly, WriterHeaderNamesFloatPropertiesAndUcharIntFaces) {
  TriangleMeshShape mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.uvs = {{0, 0}, {1, 0}, {0, 1}};
  mesh.triangles = {{0, 1, 2}};
  const std::string bytes = encode_ply(mesh);
  EXPECT_TRUE(contains(bytes, "format binary_little_endian 1.0\n"));
  EXPECT_TRUE(contains(bytes, "property float u\nproperty float v\n"));
  EXPECT_TRUE(contains(bytes, "property list uchar int vertex_indices\nend_header\n"));
  const std::size_t body = bytes.find("end_header\n") + 11;
  EXPECT_EQ(bytes.size() - body, 3 * 5 * 4 + 1 + 3 * 4u);  // 3 vertices of 5 floats, 1 face
}

TEST(ImportPly, BinaryCubeQuadsBecomeFans) {
  const PlyMesh ply = read_ply(kPly + "cube.ply");
  EXPECT_EQ(ply.mesh.positions.size(), 8u);
  EXPECT_EQ(ply.polygon_faces, 6);
  ASSERT_EQ(ply.mesh.triangles.size(), 12u);
  // Face 0 is (0, 3, 2, 1): the fan (0, 3, 2), (0, 2, 1).
  EXPECT_EQ(ply.mesh.triangles[0], glm::ivec3(0, 3, 2));
  EXPECT_EQ(ply.mesh.triangles[1], glm::ivec3(0, 2, 1));
  EXPECT_EQ(ply.mesh.positions[6], Vec3(0.5, 0.5, 0.5));
  EXPECT_TRUE(ply.mesh.normals.empty());
  EXPECT_TRUE(ply.mesh.uvs.empty());
}

TEST(ImportPly, AsciiWithNormalsUvsColoursAndAConcavePolygon) {
  const PlyMesh ply = read_ply(kPly + "faces_ascii.ply");
  const TriangleMeshShape& m = ply.mesh;
  ASSERT_EQ(m.positions.size(), 9u);
  ASSERT_EQ(m.normals.size(), 9u);
  ASSERT_EQ(m.uvs.size(), 9u);
  EXPECT_EQ(m.normals[0], Vec3(0, 0, 2));  // as stored; the shape makes it unit
  EXPECT_EQ(m.uvs[4], Vec2(0.5, 0.25));    // "s t" read as uv, not flipped
  EXPECT_EQ(m.positions[7], Vec3(2.5, 0.5, 0));
  // quad -> 2, triangle -> 1, concave pentagon -> 3 (ear clipping: the fan from vertex 4
  // would leave the polygon).
  ASSERT_EQ(m.triangles.size(), 6u);
  EXPECT_EQ(m.triangles[2], glm::ivec3(1, 4, 2));
  double pentagon_area = 0.0;
  for (int t = 3; t < 6; ++t) {
    const glm::ivec3 tri = m.triangles[t];
    const Vec3 n = glm::cross(m.positions[tri.y] - m.positions[tri.x],
                              m.positions[tri.z] - m.positions[tri.x]);
    EXPECT_GT(n.z, 0.0) << "triangle " << t << " keeps the counter-clockwise front";
    pentagon_area += 0.5 * n.z;
  }
  EXPECT_DOUBLE_EQ(pentagon_area, 1.25);  // the shoelace formula on the five vertices
}

TEST(ImportPly, AsciiNumbersAreTheNearestFloats) {
  TempDir dir;
  const std::string path = dir.write("t.ply", R"(ply
format ascii 1.0
element vertex 3
property float x
property float y
property float z
element face 1
property list uchar int vertex_indices
end_header
0.1 0.3 0.7
1e-3 -2.5e4 3.14159
0 1 0
3 0 1 2
)");
  const PlyMesh ply = read_ply(path);
  EXPECT_EQ(ply.mesh.positions[0], Vec3(0.1f, 0.3f, 0.7f));
  EXPECT_EQ(ply.mesh.positions[1], Vec3(1e-3f, -2.5e4f, 3.14159f));
}

std::string error_of_ply(const std::string& path) {
  try {
    read_ply(path);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError for " << path;
  return "";
}

TEST(ImportPly, BadFilesGiveOneLineNamingTheFile) {
  EXPECT_EQ(error_of_ply(kPly + "truncated_binary.ply"),
            kPly +
                "truncated_binary.ply: truncated PLY file: it ends inside face 5 (counting "
                "from 0) of the 6 that the header declares");
  EXPECT_EQ(error_of_ply(kPly + "truncated_ascii.ply"),
            kPly +
                "truncated_ascii.ply: truncated PLY file: it ends inside vertex 2 (counting "
                "from 0) of the 3 that the header declares");
  EXPECT_EQ(error_of_ply(kPly + "not_a_ply.ply"),
            kPly + "not_a_ply.ply: not a PLY file (it does not start with the line 'ply')");
  EXPECT_EQ(error_of_ply(kPly + "bad_index.ply"),
            kPly + "bad_index.ply: PLY face 0 names vertex 7, but the file has 3 vertices");
  EXPECT_TRUE(
      contains(error_of_ply(kPly + "point_cloud.ply"), "point_cloud.ply: PLY file has no faces"));
  EXPECT_TRUE(contains(error_of_ply(kPly + "missing.ply"),
                       "missing.ply: cannot open PLY file: No such file or directory"));
  TempDir dir;
  // A count far beyond the file (whose byte size would overflow a product) is truncation too.
  EXPECT_TRUE(contains(
      error_of_ply(dir.write("big.ply",
                             "ply\nformat binary_little_endian 1.0\nelement vertex "
                             "2000000000000000000\nproperty double x\nproperty double y\n"
                             "property double z\nelement face 1\nproperty list uchar int "
                             "vertex_indices\nend_header\n0123456789")),
      "truncated PLY file: it ends inside vertex 0 (counting from 0) of the 2000000000000000000"));
  EXPECT_EQ(error_of_ply(dir.write("h.ply", "ply\nformat ascii 1.0\nelement vertex three\n")),
            (dir.path() / "h.ply").string() +
                ": PLY header line 3: expected element NAME COUNT, found 'element vertex three'");
}

// --- the `ply` shape ---------------------------------------------------------------------------

J ply_scene(const std::string& file, const std::string& transform = "") {
  J scene = base_scene();
  J shape = {{"type", "ply"}, {"file", file}, {"material", "white"}};
  if (!transform.empty()) shape["transform"] = J::parse(transform);
  scene["shapes"].push_back(shape);
  return scene;
}

const TriangleMeshShape& mesh_of(const Scene& scene, std::size_t shape) {
  return std::get<TriangleMeshShape>(scene.shapes.at(shape).geometry);
}

TEST(ImportPly, ShapeAppliesTheTransformAndMakesNormalsUnit) {
  const std::string transform = R"({"scale": 2, "rotate": [0, 0, 1, 90], "translate": [1, 2, 3]})";
  const Scene plain = load(ply_scene(kPly + "faces_ascii.ply"));
  const Scene moved = load(ply_scene(kPly + "faces_ascii.ply", transform));
  EXPECT_EQ(moved.shapes[1].type, "ply");
  EXPECT_EQ(moved.shapes[1].pointer, "/shapes/1");
  const TriangleMeshShape& a = mesh_of(plain, 1);
  const TriangleMeshShape& b = mesh_of(moved, 1);
  EXPECT_EQ(a.normals[0], Vec3(0, 0, 1));
  const Transform t = make_transform(compose_srt(Vec3(2.0), Vec3(0, 0, 1), 90.0, Vec3(1, 2, 3)));
  ASSERT_EQ(a.positions.size(), b.positions.size());
  for (std::size_t i = 0; i < a.positions.size(); ++i) {
    EXPECT_EQ(b.positions[i], t.point(a.positions[i]));
    EXPECT_NEAR(glm::length(b.normals[i] - Vec3(0, 0, 1)), 0.0, 1e-15);
  }
  // (0, 0, 0) -> (1, 2, 3); (1, 0, 0) -> scaled to 2, turned onto +y: (1, 4, 3).
  EXPECT_NEAR(glm::length(b.positions[1] - Vec3(1, 4, 3)), 0.0, 1e-14);
  EXPECT_EQ(b.triangles, a.triangles);
  EXPECT_EQ(b.material, 0);
}

TEST(ImportPly, InMemoryMeshTableIsLookedUpByAbsolutePath) {
  MeshTable meshes;
  TriangleMeshShape mesh;
  mesh.positions = {{0, 0, 0}, {4, 0, 0}, {0, 4, 0}};
  mesh.triangles = {{0, 1, 2}};
  mesh.face_materials = {5};  // an importer's leftovers: the shape's material wins
  const std::string path = "/nowhere/generated/mesh_0.ply";
  meshes[path] = mesh;
  const J document = ply_scene(path, R"({"translate": [0, 0, 1]})");
  const Scene scene = load_scene_document(document, "/nowhere/scene.json", &meshes);
  const TriangleMeshShape& got = mesh_of(scene, 1);
  EXPECT_EQ(got.positions[1], Vec3(4, 0, 1));
  EXPECT_TRUE(got.face_materials.empty());
  // A relative name resolves against the scene's folder before the look-up.
  const Scene relative =
      load_scene_document(ply_scene("generated/mesh_0.ply"), "/nowhere/scene.json", &meshes);
  EXPECT_EQ(mesh_of(relative, 1).positions[2], Vec3(0, 4, 0));
  // Not in the table and not on disk: the file error.
  EXPECT_TRUE(contains(error_of(ply_scene("/nowhere/other.ply")),
                       "scene.json: /shapes/1/file: PLY file not found: /nowhere/other.ply"));
}

TEST(ImportPly, ShapeErrorsNameTheFileAndTheJsonPointer) {
  EXPECT_EQ(error_of(ply_scene(kPly + "truncated_binary.ply")),
            "scene.json: /shapes/1/file: " + kPly +
                "truncated_binary.ply: truncated PLY file: it ends inside face 5 (counting "
                "from 0) of the 6 that the header declares");
  EXPECT_EQ(error_of(ply_scene(kPly + "not_a_ply.ply")),
            "scene.json: /shapes/1/file: " + kPly +
                "not_a_ply.ply: not a PLY file (it does not start with the line 'ply')");
  J no_material = ply_scene(kPly + "cube.ply");
  no_material["shapes"][1].erase("material");
  EXPECT_TRUE(contains(error_of(no_material), "/shapes/1: missing required key 'material'"));
  J typo = ply_scene(kPly + "cube.ply");
  typo["shapes"][1]["fiel"] = "x";
  EXPECT_TRUE(contains(error_of(typo), "/shapes/1/fiel: unknown key; did you mean 'file'?"));
}

TEST(ImportPly, ZeroNormalsAreDroppedWithAWarning) {
  TempDir dir;
  TriangleMeshShape mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.normals = {{0, 0, 1}, {0, 0, 0}, {0, 0, 1}};
  mesh.triangles = {{0, 1, 2}};
  const std::string path = (dir.path() / "z.ply").string();
  write_ply(path, mesh);
  Scene scene;
  const std::string warnings = warnings_of(ply_scene(path), &scene);
  EXPECT_TRUE(
      contains(warnings, "some vertex normals are zero or missing; the mesh is flat-shaded"));
  EXPECT_TRUE(mesh_of(scene, 1).normals.empty());
}

}  // namespace
}  // namespace candela::test

namespace candela::test {
namespace {

// `candela convert`'s contract: an importer's in-memory mesh (float values) and the PLY file
// written from it give the same shape, value for value.
TEST(ImportPly, InMemoryMeshAndItsWrittenFileGiveTheSameShape) {
  TempDir dir;
  TriangleMeshShape mesh = random_float_mesh(true, true, 60, 80);
  const std::string path = (dir.path() / "converted.ply").string();
  write_ply(path, mesh);
  MeshTable meshes;
  meshes[path] = mesh;
  const J document = ply_scene(path, R"({"rotate": [1, 2, 3, 40], "translate": [0.5, 0, 0]})");
  const Scene from_memory = load_scene_document(document, "/nowhere/scene.json", &meshes);
  const Scene from_disk = load_scene_document(document, "/nowhere/scene.json", nullptr);
  const TriangleMeshShape& a = mesh_of(from_memory, 1);
  const TriangleMeshShape& b = mesh_of(from_disk, 1);
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(a.normals, b.normals);
  EXPECT_EQ(a.uvs, b.uvs);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_GT(a.triangles.size(), 70u);  // the random mesh's few zero-area triangles are dropped
}

}  // namespace
}  // namespace candela::test
