// Scene loader: the document, camera, render, ambient, and the conformance scene every_key.json.
// Each bad input asserts the parts of its one-line message: file, JSON pointer, expected, found.
#include <cmath>

#include "candela/core/error.h"
#include "candela/integrators/settings_schema.h"
#include "candela/job/registry.h"
#include "candela/job/render_job.h"
#include "candela/job/settings_check.h"
#include "candela/scene/triangulate.h"
#include "scene_test_util.h"

namespace candela::test {
namespace {

TEST(SceneJson, BaseSceneLoads) {
  const Scene s = load(base_scene());
  EXPECT_EQ(s.path, "scene.json");
  EXPECT_EQ(s.camera.width, 8);
  EXPECT_EQ(s.camera.height, 6);
  ASSERT_EQ(s.shapes.size(), 1u);
  EXPECT_EQ(s.shapes[0].type, "sphere");
  EXPECT_EQ(s.shapes[0].pointer, "/shapes/0");
  EXPECT_EQ(s.ambient, Color(0.2));  // OpenGL's LIGHT_MODEL_AMBIENT default
  EXPECT_EQ(s.render.integrator_pointer, "");
}

// --- the document ------------------------------------------------------------------------------
TEST(SceneJson, SyntaxErrorHasLineAndColumn) {
  EXPECT_TRUE(contains(error_of_text("{\n  \"camera\": {,\n}"),
                       "scene.json:2:14: invalid JSON: syntax error while parsing object key"));
  EXPECT_TRUE(contains(error_of_text(""), "scene.json:1:1: invalid JSON: "));
}

TEST(SceneJson, NumberOverflowIsRejectedWithItsPosition) {
  // nlohmann would turn 1e999 into inf; no number in a scene may be non-finite.
  EXPECT_EQ(error_of_text(R"({"camera": 1e999})"),
            "scene.json:1:12: invalid JSON: number overflow parsing '1e999'");
}

TEST(SceneJson, DuplicateKeyIsAnError) {
  const std::string text = R"({"camera": {"position": [0,0,5], "look_at": [0,0,0]},
    "materials": {"glass": {"type": "dielectric", "ior": 1.5, "ior": 1.3}}})";
  EXPECT_TRUE(contains(error_of_text(text), "scene.json: /materials/glass/ior: duplicate key"));
}

TEST(SceneJson, TopLevelMustBeAnObject) {
  EXPECT_EQ(error_of_text("[1, 2]"),
            "scene.json: expected a JSON object at the top level, found [1,2]");
}

TEST(SceneJson, UnknownTopLevelKeySuggests) {
  J s = base_scene();
  s["shape"] = J::array();
  EXPECT_EQ(error_of(s),
            "scene.json: /shape: unknown key; did you mean 'shapes'? valid keys: "
            "camera, render, ambient, fog, materials, lights, objects, shapes, media, medium");
}

TEST(SceneJson, CameraIsRequired) {
  EXPECT_EQ(error_of(without("/camera")), "scene.json: missing required key 'camera'");
}

TEST(SceneJson, EmptySceneIsAnError) {
  EXPECT_TRUE(contains(error_of(with("/shapes", "[]")), "scene.json: scene has no shapes"));
  EXPECT_TRUE(contains(error_of(without("/shapes")), "scene has no shapes"));
}

TEST(SceneJson, FileNameAsGivenStartsEveryMessage) {
  EXPECT_TRUE(contains(error_of(with("/camera/fov", "0"), "dir/my scene.json"),
                       "dir/my scene.json: /camera/fov: "));
}

TEST(SceneJson, MissingFileNamesIt) {
  try {
    load_scene("/nonexistent/dir/scene.json");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_TRUE(contains(e.what(), "/nonexistent/dir/scene.json: cannot open scene file"));
  }
}

