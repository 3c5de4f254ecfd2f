// The limits a scene is checked against at load (src/candela/scene/scene_limits.h,
// docs/SCENE_FORMAT.md "Limits"): each reproducer of issue 17 that crashed candela or wrote a
// non-finite image is now a one-line error naming the file and the JSON pointer.
#include <cmath>
#include <string>

#include "candela/scene/load_scene.h"
#include "candela/scene/scene_limits.h"
#include "scene_test_util.h"

namespace candela::test {
namespace {

// A document whose value at `key` is nested `depth` levels deep (`[[[...1...]]]` or
// {"a": {"a": ... 1}}), written as text (nlohmann would need recursion to build it).
std::string deeply_nested(const std::string& key, std::size_t depth, bool objects) {
  std::string value;
  for (std::size_t i = 0; i < depth; ++i) value += objects ? "{\"a\":" : "[";
  value += "1";
  value += std::string(depth, objects ? '}' : ']');
  std::string text = base_scene().dump();
  text.pop_back();  // the closing brace
  return text + ",\"" + key + "\":" + value + "}";
}

TEST(SceneLimits, DeepNestingIsRefusedBeforeParsing) {
  // 10^5 levels overflowed the stack (SIGSEGV) at lights, shapes or an unknown key.
  for (const char* key : {"lights", "shapes", "unknown"})
    for (const bool objects : {false, true}) {
      const std::string e = error_of_text(deeply_nested(key, 100000, objects));
      EXPECT_TRUE(contains(e, "scene.json:1:")) << key;
      EXPECT_TRUE(contains(e, "invalid JSON: nested deeper than 256 levels")) << key;
    }
  // 256 levels are within the limit (the error is then about the value, not the nesting).
  const std::string e = error_of_text(deeply_nested("lights", 255, false));
  EXPECT_TRUE(contains(e, "scene.json: /lights/0: expected a light")) << e;
  // Brackets inside strings do not count.
  EXPECT_NO_THROW(scene_json::parse_json("{\"a\": \"" + std::string(1000, '[') + "\"}", "s.json"));
}

TEST(SceneLimits, HugeStringIsQuotedShort) {
  // A 10 MB string cost 1.2 GB and 20 s (edit distances) and was echoed whole. Its cost is not
  // timed here (tests do not depend on wall-clock time); the edit distance skips candidates
  // whose length differs by more than the typo budget, and ctest's timeout bounds a regression.
  const std::string e =
      error_of(with("/shapes/0/type", "\"" + std::string(10'000'000, 'x') + "\""));
  EXPECT_LT(e.size(), 400u) << e.substr(0, 400);
  EXPECT_TRUE(contains(e, "scene.json: /shapes/0/type: unknown shape type 'xxxx"));
  EXPECT_TRUE(contains(e, "... (10000000 characters)'; valid shape types: sphere"));
  // The same for a huge key (the pointer is cut) and a huge value in "found ...".
  J key = base_scene();
  key["camera"][std::string(1'000'000, 'k')] = 1;
  EXPECT_TRUE(contains(error_of(key), "kkk... (1000008 characters): unknown key; valid keys:"));
  const std::string found =
      error_of(with("/camera/fov", "\"" + std::string(1'000'000, 'f') + "\""));
  EXPECT_LT(found.size(), 200u);
  EXPECT_TRUE(contains(found, "expected a number in (0, 180), found \"fffff"));
}

TEST(SceneLimits, ControlCharactersInKeysAreEscaped) {
  // A NUL in a key truncated the message (C strings end at NUL).
  J scene = base_scene();
  scene["camera"][std::string("fo\0v", 4)] = 40;
  const std::string e = error_of(scene);
  EXPECT_EQ(e.find('\0'), std::string::npos);
  EXPECT_TRUE(contains(e, "scene.json: /camera/fo\\u0000v: unknown key; did you mean 'fov'?"));
  J newline = base_scene();
  newline["camera"]["a\nb"] = 1;
  EXPECT_TRUE(contains(error_of(newline), "/camera/a\\nb: unknown key"));
}

TEST(SceneLimits, PositionsAndSizesAreRepresentable) {
  // Each of these let a non-finite ray reach Embree (Assertion 'ray.valid()', SIGABRT).
  const double big = 9223372036854775808.0;  // 2^63
  EXPECT_TRUE(contains(error_of(with("/camera/position", "[9223372036854775808, 0, 5]")),
                       "scene.json: /camera/position: expected a position with every coordinate "
                       "in [-1e+15, 1e+15] scene units"));
  EXPECT_TRUE(contains(error_of(with("/shapes/0/center", "[0, 9223372036854775808, 0]")),
                       "scene.json: /shapes/0/center: expected a centre"));
  EXPECT_GT(big, limits::kMaxCoordinate);
  EXPECT_TRUE(contains(error_of(with("/camera/lens_radius", "1e308")),
                       "scene.json: /camera/lens_radius: expected a lens radius <= 1e+15"));
  J ortho = with("/camera/type", "\"orthographic\"", without("/camera/fov"));
  ortho["camera"]["height"] = 1e308;
  EXPECT_TRUE(contains(error_of(ortho),
                       "scene.json: /camera/height: expected an orthographic "
                       "height <= 1e+15"));
  EXPECT_TRUE(contains(error_of(with("/shapes/0/radius", "1e200")),
                       "scene.json: /shapes/0/radius: expected a radius"));
  EXPECT_TRUE(contains(error_of(with("/shapes/0/center", "[1e15, 0, 0]")),
                       "scene.json: /shapes/0: expected a sphere (centre + radius) with every coordinate"));
  // After a transform: a 1e15 vertex scaled by 1e5; the vertex index is named.
  const J mesh = with("/shapes/-", R"({"type": "mesh", "material": "white",
      "positions": [[0, 0, 0], [1e15, 0, 0], [0, 1e15, 0]], "indices": [[0, 1, 2]],
      "transform": {"scale": 1e5}})");
  EXPECT_TRUE(contains(error_of(mesh),
                       "scene.json: /shapes/1: vertex 1 is at [1e+20, 0, 0] "
                       "after the shape's transform"));
  EXPECT_TRUE(contains(error_of(with("/shapes/0/transform", R"({"translate": [2e15, 0, 0]})")),
                       "scene.json: /shapes/0/transform: expected a translation within"));
  // A light's position, and a physically large but valid scene (1e12 units) still loads.
  EXPECT_TRUE(
      contains(error_of(with("/lights", R"([{"type": "point", "position": [0, 0, 1e16]}])")),
               "scene.json: /lights/0/position: expected a position"));
  EXPECT_NO_THROW(
      load(with("/shapes/0/transform", R"({"scale": 1e12, "translate": [1e12, 0, 0]})")));
}

TEST(SceneLimits, TransformsAreCheckedRelativeToTheirScale) {
  // scale 1e-300 aborted on CANDELA_CHECK(glm::determinant(linear) != 0.0).
  EXPECT_TRUE(contains(error_of(with("/shapes/0/transform", R"({"scale": 1e-300})")),
                       "scene.json: /shapes/0/transform: expected a transform whose largest "
                       "scale/rotation entry is in [1e-15, 1e+15]"));
  const J flat = with("/shapes/-", R"({"type": "quad", "material": "white",
      "vertices": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]],
      "transform": {"scale": [1, 1, 1e-300]}})");
  EXPECT_TRUE(contains(error_of(flat),
                       "scene.json: /shapes/1/transform: expected a non-singular "
                       "transform"));
  // A small uniform scale is a valid similarity (the test is relative, not det != 0).
  EXPECT_NO_THROW(load(with("/shapes/0/transform", R"({"scale": 1e-10})")));
  EXPECT_TRUE(
      contains(error_of(with(
                   "/shapes/0/transform",
                   R"({"matrix": [[1e-300, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]})")),
               "/shapes/0/transform/matrix: expected an invertible matrix"));
}

