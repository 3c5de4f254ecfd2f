// Scene loader: "shapes" (sphere, quad, polygon, mesh, obj), their materials and transforms, and
// the OBJ/MTL importer.
#include <cmath>

#include "candela/scene/importers/obj_importer.h"
#include "scene_test_util.h"

namespace candela::test {
namespace {

J with_shape(const std::string& json) {
  return with("/shapes/0", json);
}
const TriangleMeshShape& mesh0(const Scene& s) {
  return std::get<TriangleMeshShape>(s.shapes.at(0).geometry);
}
Vec3 face_normal(const TriangleMeshShape& m, int t) {
  const glm::ivec3 i = m.triangles[t];
  return glm::cross(m.positions[i.y] - m.positions[i.x], m.positions[i.z] - m.positions[i.x]);
}

TEST(SceneJsonShapes, TypeAndKeys) {
  EXPECT_EQ(error_of(with_shape(R"({"type": "sphre", "material": "white"})")),
            "scene.json: /shapes/0/type: unknown shape type 'sphre'; did you mean 'sphere'? valid "
            "shape types: sphere, quad, polygon, mesh, obj, ply, gltf, instance");
  EXPECT_EQ(error_of(with_shape(
                R"({"type": "sphere", "radius": 1, "vertices": [], "material": "white"})")),
            "scene.json: /shapes/0/vertices: unknown key; valid keys: type, center, radius, "
            "material, transform, interior, exterior");
  EXPECT_EQ(error_of(with("/shapes", "{}")),
            "scene.json: /shapes: expected an array of shapes, found {}");
}

TEST(SceneJsonShapes, Material) {
  EXPECT_EQ(error_of(with("/shapes/0/material", "\"whte\"")),
            "scene.json: /shapes/0/material: unknown material 'whte'; did you mean 'white'? "
            "defined materials: white");
  EXPECT_EQ(error_of(without("/shapes/0/material")),
            "scene.json: /shapes/0: missing required key 'material'");
  EXPECT_EQ(error_of(without("/materials", with("/shapes/0/material", "\"x\""))),
            "scene.json: /shapes/0/material: unknown material 'x'; the scene defines no "
            "\"materials\"");
}

TEST(SceneJsonShapes, Sphere) {
  EXPECT_EQ(error_of(with("/shapes/0/radius", "0")),
            "scene.json: /shapes/0/radius: expected a number > 0, found 0");
  const Scene s = load(with("/shapes/0/transform", R"({"scale": 2, "rotate": [1, 0, 0, 40],
    "translate": [1, 2, 3]})",
                            with("/shapes/0/center", "[0, 0, 1]")));
  const auto& sphere = std::get<SphereShape>(s.shapes.at(0).geometry);
  EXPECT_NEAR(sphere.radius, 2.0, 1e-12);
  // Center (0, 0, 1) scaled to (0, 0, 2), rotated 40 degrees about +x: (0, -2 sin 40, 2 cos 40).
  const double a = radians(40.0);
  EXPECT_NEAR(glm::length(sphere.center - Vec3(1, 2 - 2 * std::sin(a), 3 + 2 * std::cos(a))), 0.0,
              1e-12);
  EXPECT_EQ(error_of(with("/shapes/0/transform", R"({"scale": [1, 2, 1]})")),
            "scene.json: /shapes/0/transform: expected a similarity (uniform scale, rotation, "
            "translation) for a sphere, found {\"scale\":[1,2,1]}");
  const Scene m = load(with("/shapes/0/transform", R"({"matrix": [[0, -3, 0, 0], [3, 0, 0, 0],
    [0, 0, 3, 0], [0, 0, 0, 1]]})"));
  EXPECT_NEAR(std::get<SphereShape>(m.shapes.at(0).geometry).radius, 3.0, 1e-12);
}

TEST(SceneJsonShapes, QuadIsTwoTriangles) {
  const Scene s =
      load(with_shape(R"({"type": "quad", "vertices": [[0,0,0], [2,0,0], [2,1,0], [0,1,0]],
    "material": "white"})"));
  const auto& m = mesh0(s);
  ASSERT_EQ(m.triangles.size(), 2u);
  EXPECT_EQ(m.triangles[0], glm::ivec3(0, 1, 2));
  EXPECT_EQ(m.triangles[1], glm::ivec3(0, 2, 3));
  EXPECT_TRUE(m.normals.empty());
  EXPECT_EQ(s.shapes[0].type, "quad");
}