TEST(SceneJson, LoadsFromFileAndResolvesRelativeToIt) {
  TempDir dir;
  const std::string path = dir.write("scene.json", base_scene().dump());
  EXPECT_EQ(load_scene(path).shapes.size(), 1u);
}

// --- camera ------------------------------------------------------------------------------------
TEST(SceneJsonCamera, ReadsEveryKey) {
  J s = with("/camera", R"({"type": "perspective", "position": [1, 2, 3], "look_at": [1, 2, 0],
    "up": [0, 2, 0], "fov": 30, "resolution": [640, 480], "lens_radius": 0.1,
    "focus_distance": 3})");
  const CameraDesc c = load(s).camera;
  EXPECT_EQ(c.type, CameraDesc::Type::kPerspective);
  EXPECT_EQ(c.position, Vec3(1, 2, 3));
  EXPECT_EQ(c.look_at, Vec3(1, 2, 0));
  EXPECT_EQ(c.up, Vec3(0, 2, 0));
  EXPECT_EQ(c.fov_deg, 30.0);
  EXPECT_EQ(c.width, 640);
  EXPECT_EQ(c.height, 480);
  EXPECT_EQ(c.lens_radius, 0.1);
  EXPECT_EQ(c.focus_distance, 3.0);
}

TEST(SceneJsonCamera, Orthographic) {
  J s = with("/camera", R"({"type": "orthographic", "position": [0, 0, 5], "look_at": [0, 0, 0],
    "height": 4})");
  const CameraDesc c = load(s).camera;
  EXPECT_EQ(c.type, CameraDesc::Type::kOrthographic);
  EXPECT_EQ(c.ortho_height, 4.0);
  s["/camera/fov"_json_pointer] = 40;
  EXPECT_TRUE(contains(error_of(s),
                       "scene.json: /camera/fov: unknown key; valid keys: type, "
                       "position, look_at, up, resolution, height"));
  EXPECT_EQ(error_of(with("/camera/height", "0", without("/camera/fov", s))),
            "scene.json: /camera/height: expected a number > 0, found 0");
}

TEST(SceneJsonCamera, Type) {
  EXPECT_EQ(error_of(with("/camera/type", "\"perspectiv\"")),
            "scene.json: /camera/type: unknown camera type 'perspectiv'; did you mean "
            "'perspective'? valid camera types: perspective, orthographic");
}

TEST(SceneJsonCamera, Fov) {
  EXPECT_EQ(error_of(with("/camera/fov", "180")),
            "scene.json: /camera/fov: expected a number in (0, 180), found 180");
  EXPECT_EQ(error_of(with("/camera/fov", "0")),
            "scene.json: /camera/fov: expected a number in (0, 180), found 0");
  EXPECT_EQ(error_of(with("/camera/fov", "\"wide\"")),
            "scene.json: /camera/fov: expected a number in (0, 180), found \"wide\"");
}

TEST(SceneJsonCamera, Resolution) {
  EXPECT_EQ(error_of(with("/camera/resolution", "[512]")),
            "scene.json: /camera/resolution: expected an array of 2 integers [width, height], "
            "found an array of 1");
  EXPECT_EQ(error_of(with("/camera/resolution", "[0, 5]")),
            "scene.json: /camera/resolution/0: expected an integer in [1, 65536], found 0");
  EXPECT_EQ(error_of(with("/camera/resolution", "[4, 2.5]")),
            "scene.json: /camera/resolution/1: expected an integer in [1, 65536], found 2.5");
  EXPECT_EQ(error_of(with("/camera/resolution", "[70000, 5]")),
            "scene.json: /camera/resolution/0: expected an integer in [1, 65536], found 70000");
  EXPECT_EQ(load(with("/camera/resolution", "[16.0, 9]")).camera.width, 16);
}

TEST(SceneJsonCamera, LookAtMustDifferFromPosition) {
  EXPECT_EQ(error_of(with("/camera/look_at", "[0, 0, 5]")),
            "scene.json: /camera/look_at: expected a point different from the camera's position, "
            "found [0,0,5]");
}

