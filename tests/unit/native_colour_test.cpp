// Every colour of the native format accepts one number g for the grey [g, g, g], as pbrt-v4's
// and Mitsuba 3's spectrum parameters do ("reflect": 0.3); positions and directions stay 3-vectors.
#include "scene_test_util.h"

namespace candela::test {
namespace {

J with_material(const std::string& json) {
  J s = with("/materials/m", json);
  s["shapes"][0]["material"] = "m";
  return s;
}

// The same scene loaded with `key` = 0.3 and with `key` = [0.3, 0.3, 0.3] under `pointer`.
struct Pair {
  Scene scalar, array;
};
Pair load_both(const std::string& pointer, J scene = base_scene(),
               const std::string& value = "0.3") {
  Pair p;
  p.scalar = load(with(pointer, value, scene));
  p.array = load(with(pointer, "[" + value + ", " + value + ", " + value + "]", scene));
  return p;
}

const Material& m0(const Scene& s) {
  return s.materials.at(1);  // "white" is 0, "m" is 1
}

TEST(NativeColour, MaterialColoursTakeOneNumber) {
  const struct {
    const char* material;
    const char* key;
  } cases[] = {{R"({"type": "diffuse"})", "albedo"},
               {R"({"type": "phong"})", "ambient"},
               {R"({"type": "phong"})", "diffuse"},
               {R"({"type": "phong"})", "specular"},
               {R"({"type": "phong"})", "reflect"},
               {R"({"type": "mirror"})", "reflectance"},
               {R"({"type": "dielectric"})", "tint"},
               {R"({"type": "dielectric"})", "absorption"},
               {R"({"type": "conductor", "k": 1})", "eta"},
               {R"({"type": "conductor", "eta": 1})", "k"},
               {R"({"type": "rough"})", "base"},
               {R"({"type": "diffuse"})", "emission"}};
  for (const auto& c : cases) {
    SCOPED_TRACE(std::string(c.material) + " " + c.key);
    const Pair p = load_both(std::string("/materials/m/") + c.key, with_material(c.material));
    const Material &a = m0(p.scalar), &b = m0(p.array);
    EXPECT_EQ(a.emission, b.emission);
    std::visit(
        [&](const auto& ma) {
          using M = std::decay_t<decltype(ma)>;
          const M& mb = std::get<M>(b.model);
          if constexpr (std::is_same_v<M, DiffuseMaterial>) {
            EXPECT_EQ(ma.albedo.value, mb.albedo.value);
          } else if constexpr (std::is_same_v<M, PhongMaterial>) {
            EXPECT_EQ(ma.ambient.value, mb.ambient.value);
            EXPECT_EQ(ma.diffuse.value, mb.diffuse.value);
            EXPECT_EQ(ma.specular.value, mb.specular.value);
            EXPECT_EQ(ma.reflect.value, mb.reflect.value);
          } else if constexpr (std::is_same_v<M, MirrorMaterial>) {
            EXPECT_EQ(ma.reflectance.value, mb.reflectance.value);
          } else if constexpr (std::is_same_v<M, DielectricMaterial>) {
            EXPECT_EQ(ma.tint.value, mb.tint.value);
            EXPECT_EQ(ma.absorption, mb.absorption);
          } else if constexpr (std::is_same_v<M, ConductorMaterial>) {
            EXPECT_EQ(ma.eta, mb.eta);
            EXPECT_EQ(ma.k, mb.k);
          } else if constexpr (std::is_same_v<M, RoughMaterial>) {
            EXPECT_EQ(ma.base.value, mb.base.value);
          }
        },
        a.model);
  }
  // And the value is the grey itself.
  const Scene s = load(with_material(R"({"type": "phong", "reflect": 0.3})"));
  EXPECT_EQ(std::get<PhongMaterial>(m0(s).model).reflect.value, Color(0.3));
}

TEST(NativeColour, LightAmbientAndTextureColoursTakeOneNumber) {
  J point = with("/lights", R"([{"type": "point", "position": [0, 2, 0]}])");
  for (const char* key : {"intensity", "ambient", "specular"}) {
    const Pair p = load_both(std::string("/lights/0/") + key, point, "2.5");
    const auto& a = std::get<PointLight>(p.scalar.lights.at(0));
    const auto& b = std::get<PointLight>(p.array.lights.at(0));
    EXPECT_EQ(a.intensity, b.intensity) << key;
    EXPECT_EQ(a.ambient, b.ambient) << key;
    EXPECT_EQ(a.specular, b.specular) << key;
  }
  const Pair env =
      load_both("/lights/0/radiance", with("/lights", R"([{"type": "environment"}])"), "0.7");
  EXPECT_EQ(std::get<EnvironmentLight>(env.scalar.lights.at(0)).radiance, Color(0.7));
  EXPECT_EQ(std::get<EnvironmentLight>(env.array.lights.at(0)).radiance, Color(0.7));

  const Pair ambient = load_both("/ambient");
  EXPECT_EQ(ambient.scalar.ambient, Color(0.3));
  EXPECT_EQ(ambient.array.ambient, Color(0.3));

  const Scene checker = load(with("/materials/white/albedo",
                                  R"({"type": "checker", "even": 0.25, "odd": [0.5, 0.5, 0.5]})"));
  ASSERT_EQ(checker.textures.size(), 1u);
  EXPECT_EQ(checker.textures[0].even, Color(0.25));
  EXPECT_EQ(checker.textures[0].odd, Color(0.5));
}

TEST(NativeColour, Errors) {
  EXPECT_EQ(error_of(with_material(R"({"type": "diffuse", "albedo": -0.5})")),
            "scene.json: /materials/m/albedo: expected a number >= 0 or an array of 3 numbers >= "
            "0, found -0.5");
  EXPECT_EQ(error_of(with_material(R"({"type": "diffuse", "albedo": [1, 1]})")),
            "scene.json: /materials/m/albedo: expected a number >= 0 or an array of 3 numbers >= "
            "0, found an array of 2");
  EXPECT_EQ(error_of(with_material(R"({"type": "diffuse", "albedo": [1, -1, 1]})")),
            "scene.json: /materials/m/albedo/1: expected a number >= 0, found -1");
  EXPECT_EQ(error_of(with_material(R"({"type": "diffuse", "emission": true})")),
            "scene.json: /materials/m/emission: expected a number >= 0 or an array of 3 numbers "
            ">= 0, found true");
  EXPECT_EQ(error_of(with_material(R"({"type": "conductor", "eta": 0, "k": 1})")),
            "scene.json: /materials/m/eta: expected a number > 0 or an array of 3 numbers > 0, "
            "found 0");
  EXPECT_EQ(error_of(with("/ambient", R"("grey")")),
            "scene.json: /ambient: expected a number >= 0 or an array of 3 numbers >= 0, found "
            "\"grey\"");
  EXPECT_EQ(error_of(with("/materials/white/albedo", R"("wood.png")")),
            "scene.json: /materials/white/albedo: expected a number >= 0 (grey), an array of 3 "
            "numbers >= 0 [r, g, b] or a texture such as {\"type\": \"image\", \"file\": ...}, "
            "found \"wood.png\"");
  // Positions and directions are not colours: one number is an error there.
  EXPECT_EQ(error_of(with("/camera/position", "5")),
            "scene.json: /camera/position: expected an array of 3 numbers, found 5");
  EXPECT_EQ(error_of(with("/lights", R"([{"type": "point", "position": 1}])")),
            "scene.json: /lights/0/position: expected an array of 3 numbers, found 1");
  EXPECT_EQ(error_of(with("/lights", R"([{"type": "directional", "direction": 1}])")),
            "scene.json: /lights/0/direction: expected an array of 3 numbers, found 1");
  EXPECT_EQ(error_of(with("/shapes/0/center", "0")),
            "scene.json: /shapes/0/center: expected an array of 3 numbers, found 0");
}

}  // namespace
}  // namespace candela::test