TEST(SceneJsonShapes, QuadErrors) {
  const auto quad = [](const std::string& v) {
    return with_shape(R"({"type": "quad", "material": "white", "vertices": )" + v + "}");
  };
  EXPECT_EQ(error_of(quad("[[0,0,0], [1,0,0], [1,1,0]]")),
            "scene.json: /shapes/0/vertices: expected an array of 4 points, found an array of 3");
  // Not planar: triangulated with a warning (issue 14; tests/unit/native_polygon_test.cpp).
  EXPECT_TRUE(contains(warnings_of(quad("[[0,0,0], [1,0,0], [1,1,0], [0,1,0.5]]")),
                       "scene.json: /shapes/0: quad is not planar (max distance from its best-fit "
                       "plane 0.118 = 7.86 % of its size); triangulated"));
  // A dart, reflex at vertex 3: the diagonal 0-2 lies outside it.
  EXPECT_TRUE(contains(error_of(quad("[[0,0,0], [2,1,0], [0,2,0], [0.5,1,0]]")),
                       "scene.json: /shapes/0/vertices: the quad is not convex or crosses itself"));
  // The same dart starting at its reflex vertex: both halves are inside, area 1.5.
  const Scene dart = load(quad("[[0.5,1,0], [0,0,0], [2,1,0], [0,2,0]]"));
  EXPECT_NEAR(
      (glm::length(face_normal(mesh0(dart), 0)) + glm::length(face_normal(mesh0(dart), 1))) / 2,
      1.5, 1e-12);
  EXPECT_TRUE(
      contains(error_of(quad("[[0,0,0], [1,0,0], [2,0,0], [0,1,0]]")),
               "scene.json: /shapes/0/vertices: the quad's triangle (0, 1, 2) has zero area"));
  EXPECT_EQ(
      error_of(quad("[[0,0,0], [1,0,0], [1,1,0], [0,1]]")),
      "scene.json: /shapes/0/vertices/3: expected an array of 3 numbers, found an array of 2");
}

TEST(SceneJsonShapes, Polygon) {
  const auto polygon = [](const std::string& v) {
    return with_shape(R"({"type": "polygon", "material": "white", "vertices": )" + v + "}");
  };
  // An L of area 3, counter-clockwise seen from +z.
  const Scene s = load(polygon("[[0,0,0], [2,0,0], [2,1,0], [1,1,0], [1,2,0], [0,2,0]]"));
  const auto& m = mesh0(s);
  ASSERT_EQ(m.triangles.size(), 4u);
  double area = 0.0;
  for (int t = 0; t < 4; ++t) {
    EXPECT_GT(face_normal(m, t).z, 0.0);
    area += glm::length(face_normal(m, t)) / 2.0;
  }
  EXPECT_NEAR(area, 3.0, 1e-12);
  EXPECT_EQ(
      error_of(polygon("[[0,0,0], [1,0,0]]")),
      "scene.json: /shapes/0/vertices: expected an array of at least 3 points, found an array "
      "of 2");
  EXPECT_EQ(
      error_of(polygon("[[0,0,0], [2,2,0], [2,0,0], [0,1,0]]")),
      "scene.json: /shapes/0/vertices: the polygon is not simple: edges 0-1 and 2-3 intersect");
  EXPECT_TRUE(contains(error_of(polygon("[[0,0,0], [1,0,0], [2,0,0]]")),
                       "scene.json: /shapes/0/vertices: the polygon has zero area"));
}

TEST(SceneJsonShapes, MeshWithNormalsAndUvs) {
  const Scene s = load(with_shape(R"({"type": "mesh", "positions": [[0,0,0], [1,0,0], [0,1,0]],
    "indices": [[0, 1, 2]], "normals": [[0,0,2], [0,0,1], [0,0,1]], "uvs": [[0,0], [1,0], [0,1]],
    "material": "white"})"));
  const auto& m = mesh0(s);
  EXPECT_EQ(m.triangles.size(), 1u);
  EXPECT_EQ(m.normals[0], Vec3(0, 0, 1));  // normalised
  EXPECT_EQ(m.uvs[1], Vec2(1, 0));
}