TEST(SceneJsonCamera, UpMustNotBeParallelToTheView) {
  EXPECT_TRUE(contains(error_of(with("/camera/up", "[0, 0, 2]")),
                       "scene.json: /camera/up: expected a non-zero up direction that is not "
                       "parallel to the view direction (look_at - position), found [0,0,2]"));
  EXPECT_TRUE(contains(error_of(with("/camera/up", "[0, 0, 0]")), "found [0,0,0]"));
  J s = with("/camera/position", "[0, 5, 0]");  // looking straight down, default up
  EXPECT_TRUE(contains(error_of(s), "scene.json: /camera: the default up [0, 1, 0] is parallel"));
}

TEST(SceneJsonCamera, ThinLens) {
  EXPECT_EQ(error_of(with("/camera/lens_radius", "-1")),
            "scene.json: /camera/lens_radius: expected a number >= 0, found -1");
  EXPECT_EQ(error_of(with("/camera/focus_distance", "0")),
            "scene.json: /camera/focus_distance: expected a number > 0, found 0");
}

TEST(SceneJsonCamera, Points) {
  EXPECT_EQ(error_of(with("/camera/position", "[0, 0]")),
            "scene.json: /camera/position: expected an array of 3 numbers, found an array of 2");
  EXPECT_EQ(error_of(with("/camera/position", "[0, \"a\", 0]")),
            "scene.json: /camera/position/1: expected a number, found \"a\"");
  EXPECT_EQ(error_of(with("/camera/position", "null")),
            "scene.json: /camera/position: expected an array of 3 numbers, found null");
  EXPECT_EQ(error_of(without("/camera/position")),
            "scene.json: /camera: missing required key 'position'");
}

TEST(SceneJsonCamera, UnknownKeySuggests) {
  EXPECT_EQ(error_of(with("/camera/lookat", "[0, 0, 0]")),
            "scene.json: /camera/lookat: unknown key; did you mean 'look_at'? valid keys: type, "
            "position, look_at, up, resolution, fov, lens_radius, focus_distance");
}

// --- render ------------------------------------------------------------------------------------
TEST(SceneJsonRender, CommonKeys) {
  const RenderSettings r = load(with("/render", R"({"integrator": "phtoon", "spp": 64,
    "time": 2.5, "max_depth": -1, "seed": 12345678901234})"))
                               .render;
  EXPECT_EQ(r.integrator, "phtoon");  // not checked here: the command line may override it
  EXPECT_EQ(r.integrator_pointer, "/render/integrator");
  EXPECT_EQ(r.spp, 64);
  EXPECT_EQ(r.time_budget_s, 2.5);
  EXPECT_EQ(r.max_depth, -1);
  EXPECT_EQ(r.seed, 12345678901234u);
  const RenderSettings d = load(base_scene()).render;
  EXPECT_FALSE(d.spp.has_value());
  EXPECT_FALSE(d.max_depth.has_value());
}

TEST(SceneJsonRender, BadCommonValues) {
  EXPECT_EQ(error_of(with("/render", R"({"spp": 0})")),
            "scene.json: /render/spp: expected an integer >= 1, found 0");
  EXPECT_EQ(error_of(with("/render", R"({"spp": 2.5})")),
            "scene.json: /render/spp: expected an integer >= 1, found 2.5");
  EXPECT_EQ(error_of(with("/render", R"({"spp": 99999999999})")),
            "scene.json: /render/spp: expected an integer in [1, 2147483647], found 99999999999");
  EXPECT_EQ(error_of(with("/render", R"({"time": -1})")),
            "scene.json: /render/time: expected a number > 0, found -1");
  EXPECT_EQ(error_of(with("/render", R"({"max_depth": -2})")),
            "scene.json: /render/max_depth: expected an integer >= -1, found -2");
  EXPECT_EQ(error_of(with("/render", R"({"seed": -1})")),
            "scene.json: /render/seed: expected an integer >= 0, found -1");
  EXPECT_EQ(error_of(with("/render", R"({"integrator": 3})")),
            "scene.json: /render/integrator: expected a non-empty string, found 3");
  EXPECT_EQ(error_of(with("/render", "[]")), "scene.json: /render: expected an object, found []");
}