TEST(SceneLimits, EmissionIntensityAndAlbedoCannotOverflowAFloatFilm) {
  J lamp = with("/materials/lamp", R"({"type": "diffuse", "albedo": 0, "emission": 1e308})");
  EXPECT_TRUE(contains(error_of(lamp),
                       "scene.json: /materials/lamp/emission: expected an emitted "
                       "radiance with every component <= 1e+20"));
  EXPECT_TRUE(contains(error_of(with("/lights", R"([{"type": "environment", "radiance": 1e308}])")),
                       "scene.json: /lights/0/radiance: expected a radiance"));
  EXPECT_TRUE(contains(error_of(with("/materials/white/albedo", "[1e12, 0.5, 0.5]")),
                       "scene.json: /materials/white/albedo: expected a reflectance with every "
                       "component <= 1000"));
  EXPECT_TRUE(contains(error_of(with("/materials/white/albedo", "[9007199254740993, 0.5, 0.5]")),
                       "/materials/white/albedo: expected a reflectance"));
  for (const char* abc : {"[1e-300, 0, 0]", "[0, 0, 1e-300]"})
    EXPECT_TRUE(contains(
        error_of(with("/lights", std::string(R"([{"type": "point", "position": [0, 3, 3],
                                                   "attenuation": )") +
                                     abc + "}]")),
        "scene.json: /lights/0/attenuation: expected [a, b, c] with intensity / (a + b + c) <= "
        "1e+20"))
        << abc;
  // An albedo above 1 is allowed (with the loader's warning); so is a strong but finite light.
  EXPECT_TRUE(contains(warnings_of(with("/materials/white/albedo", "[2, 0.5, 0.5]")), "above 1"));
  EXPECT_NO_THROW(load(with("/lights", R"([{"type": "point", "position": [0, 3, 3],
                                           "intensity": 1e6, "attenuation": [1e-6, 0, 0]}])")));
}