TEST(SceneJsonShapes, MeshErrors) {
  const std::string head =
      R"({"type": "mesh", "material": "white", "positions": [[0,0,0], [1,0,0], [0,1,0]], )";
  const auto mesh = [&](const std::string& rest) { return with_shape(head + rest + "}"); };
  EXPECT_EQ(error_of(mesh(R"("indices": [[0, 1, 3]])")),
            "scene.json: /shapes/0/indices/0/2: expected an integer in [0, 2], found 3");
  EXPECT_EQ(error_of(mesh(R"("indices": [[0, 1, -1]])")),
            "scene.json: /shapes/0/indices/0/2: expected an integer in [0, 2], found -1");
  EXPECT_EQ(
      error_of(mesh(R"("indices": [[0, 1, 2, 0]])")),
      "scene.json: /shapes/0/indices/0: expected an array of 3 integers, found an array of 4");
  EXPECT_EQ(error_of(mesh(R"("indices": [0, 1, 2])")),
            "scene.json: /shapes/0/indices/0: expected an array of 3 integers, found 0");
  EXPECT_EQ(error_of(mesh(R"("indices": [[0, 1, 2]], "normals": [[0,0,1], [0,0,1]])")),
            "scene.json: /shapes/0/normals: expected an array of 3 normals (one per position), "
            "found an array of 2");
  EXPECT_EQ(error_of(mesh(R"("indices": [[0, 1, 2]], "normals": [[0,0,1], [0,0,0], [0,0,1]])")),
            "scene.json: /shapes/0/normals/1: expected a non-zero normal, found [0,0,0]");
  EXPECT_EQ(error_of(mesh(R"("indices": [[0, 1, 2]], "uvs": [[0,0]])")),
            "scene.json: /shapes/0/uvs: expected an array of 3 uvs (one per position), found an "
            "array of 1");
  EXPECT_EQ(error_of(mesh(R"("indices": [[0, 1, 2]], "uvs": [[0,0], [1,0], [0,1,0]])")),
            "scene.json: /shapes/0/uvs/2: expected an array of 2 numbers, found an array of 3");
  EXPECT_EQ(error_of(mesh(R"("indices": [[0, 0, 1]])")),
            "scene.json: /shapes/0/indices: every triangle has zero area");
  EXPECT_EQ(
      error_of(with_shape(R"({"type": "mesh", "material": "white", "indices": [[0, 1, 2]]})")),
      "scene.json: /shapes/0: missing required key 'positions'");
}

TEST(SceneJsonShapes, DegenerateMeshTrianglesAreDroppedWithOneWarning) {
  Scene s;
  const std::string log = warnings_of(with_shape(R"({"type": "mesh", "material": "white",
    "positions": [[0,0,0], [1,0,0], [0,1,0], [2,0,0]],
    "indices": [[0, 1, 2], [0, 1, 3], [1, 3, 0]]})"),
                                      &s);
  EXPECT_TRUE(contains(log, "scene.json: /shapes/0: dropped 2 of 3 triangles with zero area"));
  EXPECT_EQ(mesh0(s).triangles.size(), 1u);
}

TEST(SceneJsonShapes, TransformOfAMesh) {
  // p' = T R S p: scale [2, 1, 1], rotate 90 degrees about +z, translate (0, 0, 5).
  const Scene s = load(with_shape(R"({"type": "quad", "material": "white",
    "vertices": [[0,0,0], [1,0,0], [1,1,0], [0,1,0]],
    "transform": {"scale": [2, 1, 1], "rotate": [0, 0, 1, 90], "translate": [0, 0, 5]}})"));
  const auto& m = mesh0(s);
  EXPECT_NEAR(glm::length(m.positions[1] - Vec3(0, 2, 5)), 0.0,
              1e-12);  // (1,0,0)->(2,0,0)->(0,2,0)
  EXPECT_NEAR(glm::length(m.positions[2] - Vec3(-1, 2, 5)), 0.0, 1e-12);
}

TEST(SceneJsonShapes, MirroringTransformKeepsTheFrontSide) {
  const Scene s = load(with_shape(R"({"type": "mesh", "material": "white",
    "positions": [[0,0,0], [1,0,0], [0,1,0]], "indices": [[0, 1, 2]],
    "normals": [[0,0,1], [0,0,1], [0,0,1]], "transform": {"scale": [-1, 1, 1]}})"));
  const auto& m = mesh0(s);
  // The front (+z) is mirrored in x, so it stays +z: geometric and shading normals agree.
  EXPECT_GT(face_normal(m, 0).z, 0.0);
  EXPECT_EQ(m.normals[0], Vec3(0, 0, 1));
}