TEST(SceneJsonRender, UnknownKeySuggestsCommonKeysAndIntegrators) {
  const std::string message = error_of(with("/render", R"({"sp": 4})"));
  EXPECT_TRUE(contains(message,
                       "scene.json: /render/sp: unknown key; did you mean 'spp'? valid "
                       "keys: integrator, spp, time, max_depth, seed"));
  for (const IntegratorInfo& info : integrator_registry())
    EXPECT_TRUE(contains(message, info.name));
  if (integrator_registry().empty()) return;
  std::string typo = integrator_registry()[0].name;
  std::swap(typo[1], typo[2]);
  EXPECT_TRUE(contains(error_of(with("/render/" + typo, "{}")),
                       "did you mean '" + integrator_registry()[0].name + "'?"));
}

// The first registered integrator with a boolean setting, to test schema checks against the real
// registry rather than a copy of it.
const std::pair<std::string, std::string>* bool_setting() {
  static std::pair<std::string, std::string> found;
  for (const IntegratorInfo& info : integrator_registry())
    for (const SettingSpec& spec : info.settings)
      if (spec.type == SettingSpec::Type::kBool) return &(found = {info.name, spec.key});
  return nullptr;
}

TEST(SceneJsonRender, IntegratorSettingsAreCheckedAgainstTheSchema) {
  const auto* setting = bool_setting();
  if (!setting) GTEST_SKIP() << "no registered integrator has a boolean setting";
  const auto& [name, key] = *setting;
  const std::string pointer = "/render/" + name + "/" + key;
  const Scene s = load(with("/render/" + name, "{\"" + key + "\": true}"));
  const IntegratorSettings& settings = s.render.per_integrator.at(name);
  EXPECT_EQ(std::get<bool>(settings.values.at(key)), true);
  EXPECT_EQ(settings.pointers.at(key), pointer);
  EXPECT_EQ(error_of(with("/render/" + name, "{\"" + key + "\": 3}")),
            "scene.json: " + pointer + ": expected a boolean (true or false), found 3");
  EXPECT_EQ(error_of(with("/render/" + name, "{\"" + key + "\": [true]}")),
            "scene.json: " + pointer + ": expected a boolean (true or false), found [true]");
  const std::string message = error_of(with("/render/" + name, "{\"" + key + "x\": true}"));
  EXPECT_TRUE(contains(message, "scene.json: " + pointer + "x: unknown key; did you mean '" + key +
                                    "'? valid keys: "));
  EXPECT_TRUE(contains(error_of(with("/render/" + name, "3")),
                       "scene.json: /render/" + name + ": expected an object, found 3"));
}

TEST(SceneJsonRender, PlannedIntegratorSettingsAreKeptUncheckedWithAWarning) {
  std::string planned;
  for (const char* name : {"whitted", "path", "radiosity", "photon", "sppm", "volpath", "bdpt"})
    if (is_planned_integrator(name) && !find_settings_schema(name)) {
      planned = name;
      break;
    }
  if (planned.empty()) GTEST_SKIP() << "every planned integrator is built";
  Scene s;
  const std::string log =
      warnings_of(with("/render/" + planned, R"({"count": 1000, "mode": "x", "list": [1]})"), &s);
  EXPECT_TRUE(contains(log, "scene.json: /render/" + planned + ": the '" + planned +
                                "' integrator is not built into this candela yet"));
  const IntegratorSettings& settings = s.render.per_integrator.at(planned);
  EXPECT_EQ(std::get<double>(settings.values.at("count")), 1000.0);
  EXPECT_EQ(std::get<std::string>(settings.values.at("mode")), "x");
  EXPECT_EQ(settings.values.count("list"), 0u);  // not a setting value: left out
}

