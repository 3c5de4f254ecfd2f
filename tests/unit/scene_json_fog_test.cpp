// Scene loader: top-level "fog" (OpenGL 2.1 fog, specification section 3.10; DESIGN.md
// section 5; scene/scene_json_fog.cpp). Values, OpenGL's defaults, and each bad input's message.
#include "scene_test_util.h"

namespace candela::test {
namespace {

TEST(SceneJsonFog, AbsentMeansNoFog) {
  EXPECT_FALSE(load(base_scene()).fog.has_value());
}

TEST(SceneJsonFog, EmptyObjectIsOpenGLsInitialState) {
  // Table 6.8: GL_FOG_MODE EXP, GL_FOG_DENSITY 1, GL_FOG_START 0, GL_FOG_END 1, colour 0.
  const Scene s = load(with("/fog", "{}"));
  ASSERT_TRUE(s.fog.has_value());
  EXPECT_EQ(s.fog->mode, Fog::Mode::kExp);
  EXPECT_EQ(s.fog->density, 1.0);
  EXPECT_EQ(s.fog->start, 0.0);
  EXPECT_EQ(s.fog->end, 1.0);
  EXPECT_EQ(s.fog->color, Color(0.0));
}

TEST(SceneJsonFog, Values) {
  const Scene linear = load(
      with("/fog", R"({"mode": "linear", "color": [0.5, 0.6, 0.7], "start": 2, "end": 12.5})"));
  EXPECT_EQ(linear.fog->mode, Fog::Mode::kLinear);
  EXPECT_EQ(linear.fog->color, Color(0.5, 0.6, 0.7));
  EXPECT_EQ(linear.fog->start, 2.0);
  EXPECT_EQ(linear.fog->end, 12.5);
  const Scene exp2 = load(with("/fog", R"({"mode": "exp2", "density": 0.25, "color": 0.8})"));
  EXPECT_EQ(exp2.fog->mode, Fog::Mode::kExp2);
  EXPECT_EQ(exp2.fog->density, 0.25);
  EXPECT_EQ(exp2.fog->color, Color(0.8));  // one number is a grey
  EXPECT_EQ(load(with("/fog", R"({"mode": "exp", "density": 0})")).fog->density, 0.0);
  // OpenGL allows end < start for linear fog.
  EXPECT_EQ(load(with("/fog", R"({"mode": "linear", "start": 5, "end": 1})")).fog->end, 1.0);
}

TEST(SceneJsonFog, UnknownModeListsTheValidOnes) {
  EXPECT_EQ(error_of(with("/fog", R"({"mode": "lenear"})")),
            "scene.json: /fog/mode: unknown fog mode 'lenear'; did you mean 'linear'? valid fog "
            "modes: linear, exp, exp2");
  EXPECT_EQ(error_of(with("/fog", R"({"mode": "fancy"})")),
            "scene.json: /fog/mode: unknown fog mode 'fancy'; valid fog modes: linear, exp, exp2");
  EXPECT_EQ(error_of(with("/fog", R"({"mode": 2})")),
            "scene.json: /fog/mode: expected a string, one of: linear, exp, exp2, found 2");
}

TEST(SceneJsonFog, UnknownKeyHasDidYouMean) {
  EXPECT_EQ(error_of(with("/fog", R"({"colour": [1, 1, 1]})")),
            "scene.json: /fog/colour: unknown key; did you mean 'color'? valid keys: mode, color, "
            "density, start, end");
  EXPECT_TRUE(contains(error_of(with("/fog", R"({"densty": 1})")),
                       "/fog/densty: unknown key; did you mean 'density'?"));
  EXPECT_TRUE(contains(error_of(with("/fgo", "{}")), "/fgo: unknown key; did you mean 'fog'?"));
}

TEST(SceneJsonFog, BadValues) {
  EXPECT_EQ(error_of(with("/fog", "[1, 2]")), "scene.json: /fog: expected an object, found [1,2]");
  EXPECT_EQ(error_of(with("/fog", R"({"density": -0.5})")),
            "scene.json: /fog/density: expected a number >= 0, found -0.5");
  EXPECT_EQ(error_of(with("/fog", R"({"color": [0.5, 1.5, 0]})")),
            "scene.json: /fog/color/1: expected a number in [0, 1], found 1.5");
  EXPECT_TRUE(contains(error_of(with("/fog", R"({"color": [0.5, 0.5]})")),
                       "/fog/color: expected a number in [0, 1] or an array of 3 numbers in "
                       "[0, 1], found an array of 2"));
  EXPECT_EQ(error_of(with("/fog", R"({"start": "near"})")),
            "scene.json: /fog/start: expected a number, found \"near\"");
  // JSON has no NaN or infinity: the text NaN is a syntax error, a string "NaN" not a number,
  // and 1e999 overflows.
  EXPECT_TRUE(contains(error_of_text(R"({"fog": {"density": NaN}})"), "invalid JSON"));
  EXPECT_EQ(error_of(with("/fog", R"({"end": "NaN"})")),
            "scene.json: /fog/end: expected a number, found \"NaN\"");
  EXPECT_TRUE(contains(error_of_text(R"({"fog": {"end": 1e999}})"), "number overflow"));
}

TEST(SceneJsonFog, LinearNeedsEndDifferentFromStart) {
  EXPECT_EQ(error_of(with("/fog", R"({"mode": "linear", "start": 3, "end": 3})")),
            "scene.json: /fog/end: linear fog needs end != start (both are 3): f = (end - z) / "
            "(end - start)");
  // Start 1 against the default end 1: the message points at the fog object.
  EXPECT_EQ(error_of(with("/fog", R"({"mode": "linear", "start": 1})")),
            "scene.json: /fog: linear fog needs end != start (both are 1): f = (end - z) / (end "
            "- start)");
  // Exp fog does not use start and end.
  EXPECT_NO_THROW(load(with("/fog", R"({"mode": "exp", "start": 3, "end": 3})")));
}

}  // namespace
}  // namespace candela::test