TEST(SceneJsonShapes, TransformErrors) {
  const auto transform = [](const std::string& t) { return with("/shapes/0/transform", t); };
  EXPECT_EQ(error_of(transform(R"({"rotation": [0, 1, 0, 30]})")),
            "scene.json: /shapes/0/transform/rotation: unknown key; did you mean 'rotate'? valid "
            "keys: scale, rotate, translate, matrix");
  EXPECT_EQ(error_of(transform(R"({"scale": 0})")),
            "scene.json: /shapes/0/transform/scale: expected a non-zero number or an array of 3 "
            "non-zero numbers, found 0");
  EXPECT_EQ(error_of(transform(R"({"rotate": [0, 0, 0, 30]})")),
            "scene.json: /shapes/0/transform/rotate: expected a non-zero rotation axis, found "
            "[0,0,0,30]");
  EXPECT_EQ(error_of(transform(R"({"rotate": [0, 1, 30]})")),
            "scene.json: /shapes/0/transform/rotate: expected [axis_x, axis_y, axis_z, degrees], "
            "found an array of 3");
  EXPECT_EQ(error_of(transform(R"({"matrix": [1, 0, 0]})")),
            "scene.json: /shapes/0/transform/matrix: expected a 4x4 matrix: 4 rows of 4 numbers, "
            "or 16 numbers, row-major, found an array of 3");
  EXPECT_EQ(error_of(transform(R"({"matrix": [[1,0,0,0], [0,1,0,0], [0,0,1,0], [0,0,1,1]]})")),
            "scene.json: /shapes/0/transform/matrix: expected an affine matrix, whose last row is "
            "[0, 0, 0, 1], found [0, 0, 1, 1]");
  EXPECT_TRUE(contains(error_of(transform(R"({"matrix": [1,0,0,0, 0,1,0,0, 0,0,0,0, 0,0,0,1]})")),
                       "scene.json: /shapes/0/transform/matrix: expected an invertible matrix"));
  EXPECT_EQ(error_of(transform(R"({"matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1], "scale": 2})")),
            "scene.json: /shapes/0/transform/scale: 'matrix' excludes 'scale', 'rotate' and "
            "'translate'");
}

// --- obj ---------------------------------------------------------------------------------------
TEST(SceneJsonObj, MissingFileNamesTheResolvedPath) {
  TempDir dir;
  const std::string scene = (dir.path() / "scene.json").string();
  EXPECT_EQ(
      error_of(with_shape(R"({"type": "obj", "file": "meshes/nope.obj", "material": "white"})"),
               scene),
      scene + ": /shapes/0/file: OBJ file not found: " + (dir.path() / "meshes/nope.obj").string() +
          " (\"meshes/nope.obj\" relative to the scene file's folder)");
}

// A quad face with normals and uvs, a concave hexagon, and triangles for three MTL materials.
constexpr const char* kObj = R"(mtllib thing.mtl
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 2 0 0
v 2 1 1
vn 0 0 2
vt 0 0
vt 1 0
vt 1 1
vt 0 1
usemtl red
f 1/1/1 2/2/1 3/3/1 4/4/1
usemtl glass
f 2 5 6
usemtl chrome
f 1 5 6
)";
constexpr const char* kMtl = R"(newmtl red
Ka 0.1 0.0 0.0
Kd 0.8 0.1 0.1
Ks 0.5 0.5 0.5
Ns 64
Ke 1 0.5 0
illum 2
map_Kd red.png
newmtl glass
Kd 0 0 0
Ni 1.45
illum 7
newmtl chrome
Ks 0.9 0.9 0.9
illum 3
)";

TEST(SceneJsonObj, MtlMaterialsAreMappedAndAppended) {
  TempDir dir;
  dir.write("m/thing.obj", kObj);
  dir.write("m/thing.mtl", kMtl);
  Scene s;
  const std::string log = warnings_of(with_shape(R"({"type": "obj", "file": "m/thing.obj"})"), &s,
                                      (dir.path() / "scene.json").string());
  EXPECT_TRUE(contains(log, "MTL textures are not read yet; map_Kd of red ignored"));
  ASSERT_EQ(s.materials.size(), 4u);  // white + the three MTL materials, in order of use
  EXPECT_EQ(s.materials[1].name, "thing/red");
  EXPECT_EQ(s.materials[2].name, "thing/glass");
  EXPECT_EQ(s.materials[3].name, "thing/chrome");
  const auto& red = std::get<PhongMaterial>(s.materials[1].model);
  EXPECT_NEAR(glm::length(red.ambient.value - Color(0.1, 0, 0)), 0.0, 1e-6);
  EXPECT_NEAR(glm::length(red.diffuse.value - Color(0.8, 0.1, 0.1)), 0.0, 1e-6);
  EXPECT_NEAR(glm::length(red.specular.value - Color(0.5)), 0.0, 1e-6);
  EXPECT_EQ(red.shininess, 64.0);
  EXPECT_EQ(red.reflect, Color(0.0));  // illum 2: no ray-traced reflection
  EXPECT_NEAR(glm::length(s.materials[1].emission - Color(1, 0.5, 0)), 0.0, 1e-6);
  EXPECT_NEAR(std::get<DielectricMaterial>(s.materials[2].model).ior, 1.45, 1e-6);
  EXPECT_NEAR(glm::length(std::get<PhongMaterial>(s.materials[3].model).reflect.value - Color(0.9)),
              0.0, 1e-6);

  const auto& m = mesh0(s);
  ASSERT_EQ(m.triangles.size(), 4u);  // quad -> 2, plus 2 triangles
  EXPECT_EQ(m.face_materials, (std::vector<int>{1, 1, 2, 3}));
  EXPECT_GT(face_normal(m, 0).z, 0.0);  // the quad's counter-clockwise front, +z
  EXPECT_GT(face_normal(m, 1).z, 0.0);
  EXPECT_TRUE(m.normals.empty());  // the triangles have no normals: flat shading for the mesh
  EXPECT_TRUE(contains(log, "some face vertices have no (or a zero) normal"));
}