TEST(SceneJsonRender, UnknownIntegratorObjectIsAnUnknownKey) {
  EXPECT_TRUE(contains(error_of(with("/render/raytrace", "{}")),
                       "scene.json: /render/raytrace: unknown key; valid keys: integrator, spp"));
}

// The loader keeps render.NAME objects as given; the render job checks them before prepare().
TEST(SceneJsonRender, TheLoaderLeavesIntegratorSettingsToTheRenderJob) {
  const std::string text = with("/render/local", R"({"shadow": 1, "model": [2]})").dump();
  const Scene s = load_scene_from_string(text, "scene.json");
  ASSERT_EQ(s.render.given_settings.size(), 1u);
  const GivenIntegratorSettings& given = s.render.given_settings[0];
  EXPECT_EQ(given.name, "local");
  EXPECT_EQ(given.pointer, "/render/local");
  ASSERT_EQ(given.settings.size(), 2u);
  EXPECT_EQ(given.settings[0].pointer, "/render/local/shadow");
  EXPECT_TRUE(given.settings[0].scalar);
  EXPECT_FALSE(given.settings[1].scalar);
  EXPECT_EQ(given.settings[1].text, "[2]");
  const std::string expected =
      "scene.json: /render/local/shadow: unknown key; did you mean 'shadows'? valid keys: ";
  try {
    check_integrator_settings(s);
    ADD_FAILURE() << "check_integrator_settings accepted an unknown key";
  } catch (const InputError& e) {
    EXPECT_TRUE(contains(e.what(), expected));
  }
  RenderControl control;
  try {
    render_scene(s, control);
    ADD_FAILURE() << "render_scene rendered a scene with an unknown setting";
  } catch (const InputError& e) {
    EXPECT_TRUE(contains(e.what(), expected));
  }
}

// The registry takes each integrator's schema from the catalogue below it, in the same order.
TEST(SceneJsonRender, RegistryAndSettingsCatalogueAgree) {
  const auto& registry = integrator_registry();
  const auto& schemas = integrator_schemas();
  ASSERT_EQ(registry.size(), schemas.size());
  for (std::size_t i = 0; i < registry.size(); ++i) {
    EXPECT_EQ(registry[i].name, schemas[i].name);
    ASSERT_EQ(registry[i].settings.size(), schemas[i].settings.size()) << schemas[i].name;
    for (std::size_t k = 0; k < schemas[i].settings.size(); ++k)
      EXPECT_EQ(registry[i].settings[k].key, schemas[i].settings[k].key);
  }
}

// --- ambient -----------------------------------------------------------------------------------
TEST(SceneJson, Ambient) {
  EXPECT_EQ(load(with("/ambient", "[0.1, 0.2, 0.3]")).ambient, Color(0.1, 0.2, 0.3));
  EXPECT_EQ(error_of(with("/ambient", "[-1, 0, 0]")),
            "scene.json: /ambient/0: expected a number >= 0, found -1");
  // One number is a grey (issue 14; tests/unit/native_colour_test.cpp).
  EXPECT_EQ(load(with("/ambient", "0.5")).ambient, Color(0.5));
}

// --- the conformance scene ---------------------------------------------------------------------
std::size_t triangle_count(const Shape& s) {
  return std::get<TriangleMeshShape>(s.geometry).triangles.size();
}

