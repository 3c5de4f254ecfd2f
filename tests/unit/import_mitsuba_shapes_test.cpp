// The Mitsuba 3 importer's shapes: the built-in shapes as Mitsuba builds them, obj/ply files,
// and .serialized meshes written here with zlib (versions 3, 4 and 5, float and double).
#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <cstdint>
#include <cstring>

#include "candela/core/math.h"
#include "candela/scene/scene_json.h"
#include "import_mitsuba_test_util.h"

namespace candela::test {
namespace {

Vec3 vec(const Json& a) {
  return Vec3(a[0].get<double>(), a[1].get<double>(), a[2].get<double>());
}

// (v1 - v0) x (v2 - v0) of each triangle of a "mesh" shape: twice its area along its front.
std::vector<Vec3> face_normals(const Json& mesh) {
  std::vector<Vec3> n;
  for (const Json& t : mesh["indices"]) {
    const Vec3 a = vec(mesh["positions"][t[0].get<int>()]),
               b = vec(mesh["positions"][t[1].get<int>()]),
               c = vec(mesh["positions"][t[2].get<int>()]);
    n.push_back(glm::cross(b - a, c - a));
  }
  return n;
}

TEST(ImportMitsubaShapes, RectangleIsTheUnitSquareFacingPlusZ) {
  const ImportedScene s = import_body(R"(<shape type="rectangle"/><shape type="rectangle">
    <boolean name="flip_normals" value="true"/></shape>)");
  const Json& r = s.document["shapes"][0];
  EXPECT_EQ(r["type"], "mesh");
  EXPECT_EQ(r["positions"], Json::parse("[[-1, -1, 0], [1, -1, 0], [-1, 1, 0], [1, 1, 0]]"));
  // rectangle.cpp: uv = (x, y) / 2 + 1/2; candela's t = 1 - v (v = 0 is the top row in Mitsuba).
  EXPECT_EQ(r["uvs"], Json::parse("[[0, 1], [1, 1], [0, 0], [1, 0]]"));
  EXPECT_FALSE(r.contains("transform"));
  for (const Vec3& n : face_normals(r)) EXPECT_EQ(glm::normalize(n), Vec3(0, 0, 1));
  for (const Vec3& n : face_normals(s.document["shapes"][1]))
    EXPECT_EQ(glm::normalize(n), Vec3(0, 0, -1));
}

TEST(ImportMitsubaShapes, CubeHasOutwardFaces) {
  const ImportedScene s = import_body(
      R"(<shape type="cube"/><shape type="cube"><boolean name="flip_normals" value="true"/></shape>)");
  const Json& cube = s.document["shapes"][0];
  ASSERT_EQ(cube["positions"].size(), 24u);
  ASSERT_EQ(cube["indices"].size(), 12u);
  double area = 0;
  const std::vector<Vec3> normals = face_normals(cube);
  for (std::size_t i = 0; i < normals.size(); ++i) {
    const Json& t = cube["indices"][i];
    const Vec3 centroid =
        (vec(cube["positions"][t[0].get<int>()]) + vec(cube["positions"][t[1].get<int>()]) +
         vec(cube["positions"][t[2].get<int>()])) /
        3.0;
    // The face normal is the axis of the side the triangle lies on, pointing away from the centre.
    const Vec3 n = glm::normalize(normals[i]);
    EXPECT_DOUBLE_EQ(glm::dot(n, centroid), 1.0) << i;  // the side's plane is at distance 1
    EXPECT_NEAR(std::abs(glm::dot(n, Vec3(1, 1, 1))), 1.0, 1e-12) << "axis-aligned " << i;
    area += glm::length(normals[i]) / 2;
  }
  EXPECT_DOUBLE_EQ(area, 24.0);  // six sides of 2 x 2
  for (std::size_t i = 0; i < 12; ++i) {
    const Json& t = s.document["shapes"][1]["indices"][i];
    const Vec3 centroid =
        (vec(cube["positions"][t[0].get<int>()]) + vec(cube["positions"][t[1].get<int>()]) +
         vec(cube["positions"][t[2].get<int>()])) /
        3.0;
    EXPECT_LT(glm::dot(face_normals(s.document["shapes"][1])[i], centroid), 0.0) << "flipped " << i;
  }
}

TEST(ImportMitsubaShapes, DiskKeepsItsArea) {
  const ImportedScene s = import_body(R"(<shape type="disk"/>)");
  double area = 0;
  for (const Vec3& n : face_normals(s.document["shapes"][0])) {
    EXPECT_GT(n.z, 0.0);
    area += glm::length(n) / 2;
  }
  EXPECT_NEAR(area, kPi, 1e-6);  // within float rounding of the vertices
  ASSERT_EQ(s.notes.size(), 1u);
  EXPECT_TRUE(has_text(s.notes[0], "disk: triangulated into 64 triangles of the same total area"));
}

// sphere.cpp: to_world * translate(center) * scale(radius).
TEST(ImportMitsubaShapes, SphereCentreAndRadiusFollowToWorld) {
  const ImportedScene s =
      import_body(R"(<shape type="sphere"><point name="center" x="1" y="0" z="0"/>
    <float name="radius" value="0.5"/><transform name="to_world"><scale value="2"/><translate y="3"/></transform></shape>)");
  const Json& sphere = s.document["shapes"][0];
  EXPECT_EQ(sphere["center"], Json::parse("[2.0, 3.0, 0.0]"));
  EXPECT_EQ(sphere["radius"], 1.0);
  EXPECT_FALSE(sphere.contains("transform"));
}

TEST(ImportMitsubaShapes, ObjAndPlyFilesKeepTheirFileWithAMaterialAndTransform) {
  write_file("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const std::string path = scene_file(R"(
    <shape type="obj"><string name="filename" value="tri.obj"/><transform name="to_world"><translate z="-3"/></transform>
      <bsdf type="diffuse" id="white"><rgb name="reflectance" value="0.7"/></bsdf></shape>
    <shape type="ply"><string name="filename" value="tri.obj"/></shape>)");
  const ImportedScene s = import_mitsuba(path);
  const Json& obj = s.document["shapes"][0];
  EXPECT_EQ(obj["type"], "obj");
  EXPECT_EQ(obj["file"], (mitsuba_temp_dir() / "tri.obj").string());
  EXPECT_EQ(obj["material"], "white");
  EXPECT_EQ(obj["transform"]["matrix"],
            Json::parse("[[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, -3], [0, 0, 0, 1]]"));
  EXPECT_EQ(s.document["shapes"][1]["type"], "ply");
  EXPECT_EQ(s.document["shapes"][1]["material"], "mitsuba_default");
  // The obj shape loads through candela's own loader, transformed.
  Json only_obj = s.document;
  only_obj["shapes"].erase(1);
  const Scene scene = load_scene_document(only_obj, path, &s.meshes);
  const auto& mesh = std::get<TriangleMeshShape>(scene.shapes.at(0).geometry);
  EXPECT_EQ(mesh.positions.at(1), Vec3(1, 0, -3));
}

// ---------------------------------------------------------------------------------------------
// .serialized files, laid out as src/shapes/serialized.cpp reads them.
std::string zlib(const std::string& raw) {
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  std::string out(size, '\0');
  EXPECT_EQ(
      compress2(reinterpret_cast<Bytef*>(out.data()), &size,
                reinterpret_cast<const Bytef*>(raw.data()), static_cast<uLong>(raw.size()), 9),
      Z_OK);
  out.resize(size);
  return out;
}

template <class T>
void put(std::string& s, T v) {
  s.append(reinterpret_cast<const char*>(&v), sizeof(T));
}

struct TestMesh {
  std::vector<double> positions, normals, uvs;  // 3V, 3V (or empty), 2V (or empty)
  std::vector<std::uint32_t> faces;             // 3F
};

// One mesh's stream in version 3 or 4, in floats or doubles.
std::string legacy_stream(const TestMesh& m, int version, bool doubles) {
  std::string s;
  put<std::uint32_t>(
      s, (m.normals.empty() ? 0 : 0x1) | (m.uvs.empty() ? 0 : 0x2) | (doubles ? 0x2000 : 0x1000));
  if (version == 4) s += std::string("mesh") + '\0';
  put<std::uint64_t>(s, m.positions.size() / 3);
  put<std::uint64_t>(s, m.faces.size() / 3);
  for (const auto* a : {&m.positions, &m.normals, &m.uvs})
    for (double v : *a) doubles ? put<double>(s, v) : put<float>(s, static_cast<float>(v));
  for (std::uint32_t f : m.faces) put(s, f);
  return s;
}

std::string serialized_file(const std::vector<TestMesh>& meshes, int version, bool doubles) {
  std::string file;
  std::vector<std::uint64_t> offsets;
  for (const TestMesh& m : meshes) {
    offsets.push_back(file.size());
    put<std::uint16_t>(file, 0x041C);
    put<std::uint16_t>(file, static_cast<std::uint16_t>(version));
    file += zlib(legacy_stream(m, version, doubles));
  }
  for (std::uint64_t o : offsets)
    version == 3 ? put<std::uint32_t>(file, static_cast<std::uint32_t>(o)) : put(file, o);
  put<std::uint32_t>(file, static_cast<std::uint32_t>(meshes.size()));
  return file;
}

const TestMesh kTriangle = {
    {0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 0, 1, 0, 0, 1, 0, 0, 1}, {0, 0, 1, 0, 0, 1}, {0, 1, 2}};
// A quad whose coordinates are not floats (0.1): the importer rounds them to float.
const TestMesh kQuad = {{0, 0, 0, 0.1, 0, 0, 0.1, 0.1, 0, 0, 0.1, 0},
                        {},
                        {0, 0, 1, 0, 1, 0.25, 0, 1},
                        {0, 1, 2, 0, 2, 3}};

TEST(ImportMitsubaShapes, SerializedVersion4FloatWithTwoMeshes) {
  write_file("two.serialized", serialized_file({kTriangle, kQuad}, 4, false));
  const ImportedScene s = import_body(R"(
    <shape type="serialized"><string name="filename" value="two.serialized"/>
      <transform name="to_world"><translate x="2"/></transform></shape>
    <shape type="serialized"><string name="filename" value="two.serialized"/><integer name="shape_index" value="1"/>
      <boolean name="flip_normals" value="true"/></shape>)");
  const std::string key0 = (mitsuba_temp_dir() / "two_0.ply").string(),
                    key1 = (mitsuba_temp_dir() / "two_1_flipped.ply").string();
  EXPECT_EQ(s.document["shapes"][0],
            Json({{"type", "ply"},
                  {"file", key0},
                  {"material", "mitsuba_default"},
                  {"transform",
                   {{"matrix", Json::parse("[[1,0,0,2],[0,1,0,0],[0,0,1,0],[0,0,0,1]]")}}}}));
  EXPECT_EQ(s.document["shapes"][1]["file"], key1);
  const TriangleMeshShape& tri = s.meshes.at(key0);
  EXPECT_EQ(tri.positions,
            (std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}));  // local coordinates
  EXPECT_EQ(tri.normals.size(), 3u);
  EXPECT_EQ(tri.uvs, (std::vector<Vec2>{{0, 1}, {1, 1}, {0, 0}}));  // t = 1 - v
  EXPECT_EQ(tri.triangles, (std::vector<glm::ivec3>{{0, 1, 2}}));
  const TriangleMeshShape& quad = s.meshes.at(key1);
  EXPECT_EQ(quad.positions[1].x, static_cast<double>(0.1f));  // rounded to float
  EXPECT_EQ(quad.uvs[2], Vec2(1, 1 - static_cast<double>(0.25f)));
  EXPECT_EQ(quad.triangles, (std::vector<glm::ivec3>{{2, 1, 0}, {3, 2, 0}}));  // flip_normals
  EXPECT_TRUE(quad.normals.empty());
}

TEST(ImportMitsubaShapes, SerializedVersion3Double) {
  write_file("old.serialized", serialized_file({kQuad, kTriangle}, 3, true));
  const ImportedScene s =
      import_body(R"(<shape type="serialized"><string name="filename" value="old.serialized"/>
    <integer name="shape_index" value="1"/></shape>)");
  const TriangleMeshShape& tri = s.meshes.at((mitsuba_temp_dir() / "old_1.ply").string());
  EXPECT_EQ(tri.positions, (std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}));
  const std::string path =
      scene_file(R"(<shape type="serialized"><string name="filename" value="old.serialized"/>
    <integer name="shape_index" value="2"/></shape>)");
  EXPECT_TRUE(has_text(import_error(path),
                       "old.serialized: shape_index 2 is out of range: the file holds 2 meshes"));
}

TEST(ImportMitsubaShapes, SerializedVersion5) {
  std::string s;  // serialized.cpp load_v5: flags, name, V, F, P, N, 8V floats, 4F uint32
  put<std::uint32_t>(s, 0x1000 | 0x4);
  put<std::uint32_t>(s, 3);
  s += "tri";
  for (std::uint64_t n : {3, 1, 0, 0}) put<std::uint64_t>(s, n);
  const float records[3][8] = {
      {0, 0, 0, 0, 0, 0, 0, 0}, {2, 0, 0, 0, 0, 0, 1, 0}, {0, 2, 0, 0, 0, 0, 0, 0.5f}};
  for (const auto& r : records)
    for (float v : r) put(s, v);
  for (std::uint32_t v : {0u, 1u, 2u, 7u}) put(s, v);
  std::string file;
  put<std::uint16_t>(file, 0x041C);
  put<std::uint16_t>(file, 5);
  file += zlib(s);
  write_file("v5.serialized", file);
  const ImportedScene imported = import_body(
      R"(<shape type="serialized"><string name="filename" value="v5.serialized"/></shape>)");
  const TriangleMeshShape& m = imported.meshes.at((mitsuba_temp_dir() / "v5_0.ply").string());
  EXPECT_EQ(m.positions, (std::vector<Vec3>{{0, 0, 0}, {2, 0, 0}, {0, 2, 0}}));
  EXPECT_EQ(m.uvs, (std::vector<Vec2>{{0, 1}, {1, 1}, {0, 0.5}}));
  EXPECT_TRUE(m.normals.empty());
}

TEST(ImportMitsubaShapes, CorruptSerializedFile) {
  std::string file = serialized_file({kTriangle}, 4, false);
  file[4] = static_cast<char>(file[4] ^ 0x55);  // the zlib header
  write_file("bad.serialized", file);
  const std::string path = scene_file(
      R"(<shape type="serialized"><string name="filename" value="bad.serialized"/></shape>)");
  EXPECT_TRUE(has_text(import_error(path), "bad.serialized: corrupt compressed mesh data"));
  write_file("text.serialized", "hello, world");
  const std::string text = scene_file(
      R"(<shape type="serialized"><string name="filename" value="text.serialized"/></shape>)");
  EXPECT_TRUE(has_text(import_error(text),
                       "text.serialized: not a Mitsuba .serialized file (bad format identifier)"));
}

}  // namespace
}  // namespace candela::test