TEST(SceneJsonObj, SceneMaterialOverridesMtl) {
  TempDir dir;
  dir.write("thing.obj", kObj);
  dir.write("thing.mtl", kMtl);
  const std::string scene = (dir.path() / "scene.json").string();
  ::testing::internal::CaptureStderr();
  const Scene s =
      load(with_shape(R"({"type": "obj", "file": "thing.obj", "material": "white"})"), scene);
  ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(s.materials.size(), 1u);
  EXPECT_TRUE(mesh0(s).face_materials.empty());
  EXPECT_EQ(mesh0(s).material, 0);
  // A material the file defines as "<stem>/<name>" replaces that MTL material; a second shape
  // of the same OBJ reuses the materials the first one added.
  J two = with("/materials/thing~1red", R"({"type": "mirror"})");
  two["shapes"] =
      J::parse(R"([{"type": "obj", "file": "thing.obj"}, {"type": "obj", "file": "thing.obj"}])");
  ::testing::internal::CaptureStderr();
  const Scene t = load(two, scene);
  ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(t.materials.size(), 4u);
  EXPECT_EQ(std::get<TriangleMeshShape>(t.shapes[1].geometry).face_materials,
            (std::vector<int>{1, 1, 2, 3}));
}

TEST(SceneJsonObj, FacesWithoutMtlNeedAMaterial) {
  EXPECT_TRUE(contains(error_of(with_shape(R"({"type": "obj", "file": ")" CANDELA_SHARED_DIR
                                           R"(/conformance/meshes/tetra.obj"})")),
                       "scene.json: /shapes/0: missing required key 'material': 4 of the 4 "
                       "triangles of "));
}

TEST(ObjImporter, NormalsUvsAndConcaveFaces) {
  TempDir dir;
  // An L-shaped hexagon face (concave at vertex 4), counter-clockwise from +z, area 3.
  const std::string path = dir.write("l.obj", R"(v 0 0 0
v 2 0 0
v 2 1 0
v 1 1 0
v 1 2 0
v 0 2 0
vn 0 0 3
vt 0.5 0.5
f 1/1/1 2/1/1 3/1/1 4/1/1 5/1/1 6/1/1
)");
  const ObjMesh obj = load_obj(path);
  ASSERT_EQ(obj.mesh.triangles.size(), 4u);
  double area = 0.0;
  for (int t = 0; t < 4; ++t) {
    EXPECT_GT(face_normal(obj.mesh, t).z, 0.0);
    area += glm::length(face_normal(obj.mesh, t)) / 2.0;
  }
  EXPECT_NEAR(area, 3.0, 1e-6);
  ASSERT_EQ(obj.mesh.normals.size(), 6u);
  EXPECT_EQ(obj.mesh.normals[0], Vec3(0, 0, 1));
  EXPECT_EQ(obj.mesh.uvs[3], Vec2(0.5, 0.5));
  EXPECT_EQ(obj.mesh.face_materials, (std::vector<int>(4, -1)));
}

TEST(ObjImporter, DegenerateFacesAreCounted) {
  TempDir dir;
  const std::string path =
      dir.write("d.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 4\n");
  const ObjMesh obj = load_obj(path);
  EXPECT_EQ(obj.mesh.triangles.size(), 1u);
  EXPECT_EQ(obj.dropped_faces, 1);
  Scene s;
  const std::string log =
      warnings_of(with_shape(R"({"type": "obj", "file": "d.obj", "material": "white"})"), &s,
                  (dir.path() / "scene.json").string());
  EXPECT_TRUE(
      contains(log, "/shapes/0: dropped 1 faces of " + path + " with zero area or not simple"));
}

}  // namespace
}  // namespace candela::test
