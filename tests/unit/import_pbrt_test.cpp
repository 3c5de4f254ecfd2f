// The pbrt-v4 importer's document: transforms against hand-computed matrices (and pbrt-v4's
// Rotate against candela's own glRotate), the camera's handedness and field of view, named
// materials, spectra (blackbody against the CIE chromaticity of the Planckian locus), the spot
// falloff fit, Include, instancing, and the front side of meshes (N, ReverseOrientation).
#include <gtest/gtest.h>

#include <cmath>

#include "candela/scene/importers/pbrt/context.h"
#include "candela/scene/importers/pbrt/spectra.h"
#include "candela/scene/importers/pbrt/transforms.h"
#include "candela/scene/transform.h"
#include "import_pbrt_test_util.h"

namespace candela {
namespace {

using scene_json::Json;
using test::import_error;
using test::write_pbrt;

// Row-major 4x4 of a shape's "transform": {"matrix": rows}.
void expect_matrix(const Json& transform, const double (&rows)[4][4], const char* what) {
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      EXPECT_NEAR(transform["matrix"][r][c].get<double>(), rows[r][c], 1e-12)
          << what << " row " << r << " column " << c;
}

const char* kTransformWorld = R"(
WorldBegin
AttributeBegin
  Translate 1 2 3
  Rotate 90 0 0 1
  Scale 2 2 2
  Shape "sphere" "float radius" 0.5
AttributeEnd
AttributeBegin
  ConcatTransform [ 1 0 0 0  0 1 0 0  0 0 1 0  4 5 6 1 ]
  Shape "trianglemesh" "point3 P" [0 0 0 1 0 0 0 1 0] "integer indices" [0 1 2]
AttributeEnd
AttributeBegin
  Translate 10 0 0
  CoordinateSystem "here"
AttributeEnd
TransformBegin
  CoordSysTransform "here"
  Scale 1 1 3
  Shape "trianglemesh" "point3 P" [0 0 0 1 0 0 0 1 0]
TransformEnd
Transform [ 0 1 0 0  -1 0 0 0  0 0 1 0  7 8 9 1 ]
Shape "trianglemesh" "point3 P" [0 0 0 1 0 0 0 1 0]
)";

TEST(ImportPbrtTransforms, CompositionMatchesHandComputedMatrices) {
  // "Scale -1 1 1" before LookAt flips the camera's handedness: no mirror (context.h).
  const std::string path = write_pbrt("transforms.pbrt", std::string(R"(
Scale -1 1 1
LookAt 0 0 5  0 0 0  0 1 0
Camera "perspective" "float fov" 45
)") + kTransformWorld);
  const ImportedScene s = import_pbrt(path);
  const Json& shapes = s.document["shapes"];
  ASSERT_EQ(shapes.size(), 4u);
  // T(1,2,3) Rz(90) S(2): Rz(90) takes x to y and y to -x.
  expect_matrix(shapes[0]["transform"], {{0, -2, 0, 1}, {2, 0, 0, 2}, {0, 0, 2, 3}, {0, 0, 0, 1}},
                "Translate Rotate Scale");
  EXPECT_EQ(shapes[0]["type"], "sphere");
  // ConcatTransform's 16 numbers are the matrix's columns (pbrt-v4 transposes them).
  expect_matrix(shapes[1]["transform"], {{1, 0, 0, 4}, {0, 1, 0, 5}, {0, 0, 1, 6}, {0, 0, 0, 1}},
                "ConcatTransform");
  // CoordSysTransform restores the named ctm, then Scale composes on its right.
  expect_matrix(shapes[2]["transform"], {{1, 0, 0, 10}, {0, 1, 0, 0}, {0, 0, 3, 0}, {0, 0, 0, 1}},
                "CoordSysTransform then Scale");
  expect_matrix(shapes[3]["transform"], {{0, -1, 0, 7}, {1, 0, 0, 8}, {0, 0, 1, 9}, {0, 0, 0, 1}},
                "Transform");
  const Json& cam = s.document["camera"];
  EXPECT_EQ(cam["position"], Json({0.0, 0.0, 5.0}));
  EXPECT_NEAR(cam["look_at"][2].get<double>(), 4.0, 1e-12);
  EXPECT_NEAR(cam["up"][1].get<double>(), 1.0, 1e-12);
}

TEST(ImportPbrtTransforms, ALookAtCameraMirrorsTheWorld) {
  const std::string path = write_pbrt("transforms_mirror.pbrt", std::string(R"(
LookAt 0 0 5  0 0 0  0 1 0
Camera "perspective" "float fov" 45
)") + kTransformWorld);
  const ImportedScene s = import_pbrt(path);
  // Every matrix becomes F M with F = diag(-1, 1, 1): the first row negated.
  expect_matrix(s.document["shapes"][0]["transform"],
                {{0, 2, 0, -1}, {2, 0, 0, 2}, {0, 0, 2, 3}, {0, 0, 0, 1}}, "mirrored");
  EXPECT_EQ(s.document["camera"]["position"], Json({-0.0, 0.0, 5.0}));
}

TEST(ImportPbrtTransforms, RotateIsRightHandedLikeGlRotate) {
  const Mat4 a = pbrt::rotate_matrix(30, Vec3(1, 1, 0.5));
  const Mat4 b = rotation_matrix(Vec3(1, 1, 0.5), 30);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(a[c][r], b[c][r], 1e-12);
}

TEST(ImportPbrtTransforms, LookAtIsPbrtsLeftHandedCamera) {
  // pbrt-v4 LookAt: camera +x = normalize(cross(up, dir)); looking down +z with y up that is +x.
  const Mat4 world_from_camera =
      glm::inverse(*pbrt::look_at_matrix(Vec3(0, 0, 0), Vec3(0, 0, 1), Vec3(0, 1, 0)));
  EXPECT_NEAR(world_from_camera[0][0], 1.0, 1e-12);
  EXPECT_GT(glm::determinant(Mat3(world_from_camera)), 0.0);
}

TEST(ImportPbrtCamera, FovIsForTheShorterAxis) {
  const std::string path = write_pbrt("fov.pbrt", R"(
Film "rgb" "integer xresolution" 200 "integer yresolution" 400 "string filename" "x.exr"
Camera "perspective" "float fov" 60 "float lensradius" 0.1 "float focaldistance" 3
Sampler "halton" "integer pixelsamples" 7
Integrator "volpath" "integer maxdepth" 9
WorldBegin
Shape "sphere"
)");
  const ImportedScene s = import_pbrt(path);
  const Json& cam = s.document["camera"];
  // Portrait: 60 degrees across x; vertically 2 atan(tan(30) * 400/200).
  EXPECT_NEAR(cam["fov"].get<double>(), 2 * std::atan(std::tan(kPi / 6) * 2) * 180 / kPi, 1e-9);
  EXPECT_EQ(cam["resolution"], Json({200, 400}));
  EXPECT_EQ(cam["lens_radius"], 0.1);
  EXPECT_EQ(cam["focus_distance"], 3.0);
  EXPECT_EQ(s.document["render"]["spp"], 7);
  EXPECT_EQ(s.document["render"]["max_depth"], 9);
  bool filename_noted = false;
  for (const std::string& n : s.notes) filename_noted |= n.find("x.exr") != std::string::npos;
  EXPECT_TRUE(filename_noted);
}

TEST(ImportPbrtMaterials, NamedMaterialsMapToTheNearestCandelaModel) {
  const std::string path = write_pbrt("materials.pbrt", R"(
Camera "perspective"
WorldBegin
MakeNamedMaterial "red" "string type" "diffuse" "rgb reflectance" [0.8 0.1 0.05]
MakeNamedMaterial "gold" "string type" "conductor"
    "spectrum eta" "metal-Au-eta" "spectrum k" "metal-Au-k" "float roughness" 0.0625
MakeNamedMaterial "glass" "string type" "dielectric" "spectrum eta" "glass-BK7"
MakeNamedMaterial "coat" "string type" "coateddiffuse" "rgb reflectance" [0.2 0.3 0.4]
    "float roughness" 0.01
Texture "checks" "spectrum" "checkerboard" "rgb tex1" [1 0 0] "rgb tex2" [0 0 1]
    "float uscale" 4 "float vscale" 8
MakeNamedMaterial "floor" "string type" "diffuse" "texture reflectance" "checks"
NamedMaterial "gold"
Shape "sphere"
NamedMaterial "red"
Shape "sphere" "float radius" 0.5
Material "dielectric" "float eta" 1.33
Shape "sphere" "float radius" 0.25
)");
  const ImportedScene s = import_pbrt(path);
  const Json& m = s.document["materials"];
  EXPECT_EQ(m["red"], Json({{"type", "diffuse"}, {"albedo", {0.8, 0.1, 0.05}}}));
  EXPECT_EQ(m["gold"]["preset"], "gold");
  // pbrt alpha = sqrt(0.0625) = 0.25 (remaproughness); candela alpha = roughness^2.
  EXPECT_NEAR(m["gold"]["roughness"].get<double>(), 0.5, 1e-12);
  EXPECT_NEAR(m["glass"]["ior"].get<double>(), 1.518537, 1e-6);
  EXPECT_EQ(m["coat"]["type"], "rough");
  EXPECT_NEAR(m["coat"]["roughness"].get<double>(), std::pow(0.01, 0.25), 1e-12);
  EXPECT_EQ(m["floor"]["albedo"]["type"], "checker");
  EXPECT_EQ(m["floor"]["albedo"]["scale"], Json({4.0, 8.0}));
  EXPECT_EQ(m["floor"]["albedo"]["even"], Json({1.0, 0.0, 0.0}));
  const Json& shapes = s.document["shapes"];
  EXPECT_EQ(shapes[0]["material"], "gold");
  EXPECT_EQ(shapes[1]["material"], "red");
  const std::string anon = shapes[2]["material"];
  EXPECT_EQ(m[anon]["ior"], 1.33);
  bool coat_noted = false;
  for (const std::string& n : s.notes) coat_noted |= n.find("coateddiffuse") != std::string::npos;
  EXPECT_TRUE(coat_noted);
  // The document is a valid candela scene.
  const Scene scene = test::load_imported(s, path);
  EXPECT_EQ(scene.shapes.size(), 3u);
}

TEST(ImportPbrtSpectra, BlackbodyHasThePlanckianChromaticity) {
  // CIE 15:2004 table T.1 / illuminant A (2856 K): x = 0.44757, y = 0.40745; and the RGB of a
  // blackbody has luminance 1 (pbrt-v4 normalises every light spectrum to 1 nit).
  const Color rgb = pbrt::blackbody_rgb(2856);
  // linear sRGB -> XYZ (IEC 61966-2-1).
  const Vec3 xyz(0.4124564 * rgb.r + 0.3575761 * rgb.g + 0.1804375 * rgb.b,
                 0.2126729 * rgb.r + 0.7151522 * rgb.g + 0.0721750 * rgb.b,
                 0.0193339 * rgb.r + 0.1191920 * rgb.g + 0.9503041 * rgb.b);
  const double sum = xyz.x + xyz.y + xyz.z;
  EXPECT_NEAR(xyz.x / sum, 0.44757, 0.002);
  EXPECT_NEAR(xyz.y / sum, 0.40745, 0.002);
  EXPECT_NEAR(xyz.y, 1.0, 1e-4);
  // A constant reflectance spectrum is grey.
  const Color grey = pbrt::sampled_reflectance_rgb({400, 0.3, 700, 0.3});
  EXPECT_NEAR(grey.r, 0.3, 1e-9);
  EXPECT_NEAR(grey.b, 0.3, 1e-9);
}

TEST(ImportPbrtLights, UnitsFollowPbrtV4) {
  const std::string path = write_pbrt("lights.pbrt", R"(
Camera "perspective"
WorldBegin
LightSource "point" "rgb I" [5 4 3] "float scale" 2 "point3 from" [1 2 3]
LightSource "point" "float power" 100
LightSource "spot" "point3 from" [0 5 0] "point3 to" [0 0 0] "float coneangle" 30
    "float conedeltaangle" 10 "blackbody I" 6500
LightSource "distant" "point3 from" [0 1 0] "point3 to" [0 0 0] "rgb L" [1 2 3]
LightSource "infinite" "rgb L" [0.1 0.2 0.3]
Shape "sphere"
)");
  const ImportedScene s = import_pbrt(path);
  const Json& l = s.document["lights"];
  // Default camera: det > 0, so the world is mirrored (x -> -x).
  EXPECT_EQ(l[0]["position"], Json({-1.0, 2.0, 3.0}));
  EXPECT_EQ(l[0]["intensity"], Json({10.0, 8.0, 6.0}));
  EXPECT_NEAR(l[1]["intensity"][0].get<double>(), 100 / (4 * kPi), 1e-12);
  EXPECT_EQ(l[2]["cutoff"], 30.0);
  EXPECT_EQ(l[2]["direction"], Json({0.0, -1.0, 0.0}));
  EXPECT_EQ(l[3]["type"], "directional");
  EXPECT_EQ(l[3]["direction"], Json({0.0, -1.0, 0.0}));
  EXPECT_EQ(l[4]["radiance"], Json({0.1, 0.2, 0.3}));
}

TEST(ImportPbrtLights, SpotExponentFitsTheSmoothstepFalloff) {
  // No falloff region: the cone is flat, e = 0. A wider smoothstep region needs a larger e.
  const double e10 = pbrt::closest_spot_exponent(30, 10), e30 = pbrt::closest_spot_exponent(30, 30);
  EXPECT_GT(e10, 0.0);
  EXPECT_GT(e30, e10);
  // At the optimum the error's derivative vanishes: e +- 1 % is no better.
  const auto err = [](double e) {
    double sum = 0;
    const double c0 = std::cos(kPi / 6), c1 = std::cos(kPi / 9);
    for (int i = 0; i < 4096; ++i) {
      const double mu = c0 + (1 - c0) * (i + 0.5) / 4096;
      const double t = std::clamp((mu - c0) / (c1 - c0), 0.0, 1.0);
      sum += std::pow(std::pow(mu, e) - t * t * (3 - 2 * t), 2);
    }
    return sum;
  };
  EXPECT_LE(err(e10), err(e10 * 1.01) + 1e-12);
  EXPECT_LE(err(e10), err(e10 * 0.99) + 1e-12);
}

TEST(ImportPbrtShapes, FrontSidesFollowNormalsAndReverseOrientation) {
  // A quad in z = 0 wound counter-clockwise seen from +z.
  const std::string quad =
      R"("point3 P" [0 0 0 1 0 0 1 1 0 0 1 0] "integer indices" [0 1 2 0 2 3])";
  const std::string path =
      write_pbrt("orientation.pbrt",
                 "Scale -1 1 1\nCamera \"perspective\"\n"
                 "WorldBegin\n"
                 "Shape \"trianglemesh\" " +
                     quad +
                     "\n"
                     "AttributeBegin\nReverseOrientation\nShape \"trianglemesh\" " +
                     quad +
                     "\nAttributeEnd\n"
                     "Shape \"trianglemesh\" " +
                     quad +
                     " \"normal N\" [0 0 -1 0 0 -1 0 0 -1 0 0 -1]\n"
                     "Shape \"bilinearmesh\" \"point3 P\" [0 0 0 1 0 0 0 1 0 1 1 0]\n");
  const ImportedScene s = import_pbrt(path);
  const auto front_z = [&](int shape) {
    const TriangleMeshShape& m = s.meshes.at(s.document["shapes"][shape]["file"]);
    const glm::ivec3 t = m.triangles[0];
    return glm::cross(m.positions[t.y] - m.positions[t.x], m.positions[t.z] - m.positions[t.x]).z;
  };
  EXPECT_GT(front_z(0), 0.0);  // as wound
  EXPECT_LT(front_z(1), 0.0);  // ReverseOrientation
  EXPECT_LT(front_z(2), 0.0);  // turned to the side of N (pbrt-v4 FaceForward)
  EXPECT_GT(front_z(3), 0.0);  // bilinear patch: cross(p10 - p00, p01 - p00) = +z
  EXPECT_EQ(s.meshes.at(s.document["shapes"][3]["file"]).triangles.size(), 2u);
}

TEST(ImportPbrtFiles, IncludeIsRelativeToTheScene) {
  const ImportedScene s = import_pbrt(test::pbrt_data("include_main.pbrt"));
  ASSERT_EQ(s.document["shapes"].size(), 2u);
  EXPECT_EQ(s.document["materials"]["included"]["albedo"], Json({0.25, 0.5, 0.75}));
  EXPECT_EQ(s.document["shapes"][1]["material"], "included");
}

TEST(ImportPbrtInstancing, ObjectsAndInstancesInTheDocument) {
  const std::string path = write_pbrt("instances.pbrt", R"(
Scale -1 1 1
Camera "perspective"
WorldBegin
ObjectBegin "ball"
  Translate 0 1 0
  Shape "sphere" "float radius" 0.5
ObjectEnd
AttributeBegin
  Translate 3 0 0
  ObjectInstance "ball"
AttributeEnd
ObjectInstance "ball"
)");
  const ImportedScene s = import_pbrt(path);
  ASSERT_EQ(s.document["objects"]["ball"].size(), 1u);
  expect_matrix(s.document["objects"]["ball"][0]["transform"],
                {{1, 0, 0, 0}, {0, 1, 0, 1}, {0, 0, 1, 0}, {0, 0, 0, 1}}, "object shape");
  const Json& shapes = s.document["shapes"];
  ASSERT_EQ(shapes.size(), 2u);
  EXPECT_EQ(shapes[0]["type"], "instance");
  EXPECT_EQ(shapes[0]["object"], "ball");
  expect_matrix(shapes[0]["transform"], {{1, 0, 0, 3}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}},
                "instance");
}

TEST(ImportPbrtInstancing, MirroredInstancesAreConjugated) {
  const std::string path = write_pbrt("instances_mirror.pbrt", R"(
Camera "perspective"
WorldBegin
ObjectBegin "ball"
  Translate 1 0 0
  Shape "sphere" "float radius" 0.5
ObjectEnd
Translate 3 0 0
ObjectInstance "ball"
)");
  const ImportedScene s = import_pbrt(path);
  // F T(1,0,0) for the object's shape, F T(3,0,0) F for the instance: world = F T(4,0,0).
  expect_matrix(s.document["objects"]["ball"][0]["transform"],
                {{-1, 0, 0, -1}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}, "object shape");
  expect_matrix(s.document["shapes"][0]["transform"],
                {{1, 0, 0, -3}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}, "instance");
}

TEST(ImportPbrtShapes, DiskIsTriangulatedWithANote) {
  const std::string path = write_pbrt("disk.pbrt", R"(
Camera "perspective"
WorldBegin
Shape "disk" "float radius" 2 "float height" 0.5
Shape "disk" "float radius" 2 "float innerradius" 1 "float phimax" 180
)");
  const ImportedScene s = import_pbrt(path);
  const TriangleMeshShape& full = s.meshes.at(s.document["shapes"][0]["file"]);
  EXPECT_EQ(full.triangles.size(), 64u);
  for (const Vec3& p : full.positions) EXPECT_EQ(p.z, 0.5);
  const TriangleMeshShape& half = s.meshes.at(s.document["shapes"][1]["file"]);
  EXPECT_EQ(half.triangles.size(), 64u);  // 32 segments of an annulus, 2 triangles each
  bool noted = false;
  for (const std::string& n : s.notes) noted |= n.find("64 segments") != std::string::npos;
  EXPECT_TRUE(noted);
}

TEST(ImportPbrtLights, AreaLightPowerAndBlackbody) {
  const std::string path = write_pbrt("area_power.pbrt", R"(
Camera "perspective"
WorldBegin
AttributeBegin
  AreaLightSource "diffuse" "float power" 10
  Shape "trianglemesh" "point3 P" [0 0 0 2 0 0 2 2 0 0 2 0] "integer indices" [0 1 2 0 2 3]
AttributeEnd
AttributeBegin
  AreaLightSource "diffuse" "blackbody L" 3000 "bool twosided" true "float scale" 2
  Shape "sphere"
AttributeEnd
)");
  const ImportedScene s = import_pbrt(path);
  const Json& m = s.document["materials"];
  // pbrt-v4 DiffuseAreaLight::Create: L = power / (pi * area) for a one-sided emitter.
  const std::string quad = s.document["shapes"][0]["material"];
  EXPECT_NEAR(m[quad]["emission"][1].get<double>(), 10 / (kPi * 4), 1e-12);
  EXPECT_EQ(m[quad]["two_sided"], false);
  const std::string ball = s.document["shapes"][1]["material"];
  const Color bb = pbrt::blackbody_rgb(3000) * 2.0;
  EXPECT_NEAR(m[ball]["emission"][0].get<double>(), bb.r, 1e-12);
  EXPECT_NEAR(m[ball]["emission"][2].get<double>(), bb.b, 1e-12);
  EXPECT_GT(bb.r, bb.b);  // 3000 K is reddish
  EXPECT_EQ(m[ball]["two_sided"], true);
}

TEST(ImportPbrtMaterials, ImageTextureKeepsTheUvMapping) {
  const std::string image = std::string(CANDELA_SOURCE_DIR) + "/docs/cornell_box_path.png";
  const std::string path = write_pbrt("imagemap.pbrt", R"(
Camera "perspective"
WorldBegin
Texture "wood" "spectrum" "imagemap" "string filename" ")" +
                                                           image + R"("
    "float uscale" 2 "float vscale" 3 "float udelta" 0.5
Material "diffuse" "texture reflectance" "wood"
Shape "sphere"
)");
  const ImportedScene s = import_pbrt(path);
  const Json& albedo = s.document["materials"].begin().value()["albedo"];
  EXPECT_EQ(
      albedo,
      Json({{"type", "image"}, {"file", image}, {"scale", {2.0, 3.0}}, {"offset", {0.5, 0.0}}}));
}

}  // namespace
}  // namespace candela