std::string load_error(const std::string& path) {
  try {
    load_scene(path);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError loading " << path;
  return "";
}

TEST(SceneLimits, ImportersLimitNestingToo) {
  TempDir dir;
  // Mitsuba XML: pugixml parses 10^5 nested elements without recursion; the importer's walk
  // (nested <bsdf>s) would recurse, so the depth is checked first.
  std::string xml = "<scene version=\"3.0.0\">\n";
  for (int i = 0; i < 100000; ++i) xml += "<bsdf type=\"twosided\">";
  for (int i = 0; i < 100000; ++i) xml += "</bsdf>";
  xml += "\n</scene>\n";
  EXPECT_TRUE(
      contains(load_error(dir.write("deep.xml", xml)), "elements nested deeper than 256 levels"));
  // glTF: "extras" nested 10^5 deep (tinygltf copies them recursively), and a chain of nodes
  // 2000 deep (the node walk recurses).
  const std::string head = R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], )";
  dir.write("deep.gltf", head + R"("nodes": [{}], "extras": )" + std::string(100000, '[') +
                             std::string(100000, ']') + "}");
  std::string nodes;
  for (int i = 0; i < 2000; ++i)
    nodes += (i ? "," : "") +
             (i + 1 < 2000 ? "{\"children\": [" + std::to_string(i + 1) + "]}" : std::string("{}"));
  dir.write("chain.gltf", head + R"("nodes": [)" + nodes + "]}");
  const auto gltf_scene = [&](const std::string& file) {
    return with("/shapes/-", R"({"type": "gltf", "file": ")" + file + R"("})");
  };
  const std::string scene_path = (dir.path() / "s.json").string();
  const std::string deep = error_of(gltf_scene("deep.gltf"), scene_path);
  EXPECT_TRUE(contains(deep, "/shapes/1/file: "));
  EXPECT_TRUE(contains(deep, "deep.gltf:1:"));
  EXPECT_TRUE(contains(deep, "nested deeper than 256 levels"));
  EXPECT_TRUE(contains(error_of(gltf_scene("chain.gltf"), scene_path),
                       "the node hierarchy is deeper than 256 levels"));
}

TEST(SceneLimits, MeshFileVerticesAreCheckedAfterTheTransform) {
  TempDir dir;
  dir.write("big.obj", "v 0 0 0\nv 1e14 0 0\nv 0 1e14 0\nf 1 2 3\n");
  const J scene = with("/shapes/-", R"({"type": "obj", "file": "big.obj", "material": "white",
                                        "transform": {"scale": 100}})");
  EXPECT_TRUE(contains(error_of(scene, (dir.path() / "s.json").string()),
                       "s.json: /shapes/1: vertex 1 of its mesh file is at [1e+16, 0, 0] after "
                       "the shape's transform"));
}

}  // namespace
}  // namespace candela::test