TEST(SceneJsonConformance, EveryKeyLoads) {
  const Scene s = load_scene(CANDELA_SHARED_DIR "/conformance/every_key.json");
  EXPECT_EQ(s.camera.width, 96);
  EXPECT_EQ(s.camera.height, 64);
  EXPECT_EQ(s.render.integrator, "local");
  EXPECT_EQ(s.render.spp, 1);
  EXPECT_EQ(s.render.max_depth, 6);
  EXPECT_EQ(s.render.seed, 7u);
  EXPECT_EQ(std::get<std::string>(s.render.per_integrator.at("local").values.at("model")),
            "opengl");
  ASSERT_EQ(s.materials.size(), 6u);
  EXPECT_EQ(s.materials[5].name, "glow");
  EXPECT_TRUE(s.materials[5].two_sided);
  EXPECT_EQ(s.materials[4].emission, Color(4.0));
  ASSERT_EQ(s.lights.size(), 4u);
  EXPECT_EQ(std::get<PointLight>(s.lights[0]).attenuation, Vec3(1, 0, 0));
  EXPECT_EQ(std::get<SpotLight>(s.lights[1]).cutoff_deg, 30.0);
  EXPECT_EQ(std::get<SpotLight>(s.lights[1]).exponent, 8.0);
  EXPECT_EQ(std::get<SpotLight>(s.lights[2]).cutoff_deg, 180.0);
  const Vec3 d = std::get<DirectionalLight>(s.lights[3]).direction;
  EXPECT_NEAR(glm::length(d - Vec3(-1.0) / std::sqrt(3.0)), 0.0, 1e-15);

  ASSERT_EQ(s.shapes.size(), 8u);
  const char* types[] = {"quad", "sphere", "sphere", "sphere", "polygon", "mesh", "obj", "quad"};
  for (std::size_t i = 0; i < 8; ++i) {
    EXPECT_EQ(s.shapes[i].type, types[i]);
    EXPECT_EQ(s.shapes[i].pointer, "/shapes/" + std::to_string(i));
  }
  EXPECT_EQ(triangle_count(s.shapes[0]), 2u);
  EXPECT_EQ(triangle_count(s.shapes[4]), 3u);  // the 5-vertex concave polygon
  EXPECT_EQ(triangle_count(s.shapes[5]), 1u);
  EXPECT_EQ(triangle_count(s.shapes[6]), 4u);  // tetra.obj
  EXPECT_EQ(triangle_count(s.shapes[7]), 2u);
  EXPECT_EQ(std::get<SphereShape>(s.shapes[2].geometry).radius, 0.8);

  // The polygon: area 3 (a 2x2 square less a notch of area 1), every triangle facing +z.
  const auto& polygon = std::get<TriangleMeshShape>(s.shapes[4].geometry);
  double area = 0.0;
  for (const glm::ivec3& t : polygon.triangles) {
    const Vec3 n = glm::cross(polygon.positions[t.y] - polygon.positions[t.x],
                              polygon.positions[t.z] - polygon.positions[t.x]);
    area += glm::length(n) / 2.0;
    EXPECT_GT(n.z, 0.0);
  }
  EXPECT_NEAR(area, 3.0, 1e-12);

  // tetra.obj: scale 0.8, rotate 30 degrees about +y, translate (0.5, 0, -3); its faces are
  // counter-clockwise from outside and must stay so.
  const auto& tetra = std::get<TriangleMeshShape>(s.shapes[6].geometry);
  EXPECT_EQ(tetra.positions.size(), 4u);
  const double c = std::cos(radians(30.0)), sn = std::sin(radians(30.0));
  const Vec3 expected = Vec3(0.5, 0, -3) + 0.8 * Vec3(c, 0, -sn);  // the image of v 1 0 0
  bool found = false;
  Vec3 centre(0.0);
  for (const Vec3& p : tetra.positions) {
    found = found || glm::length(p - expected) < 1e-6;
    centre += p / 4.0;
  }
  EXPECT_TRUE(found);
  for (const glm::ivec3& t : tetra.triangles) {
    const Vec3 a = tetra.positions[t.x], b = tetra.positions[t.y], e = tetra.positions[t.z];
    EXPECT_GT(glm::dot(glm::cross(b - a, e - a), (a + b + e) / 3.0 - centre), 0.0);
  }
}

}  // namespace
}  // namespace candela::test
