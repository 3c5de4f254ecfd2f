// OBJ/MTL constructs of real files (tests/data/obj/, README.md there): relative indices, groups
// and objects, smoothing groups, a missing mtllib file, Ke, map_Ke, d and Tf.
#include <cmath>

#include "candela/scene/importers/obj_importer.h"
#include "scene_test_util.h"

namespace candela::test {
namespace {

const std::string kData = CANDELA_SOURCE_DIR "/tests/data/obj/";

// Loads data file `name` as the scene's only shape (with `material`, or its MTL materials).
Scene load_obj_scene(const std::string& name, std::string* log = nullptr,
                     const std::string& material = "") {
  J shape = {{"type", "obj"}, {"file", name}};
  if (!material.empty()) shape["material"] = material;
  Scene s;
  const std::string warnings =
      warnings_of(with("/shapes/0", shape.dump()), &s, kData + "scene.json");
  if (log) *log = warnings;
  return s;
}
const TriangleMeshShape& mesh0(const Scene& s) {
  return std::get<TriangleMeshShape>(s.shapes.at(0).geometry);
}
Vec3 vertex(const TriangleMeshShape& m, int t, int c) {
  return m.positions[m.triangles[t][c]];
}
void expect_near(const Color& a, const Color& b, double eps = 1e-6) {
  EXPECT_NEAR(glm::length(a - b), 0.0, eps) << "(" << a.r << ", " << a.g << ", " << a.b << ") vs ("
                                            << b.r << ", " << b.g << ", " << b.b << ")";
}

TEST(NativeObj, RelativeIndicesEqualAbsoluteOnes) {
  const Scene rel = load_obj_scene("relative_indices.obj", nullptr, "white");
  const Scene abs = load_obj_scene("absolute_indices.obj", nullptr, "white");
  ASSERT_EQ(mesh0(rel).triangles.size(), 4u);
  EXPECT_EQ(mesh0(rel).triangles, mesh0(abs).triangles);
  EXPECT_EQ(mesh0(rel).positions, mesh0(abs).positions);
  EXPECT_EQ(vertex(mesh0(rel), 2, 0).x >= 2.0, true);  // the second quad uses vertices 5..8
}

TEST(NativeObj, GroupsAndObjectsGoIntoOneMeshWithTheirMaterials) {
  const Scene s = load_obj_scene("groups.obj");
  ASSERT_EQ(mesh0(s).triangles.size(), 3u);
  ASSERT_EQ(s.materials.size(), 3u);  // white, groups/red, groups/blue
  EXPECT_EQ(s.materials[1].name, "groups/red");
  EXPECT_EQ(s.materials[2].name, "groups/blue");
  EXPECT_EQ(mesh0(s).face_materials, (std::vector<int>{1, 2, 1}));
  EXPECT_EQ(vertex(mesh0(s), 1, 0), Vec3(2, 0, 0));
  EXPECT_EQ(vertex(mesh0(s), 2, 0), Vec3(4, 0, 0));
}

TEST(NativeObj, SmoothingGroupsGiveAveragedNormals) {
  const Scene s = load_obj_scene("smoothing.obj", nullptr, "white");
  const TriangleMeshShape& m = mesh0(s);
  ASSERT_EQ(m.triangles.size(), 4u);
  ASSERT_EQ(m.normals.size(), m.positions.size());
  // The faces' unit normals are (-1, 1, 0)/sqrt 2 and (1, 1, 0)/sqrt 2 (equal areas): the ridge
  // vertices (x = 0) get their normalised mean (0, 1, 0), the eaves their own face's normal.
  const double r = 1.0 / std::sqrt(2.0);
  EXPECT_EQ(m.positions.size(), 6u);  // shared ridge vertices: one smooth surface
  for (size_t i = 0; i < m.positions.size(); ++i) {
    const Vec3 p = m.positions[i];
    const Vec3 expected = p.x == 0.0 ? Vec3(0, 1, 0) : Vec3(p.x < 0 ? -r : r, r, 0);
    EXPECT_NEAR(glm::length(m.normals[i] - expected), 0.0, 1e-12) << i;
  }
  // "s off": flat shading, as a file without smoothing groups.
  const Scene off = load_obj_scene("smoothing_off.obj", nullptr, "white");
  EXPECT_TRUE(mesh0(off).normals.empty());
  EXPECT_EQ(mesh0(off).triangles.size(), 4u);
}

TEST(NativeObj, MissingMtlFileIsOneWarningAndTheDefaultMaterial) {
  std::string log;
  const Scene s = load_obj_scene("missing_mtl.obj", &log);
  EXPECT_TRUE(contains(log, "missing_mtl.obj: MTL file " + kData +
                                "no_such_file.mtl not found; its materials are replaced by "
                                "'missing_mtl/default'"));
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 1) << log;  // one warning, no per-usemtl one
  ASSERT_EQ(s.materials.size(), 2u);
  EXPECT_EQ(s.materials[1].name, "missing_mtl/default");
  const auto& p = std::get<PhongMaterial>(s.materials[1].model);
  EXPECT_EQ(p.diffuse.value, PhongMaterial{}.diffuse.value);
  EXPECT_EQ(mesh0(s).material, 1);
}

TEST(NativeObj, KeIsEmission) {
  const Scene s = load_obj_scene("cornell_one.obj");
  const auto light = std::find_if(s.materials.begin(), s.materials.end(),
                                  [](const Material& m) { return m.name == "cornell_one/light"; });
  ASSERT_NE(light, s.materials.end());
  EXPECT_EQ(light->emission, Color(4.0));
  EXPECT_EQ(std::get<PhongMaterial>(light->model).diffuse.value, Color(0.0));
}

TEST(NativeObj, MapKeIsItsMeanTimesKeWithAWarning) {
  std::string log;
  const Scene s = load_obj_scene("emission_map.obj", &log);
  // The 2x2 texture's texels (1,0,0), (0,1,0), (0,0,1), (1,1,1): mean 0.5; Ke 2.
  expect_near(s.materials.at(1).emission, Color(1.0));
  EXPECT_TRUE(contains(log,
                       "material 'lamp': map_Ke emission_map.pfm: candela's emission is one "
                       "colour, not a texture; using the texture's mean (0.5, 0.5, 0.5) x "
                       "Ke (2, 2, 2) = (1, 1, 1)"));
}

TEST(NativeObj, DissolveAndTransmissionFilter) {
  std::string log;
  const Scene s = load_obj_scene("dissolve.obj", &log);
  const auto material = [&](const std::string& name) -> const Material& {
    for (const Material& m : s.materials)
      if (m.name == "dissolve/" + name) return m;
    ADD_FAILURE() << name;
    return s.materials[0];
  };
  // d < 0.5: the see-through part, a dielectric of ior Ni and tint Tf.
  const auto& clear = std::get<DielectricMaterial>(material("mostly_clear").model);
  EXPECT_NEAR(clear.ior, 1.33, 1e-6);
  expect_near(clear.tint.value, Color(0.9, 0.8, 0.7));
  EXPECT_TRUE(contains(log,
                       "material 'mostly_clear': d = 0.2 (dissolve): candela has no partial "
                       "transparency; mapped to a dielectric of ior 1.33 and tint (0.9, "
                       "0.8, 0.7) (the opaque 20 % is left out)"));
  // Without Ni and Tf: ior 1 (no refraction: dissolve does not bend light) and a white tint.
  const auto& no_ni = std::get<DielectricMaterial>(material("clear_no_ni").model);
  EXPECT_EQ(no_ni.ior, 1.0);
  EXPECT_EQ(no_ni.tint.value, Color(1.0));
  // 0.5 <= d < 1: opaque, with a warning.
  const auto& veil = std::get<PhongMaterial>(material("mostly_opaque").model);
  expect_near(veil.diffuse.value, Color(0.5, 0.6, 0.7));
  EXPECT_TRUE(contains(log,
                       "material 'mostly_opaque': d = 0.8 (dissolve): candela has no partial "
                       "transparency; drawn opaque (the transparent 20 % is left out)"));
  // illum 7 with Ni: glass of ior Ni tinted by Tf, as before.
  const auto& glass = std::get<DielectricMaterial>(material("glass").model);
  EXPECT_NEAR(glass.ior, 1.5, 1e-6);
  expect_near(glass.tint.value, Color(0.5, 0.75, 1.0));
  // Tf on an opaque material (a common exporter default) changes nothing.
  EXPECT_TRUE(std::holds_alternative<PhongMaterial>(material("opaque_tf").model));
  EXPECT_FALSE(contains(log, "opaque_tf"));
}

}  // namespace
}  // namespace candela::test
