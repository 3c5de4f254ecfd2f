// The Mitsuba 3 importer's document: camera, render settings, transforms, $parameters and refs,
// named bsdfs, emitters, and the one-line errors of bad files.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "candela/core/math.h"
#include "import_mitsuba_test_util.h"

namespace candela::test {
namespace {

constexpr double kDeg = kPi / 180.0;

// The 1-based line of the first occurrence of `marker` in the file at `path`.
int line_of(const std::string& path, const std::string& marker) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const std::size_t at = text.find(marker);
  EXPECT_NE(at, std::string::npos) << marker;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

std::string sensor_with(const std::string& props, int width, int height) {
  return fmt::format(R"(<scene version="3.0.0"><sensor type="perspective">{}
    <film type="hdrfilm"><integer name="width" value="{}"/><integer name="height" value="{}"/></film>
    </sensor><shape type="sphere"/></scene>)",
                     props, width, height);
}

double vertical_fov(const std::string& props, int width, int height) {
  return import_mitsuba(write_file("fov.xml", sensor_with(props, width, height)))
      .document["camera"]["fov"]
      .get<double>();
}

// sensor.cpp parse_fov, then candela's vertical angle: tan(fy / 2) = tan(fx / 2) / aspect.
TEST(ImportMitsuba, FovAxesMapToTheVerticalAngle) {
  const double a = 2.0;  // 16 x 8
  EXPECT_NEAR(vertical_fov(R"(<float name="fov" value="40"/>)", 16, 8),
              2 * std::atan(std::tan(20 * kDeg) / a) / kDeg, 1e-9);
  EXPECT_NEAR(
      vertical_fov(R"(<float name="fov" value="30"/><string name="fov_axis" value="y"/>)", 16, 8),
      30.0, 1e-9);
  // The diagonal half-extent tan(25 deg) splits as (2, 1) / sqrt(5): the vertical half extent.
  EXPECT_NEAR(
      vertical_fov(R"(<float name="fov" value="50"/><string name="fov_axis" value="diagonal"/>)",
                   16, 8),
      2 * std::atan(std::tan(25 * kDeg) / std::sqrt(5.0)) / kDeg, 1e-9);
  EXPECT_NEAR(
      vertical_fov(R"(<float name="fov" value="30"/><string name="fov_axis" value="smaller"/>)", 16,
                   8),
      30.0, 1e-9);
  EXPECT_NEAR(
      vertical_fov(R"(<float name="fov" value="30"/><string name="fov_axis" value="larger"/>)", 8,
                   16),
      30.0, 1e-9);
  EXPECT_NEAR(
      vertical_fov(R"(<float name="fov" value="30"/><string name="fov_axis" value="larger"/>)", 16,
                   8),
      2 * std::atan(std::tan(15 * kDeg) / a) / kDeg, 1e-9);
  // No fov: a 50 mm lens on a 36 x 24 mm film, along the diagonal (sensor.cpp).
  const double diagonal = std::atan(std::sqrt(36.0 * 36 + 24 * 24) / 100.0);
  EXPECT_NEAR(vertical_fov("", 36, 24),
              2 * std::atan(std::tan(diagonal) * 24 / std::hypot(36, 24)) / kDeg, 1e-9);
}

TEST(ImportMitsuba, SensorFilmSamplerAndThinLens) {
  const ImportedScene s = import_mitsuba(write_file("s.xml", R"(<scene version="3.0.0">
    <sensor type="thinlens">
      <float name="fov" value="45"/><float name="aperture_radius" value="0.1"/>
      <float name="focus_distance" value="7"/><float name="near_clip" value="0.1"/>
      <transform name="to_world"><lookat origin="1, 2, 3" target="1, 2, 0" up="0, 1, 0"/></transform>
      <sampler type="stratified"><integer name="sample_count" value="9"/></sampler>
      <film type="hdrfilm"><integer name="width" value="40"/><integer name="height" value="20"/></film>
    </sensor><shape type="sphere"/></scene>)"));
  const auto& cam = s.document["camera"];
  EXPECT_EQ(cam["position"], Json::parse("[1.0, 2.0, 3.0]"));
  EXPECT_EQ(cam["look_at"], Json::parse("[1.0, 2.0, 2.0]"));
  EXPECT_EQ(cam["up"], Json::parse("[0.0, 1.0, 0.0]"));
  EXPECT_EQ(cam["resolution"], Json::parse("[40, 20]"));
  EXPECT_EQ(cam["lens_radius"], 0.1);
  EXPECT_EQ(cam["focus_distance"], 7.0);
  EXPECT_EQ(s.document["render"]["spp"], 9);
  EXPECT_TRUE(s.notes.empty()) << s.notes.front();  // near_clip: ignored without a note
}

// path.cpp: Mitsuba's max_depth 1 = emitters only, 2 = direct light; candela's 0 and 1.
TEST(ImportMitsuba, MaxDepthCountsOneLessInCandela) {
  auto depth = [](const std::string& integrator) {
    return import_body(integrator + "<shape type=\"sphere\"/>")
        .document["render"]["max_depth"]
        .get<int>();
  };
  EXPECT_EQ(depth(""), -1);  // Mitsuba's default: unbounded
  EXPECT_EQ(depth(R"(<integrator type="path"/>)"), -1);
  EXPECT_EQ(depth(R"(<integrator type="path"><integer name="max_depth" value="-1"/></integrator>)"),
            -1);
  EXPECT_EQ(depth(R"(<integrator type="path"><integer name="max_depth" value="1"/></integrator>)"),
            0);
  EXPECT_EQ(depth(R"(<integrator type="path"><integer name="max_depth" value="2"/></integrator>)"),
            1);
  EXPECT_EQ(depth(R"(<integrator type="path"><integer name="max_depth" value="8"/></integrator>)"),
            7);
  EXPECT_EQ(depth(R"(<integrator type="direct"/>)"), 1);
  const std::string path =
      scene_file(R"(<integrator type="path"><integer name="max_depth" value="0"/></integrator>)");
  EXPECT_EQ(
      import_error(path),
      fmt::format("{}:{}: /scene/integrator/integer: max_depth 0 renders nothing (no light at all)",
                  path, line_of(path, "<integrator")));
}

void expect_matrix_near(const Json& actual, const Json& expected) {
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      EXPECT_NEAR(actual[r][c].get<double>(), expected[r][c].get<double>(), 1e-15) << actual.dump();
}

// parser.cpp: each transform element is applied after the ones before it (M = T_new * M).
TEST(ImportMitsuba, TransformsComposeInMitsubasOrder) {
  const ImportedScene s = import_body(R"(<shape type="rectangle"><transform name="to_world">
      <translate x="1"/><rotate z="1" angle="90"/><scale x="2"/></transform></shape>)");
  // p -> p + (1,0,0) -> rotated 90 deg about z -> x scaled by 2: S R T, by hand (up to
  // cos 90 deg = 6e-17).
  expect_matrix_near(s.document["shapes"][0]["transform"]["matrix"],
                     Json::parse("[[0, -2, 0, 0], [1, 0, 0, 1], [0, 0, 1, 0], [0, 0, 0, 1]]"));
  const ImportedScene m = import_body(R"(<shape type="cube"><transform name="to_world">
      <matrix value="1 0 0 5  0 2 0 6  0 0 3 7  0 0 0 1"/><translate value="1, 2, 3"/></transform></shape>)");
  EXPECT_EQ(m.document["shapes"][0]["transform"]["matrix"],
            Json::parse("[[1, 0, 0, 6], [0, 2, 0, 8], [0, 0, 3, 10], [0, 0, 0, 1]]"));
  // lookat: columns left = up x dir, up, dir, origin (transform.h look_at).
  const ImportedScene l = import_body(R"(<shape type="rectangle"><transform name="to_world">
      <lookat origin="1, 2, 3" target="1, 2, 5" up="0, 1, 0"/></transform></shape>)");
  EXPECT_EQ(l.document["shapes"][0]["transform"]["matrix"],
            Json::parse("[[1, 0, 0, 1], [0, 1, 0, 2], [0, 0, 1, 3], [0, 0, 0, 1]]"));
}

TEST(ImportMitsuba, DefaultsSubstituteParametersAndRefsShareOneMaterial) {
  const ImportedScene s = import_body(R"(
    <default name="r" value="0.25"/><default name="rad" value="2"/><default name="radius" value="3"/>
    <bsdf type="diffuse" id="paint"><rgb name="reflectance" value="$r, 0.5, 1"/></bsdf>
    <shape type="sphere"><float name="radius" value="$radius"/><ref id="paint"/></shape>
    <shape type="sphere"><float name="radius" value="$rad"/><ref name="bsdf" id="paint"/></shape>)");
  EXPECT_EQ(s.document["materials"].size(), 1u);
  EXPECT_EQ(s.document["materials"]["paint"],
            Json::parse(R"({"type": "diffuse", "albedo": [0.25, 0.5, 1.0]})"));
  EXPECT_EQ(s.document["shapes"][0]["radius"], 3.0);  // $radius is not $rad followed by "ius"
  EXPECT_EQ(s.document["shapes"][1]["radius"], 2.0);
  EXPECT_EQ(s.document["shapes"][1]["material"], "paint");
  const std::string path =
      scene_file(R"(<shape type="sphere"><float name="radius" value="$size"/></shape>)");
  EXPECT_EQ(
      import_error(path),
      fmt::format(
          "{}:{}: /scene/shape/float: undefined parameter $size in value=\"$size\" (define it with "
          "<default name=\"size\" value=\"...\"/>; command-line -D is not supported)",
          path, line_of(path, "<float name=\"radius\"")));
  const std::string ref = scene_file(
      R"(<bsdf type="diffuse" id="paint"/><shape type="sphere"><ref id="pain"/></shape>)");
  EXPECT_EQ(import_error(ref),
            fmt::format("{}:{}: /scene/shape/ref: unknown id 'pain'; defined ids: paint", ref,
                        line_of(ref, "<ref id=\"pain\"")));
}

TEST(ImportMitsuba, IncludeSplicesTheOtherFile) {
  write_file(
      "part.xml",
      R"(<scene version="3.0.0"><bsdf type="diffuse" id="grey"/><shape type="sphere"><ref id="grey"/></shape></scene>)");
  const ImportedScene s =
      import_body(R"(<include filename="part.xml"/><shape type="sphere"><ref id="grey"/></shape>)");
  EXPECT_EQ(s.document["shapes"].size(), 2u);
  EXPECT_EQ(s.document["shapes"][1]["material"], "grey");
}

TEST(ImportMitsuba, IncludeNamesMayUseDefaultsAndCyclesAreRefused) {
  std::filesystem::create_directories(mitsuba_temp_dir() / "parts");
  write_file("parts/ball.xml", R"(<scene version="3.0.0"><shape type="sphere"/></scene>)");
  const ImportedScene s =
      import_body(R"(<default name="dir" value="parts"/><include filename="$dir/ball.xml"/>)");
  EXPECT_EQ(s.document["shapes"].size(), 1u);
  const std::string a =
      write_file("a.xml", R"(<scene version="3.0.0"><include filename="b.xml"/></scene>)");
  const std::string b =
      write_file("b.xml", "<scene version=\"3.0.0\">\n<include filename=\"a.xml\"/></scene>");
  EXPECT_EQ(import_error(a),
            fmt::format("{}:2: /scene/include: '{}' includes itself (an include cycle)", b, a));
  const std::string missing = scene_file(R"(<include filename="nowhere.xml"/>)");
  EXPECT_TRUE(
      has_text(import_error(missing), fmt::format("/scene/include: included file '{}' not found",
                                                  (mitsuba_temp_dir() / "nowhere.xml").string())));
}

TEST(ImportMitsuba, NamedBsdfs) {
  const ImportedScene s = import_body(R"(
    <bsdf type="conductor" id="gold"><string name="material" value="Au"/></bsdf>
    <bsdf type="roughconductor" id="copper"><string name="material" value="Cu"/>
      <float name="alpha" value="0.04"/><string name="distribution" value="ggx"/></bsdf>
    <bsdf type="conductor" id="mirror"/>
    <bsdf type="conductor" id="custom"><rgb name="eta" value="0.2, 0.9, 1.1"/><rgb name="k" value="3.9, 2.4, 2.2"/></bsdf>
    <bsdf type="dielectric" id="water"><string name="int_ior" value="water"/><string name="ext_ior" value="air"/></bsdf>
    <bsdf type="dielectric" id="glass"/>
    <bsdf type="thindielectric" id="pane"><float name="int_ior" value="1.5"/><float name="ext_ior" value="1"/></bsdf>
    <bsdf type="roughplastic" id="plastic"><rgb name="diffuse_reflectance" value="0.1, 0.2, 0.3"/>
      <float name="alpha" value="0.09"/><string name="distribution" value="ggx"/></bsdf>
    <bsdf type="twosided" id="wrapped"><bsdf type="diffuse"/></bsdf>
    <shape type="sphere"><ref id="gold"/></shape><shape type="sphere"><ref id="copper"/></shape>
    <shape type="sphere"><ref id="mirror"/></shape><shape type="sphere"><ref id="custom"/></shape>
    <shape type="sphere"><ref id="water"/></shape><shape type="sphere"><ref id="glass"/></shape>
    <shape type="sphere"><ref id="pane"/></shape><shape type="sphere"><ref id="plastic"/></shape>
    <shape type="sphere"><ref id="wrapped"/></shape>)");
  const Json& m = s.document["materials"];
  EXPECT_EQ(m["gold"], Json::parse(R"({"type": "conductor", "preset": "gold"})"));
  // candela's GGX alpha = roughness^2, so roughness = sqrt(0.04).
  EXPECT_EQ(m["copper"],
            Json::parse(R"({"type": "conductor", "preset": "copper", "roughness": 0.2})"));
  EXPECT_EQ(m["mirror"], Json::parse(R"({"type": "mirror", "reflectance": [1.0, 1.0, 1.0]})"));
  EXPECT_EQ(m["custom"]["eta"], Json::parse("[0.2, 0.9, 1.1]"));
  EXPECT_DOUBLE_EQ(m["water"]["ior"].get<double>(), 1.3330 / 1.000277);  // ior.h
  EXPECT_DOUBLE_EQ(m["glass"]["ior"].get<double>(), 1.5046 / 1.000277);  // bk7 in air
  EXPECT_DOUBLE_EQ(m["pane"]["ior"].get<double>(), 1.5);
  EXPECT_EQ(m["plastic"]["type"], "rough");
  EXPECT_DOUBLE_EQ(m["plastic"]["roughness"].get<double>(), 0.3);
  EXPECT_EQ(m["plastic"]["base"], Json::parse("[0.1, 0.2, 0.3]"));
  EXPECT_EQ(m["wrapped"]["type"], "diffuse");
  // Notes name what changes: the thin sheet, the plastic model, the one-sided bsdfs.
  std::string notes;
  for (const std::string& n : s.notes) notes += n + "\n";
  EXPECT_TRUE(has_text(notes, "thindielectric: candela has no thin sheet"));
  EXPECT_TRUE(has_text(notes, "roughplastic -> candela 'rough'"));
  EXPECT_TRUE(has_text(notes, "'gold' is one-sided in Mitsuba"));
  EXPECT_FALSE(has_text(notes, "'wrapped' is one-sided"));
  const std::string bad = scene_file(
      R"(<shape type="sphere"><bsdf type="conductor"><string name="material" value="Unobtainium"/></bsdf></shape>)");
  EXPECT_TRUE(has_text(import_error(bad),
                       "/scene/shape/bsdf/string: conductor material 'Unobtainium' has no candela "
                       "preset; known: none, Al (aluminium),"));
}

TEST(ImportMitsuba, TexturesMapToCandelasUvConvention) {
  const ImportedScene s = import_body(R"(
    <shape type="rectangle"><bsdf type="diffuse"><texture type="checkerboard" name="reflectance">
      <rgb name="color0" value="1, 0, 0"/><rgb name="color1" value="0, 0, 1"/>
      <transform name="to_uv"><scale x="4" y="2"/></transform></texture></bsdf></shape>
    <shape type="rectangle"><bsdf type="diffuse"><texture type="bitmap" name="reflectance">
      <string name="filename" value="wood.png"/></texture></bsdf></shape>)");
  // Mitsuba: color0 where frac(u') > .5 equals frac(v') > .5, with (u', v') = (4u, 2v). candela
  // stores t = 1 - v, so t' = 2 t - 1 and color0 sits where floor(2u') + floor(2t') is odd.
  EXPECT_EQ(s.document["materials"]["diffuse"]["albedo"],
            Json::parse(R"({"type": "checker", "even": [0.0, 0.0, 1.0], "odd": [1.0, 0.0, 0.0],
                            "scale": [8.0, 4.0], "offset": [0.0, -2.0]})"));
  const Json& image = s.document["materials"]["diffuse_2"]["albedo"];
  EXPECT_EQ(image["type"], "image");
  EXPECT_EQ(image["file"], (mitsuba_temp_dir() / "wood.png").string());
  EXPECT_EQ(image["offset"], Json::parse("[0.0, 0.0]"));
}

TEST(ImportMitsuba, EmittersAndTheirUnits) {
  const ImportedScene s = import_body(R"(
    <emitter type="point"><point name="position" x="1" y="2" z="3"/><rgb name="intensity" value="5, 6, 7"/></emitter>
    <emitter type="point"><transform name="to_world"><translate x="4"/></transform></emitter>
    <emitter type="spot"><transform name="to_world"><lookat origin="0, 5, 0" target="0, 0, 0" up="1, 0, 0"/></transform>
      <float name="cutoff_angle" value="30"/><float name="beam_width" value="30"/></emitter>
    <emitter type="directional"><vector name="direction" x="0" y="-1" z="0"/><rgb name="irradiance" value="2"/></emitter>
    <emitter type="constant"><rgb name="radiance" value="0.5"/></emitter>
    <shape type="sphere"><emitter type="area"><rgb name="radiance" value="3, 2, 1"/></emitter></shape>)");
  const Json& l = s.document["lights"];
  EXPECT_EQ(l[0],
            Json::parse(
                R"({"type": "point", "position": [1.0, 2.0, 3.0], "intensity": [5.0, 6.0, 7.0]})"));
  EXPECT_EQ(l[1]["position"], Json::parse("[4.0, 0.0, 0.0]"));
  EXPECT_EQ(l[2]["direction"], Json::parse("[0.0, -1.0, 0.0]"));
  EXPECT_EQ(l[2]["cutoff"], 30.0);
  EXPECT_FALSE(l[2].contains("exponent"));  // beam_width = cutoff: a sharp cone, exactly
  EXPECT_EQ(
      l[3],
      Json::parse(
          R"({"type": "directional", "direction": [0.0, -1.0, 0.0], "intensity": [2.0, 2.0, 2.0]})"));
  EXPECT_EQ(l[4], Json::parse(R"({"type": "environment", "radiance": [0.5, 0.5, 0.5]})"));
  const std::string material = s.document["shapes"][0]["material"];
  EXPECT_EQ(s.document["materials"][material]["emission"], Json::parse("[3.0, 2.0, 1.0]"));
  EXPECT_EQ(s.document["materials"][material]["albedo"], Json::parse("[0.5, 0.5, 0.5]"));
  EXPECT_FALSE(s.document["materials"][material].contains("two_sided"));  // area.cpp: front only
}

// spot.cpp's linear ramp from beam_width to cutoff_angle and candela's cos^e emit the same power:
// checked here with the closed form of the ramp's integral, not the importer's quadrature.
TEST(ImportMitsuba, SpotFalloffKeepsThePower) {
  const ImportedScene s =
      import_body(R"(<emitter type="spot"><float name="cutoff_angle" value="40"/>
    <float name="beam_width" value="10"/></emitter><shape type="sphere"/>)");
  const double e = s.document["lights"][0]["exponent"].get<double>();
  const double c = 40 * kDeg, b = 10 * kDeg;
  // ∫0^b sin + ∫b^c (c - t)/(c - b) sin t dt = 1 - cos b + (c - b - sin c + sin b) / (c - b) - ...
  // : by parts, ∫ (c - t) sin t dt = [-(c - t) cos t - sin t], so the ramp part is
  // ((c - b) cos b - sin c + sin b) / (c - b).
  const double ramp =
      1 - std::cos(b) + ((c - b) * std::cos(b) - std::sin(c) + std::sin(b)) / (c - b);
  const double cone = (1 - std::pow(std::cos(c), e + 1)) / (e + 1);
  EXPECT_NEAR(cone, ramp, 1e-9 * ramp);
  EXPECT_TRUE(has_text(s.notes.at(0), "emits the same power"));
}

TEST(ImportMitsuba, EnvmapOrientation) {
  const ImportedScene turned =
      import_body(R"(<emitter type="envmap"><string name="filename" value="sky.exr"/>
    <float name="scale" value="2"/><transform name="to_world"><rotate y="1" angle="180"/></transform></emitter>
    <shape type="sphere"/>)");
  EXPECT_EQ(turned.document["lights"][0], Json({{"type", "environment"},
                                                {"file", (mitsuba_temp_dir() / "sky.exr").string()},
                                                {"radiance", Json::parse("[2.0, 2.0, 2.0]")}}));
  EXPECT_TRUE(turned.notes.empty());  // this to_world is exactly candela's mapping
  const ImportedScene plain =
      import_body(R"(<emitter type="envmap"><string name="filename" value="sky.exr"/></emitter>
    <shape type="sphere"/>)");
  ASSERT_EQ(plain.notes.size(), 1u);
  EXPECT_TRUE(has_text(plain.notes[0], "by 180 degrees about +y"));
}

TEST(ImportMitsuba, LegacyVersionNamesAreUpgraded) {
  const ImportedScene s = import_mitsuba(write_file("old.xml", R"(<scene version="0.5.0">
    <integrator type="path"><integer name="maxDepth" value="4"/></integrator>
    <sensor type="perspective"><float name="fov" value="40"/><string name="fovAxis" value="y"/>
      <transform name="toWorld"><translate x="1"/></transform>
      <sampler type="independent"><integer name="sampleCount" value="8"/></sampler>
      <film type="hdrfilm"><integer name="width" value="8"/><integer name="height" value="8"/></film></sensor>
    <shape type="sphere"><bsdf type="dielectric"><float name="intIOR" value="1.5"/><float name="extIOR" value="1"/></bsdf></shape>
    <shape type="sphere"><bsdf type="diffuse"><rgb name="diffuseReflectance" value="0.3"/></bsdf></shape>
    </scene>)"));
  EXPECT_EQ(s.document["render"]["max_depth"], 3);
  EXPECT_EQ(s.document["render"]["spp"], 8);
  EXPECT_EQ(s.document["camera"]["fov"], 40.0);
  EXPECT_EQ(s.document["camera"]["position"], Json::parse("[1.0, 0.0, 0.0]"));
  EXPECT_EQ(s.document["materials"]["dielectric"]["ior"], 1.5);
  EXPECT_EQ(s.document["materials"]["diffuse"]["albedo"], Json::parse("[0.3, 0.3, 0.3]"));
}

// ---------------------------------------------------------------------------------------------
// Bad files: one line "file:line: /xpath: what", with the valid choices for unknown names.
TEST(ImportMitsubaErrors, XmlSyntaxErrorGivesTheLine) {
  const std::string path = write_file(
      "bad.xml", "<scene version=\"3.0.0\">\n  <shape type=\"sphere\">\n\n  </bsdf>\n</scene>\n");
  EXPECT_EQ(import_error(path), path + ":4: invalid XML: Start-end tags mismatch");
}

TEST(ImportMitsubaErrors, UnknownPluginTypes) {
  const std::string shape = scene_file(R"(<shape type="cylindre"/>)");
  EXPECT_EQ(
      import_error(shape),
      fmt::format(
          "{}:{}: /scene/shape: unknown shape type 'cylindre'; supported: obj, ply, serialized, "
          "rectangle, cube, sphere, disk",
          shape, line_of(shape, "<shape")));
  const std::string bsdf =
      scene_file(R"(<shape type="sphere"/><shape type="sphere"><bsdf type="principled"/></shape>)");
  EXPECT_EQ(
      import_error(bsdf),
      fmt::format(
          "{}:{}: /scene/shape[2]/bsdf: unknown bsdf type 'principled'; supported: diffuse, "
          "conductor, "
          "roughconductor, dielectric, roughdielectric, thindielectric, plastic, roughplastic, "
          "twosided, bumpmap, normalmap",
          bsdf, line_of(bsdf, "<bsdf")));
  const std::string tag = scene_file(R"(<shpae type="sphere"/>)");
  EXPECT_TRUE(has_text(import_error(tag),
                       "/scene/shpae: unexpected <shpae> in <scene>; expected one of: sensor, "));
  const std::string emitter = scene_file(R"(<emitter type="sunsky"/><shape type="sphere"/>)");
  EXPECT_TRUE(has_text(import_error(emitter),
                       "/scene/emitter: unknown emitter type 'sunsky'; supported: area (in a "
                       "shape), point, spot, directional, envmap, constant"));
}

TEST(ImportMitsubaErrors, MissingMeshFile) {
  const std::string path = scene_file(
      R"(<shape type="obj"><string name="filename" value="meshes/missing.obj"/></shape>)");
  EXPECT_EQ(
      import_error(path),
      fmt::format(
          "{}:{}: /scene/shape/string: mesh file 'meshes/missing.obj' not found (resolved to {})",
          path, line_of(path, "<string name=\"filename\""),
          (mitsuba_temp_dir() / "meshes/missing.obj").string()));
  const std::string ser = scene_file(
      R"(<shape type="serialized"><string name="filename" value="gone.serialized"/></shape>)");
  EXPECT_TRUE(
      has_text(import_error(ser), fmt::format("/scene/shape/string: serialized mesh '{}' not found",
                                              (mitsuba_temp_dir() / "gone.serialized").string())));
}

TEST(ImportMitsubaErrors, UnsupportedConstructs) {
  const std::string spectrum = scene_file(R"(<shape type="sphere"><bsdf type="diffuse">
    <spectrum name="reflectance" filename="paint.spd"/></bsdf></shape>)");
  EXPECT_EQ(
      import_error(spectrum),
      fmt::format(
          "{}:{}: /scene/shape/bsdf/spectrum: a <spectrum> from a file or a spectrum plugin is not "
          "supported; give <rgb> or <spectrum value=\"...\">",
          spectrum, line_of(spectrum, "<spectrum")));
  const std::string area = scene_file(R"(<emitter type="area"/><shape type="sphere"/>)");
  EXPECT_TRUE(
      has_text(import_error(area), "/scene/emitter: an area emitter must be inside a <shape>"));
  const std::string mirror =
      write_file("m.xml", R"(<scene version="3.0.0"><sensor type="perspective">
    <transform name="to_world"><scale x="-1"/></transform></sensor><shape type="sphere"/></scene>)");
  EXPECT_TRUE(has_text(import_error(mirror),
                       "/scene/sensor/transform: the sensor's to_world mirrors the image"));
  const std::string version = write_file("v.xml", "<scene><shape type=\"sphere\"/></scene>");
  EXPECT_EQ(import_error(version),
            version + ":1: /scene: missing required attribute 'version' (e.g. version=\"3.0.0\")");
}

}  // namespace
}  // namespace candela::test
