// Scene loader: textures wherever a material takes a colour (docs/SCENE_FORMAT.md, "Textures"):
// the syntax, image files (sRGB decoding of 8-bit PNG, linear EXR, one load per file) and every
// bad input with its message.
#include <cmath>
#include <filesystem>

#include "candela/image/image_io.h"
#include "scene_test_util.h"

namespace candela::test {
namespace {

J with_albedo(const std::string& json) {
  return with("/materials/white/albedo", json);
}
const ColorParam& albedo_of(const Scene& s) {
  return std::get<DiffuseMaterial>(s.materials.at(0).model).albedo;
}

// A 2 x 1 image file: texel 0 = a, texel 1 = b; PNGs are written with the codes round(255 v).
void write_texture(const std::filesystem::path& path, const Color& a, const Color& b) {
  std::filesystem::create_directories(path.parent_path());
  Image image(2, 1);
  image.set(0, 0, a);
  image.set(1, 0, b);
  write_image(path.string(), image, WriteOptions{.exposure = 0.0, .srgb = false});
}

TEST(SceneJsonTextures, CheckerWithDefaultsAndScales) {
  const Scene s = load(with_albedo(R"({"type": "checker", "even": [1, 1, 1], "odd": [0, 0, 0]})"));
  ASSERT_TRUE(albedo_of(s).textured());
  ASSERT_EQ(s.textures.size(), 1u);
  const Texture& t = s.textures[0];
  EXPECT_EQ(t.type, Texture::Type::kChecker);
  EXPECT_EQ(t.even, Color(1));
  EXPECT_EQ(t.odd, Color(0));
  EXPECT_EQ(t.scale, Vec2(1));
  EXPECT_EQ(t.offset, Vec2(0));
  const Scene two = load(with_albedo(
      R"({"type": "checker", "even": [1, 1, 1], "odd": [0, 0, 0], "scale": [4, 2],
          "offset": [0.5, 0.25]})"));
  EXPECT_EQ(two.textures[0].scale, Vec2(4, 2));
  EXPECT_EQ(two.textures[0].offset, Vec2(0.5, 0.25));
  EXPECT_EQ(load(with_albedo(R"({"type": "checker", "even": [1, 1, 1], "odd": [0, 0, 0],
                                 "scale": 8})"))
                .textures[0]
                .scale,
            Vec2(8));
}

TEST(SceneJsonTextures, EveryColourKeyTakesATexture) {
  const std::string tex = R"({"type": "checker", "even": [1, 1, 1], "odd": [0, 0, 0]})";
  const Scene s = load(with("/materials",
                            R"({
    "p": {"type": "phong", "ambient": )" +
                                tex + R"(, "diffuse": )" + tex + R"(, "specular": )" + tex +
                                R"(, "reflect": )" + tex + R"(},
    "m": {"type": "mirror", "reflectance": )" +
                                tex + R"(},
    "g": {"type": "dielectric", "tint": )" +
                                tex + R"(},
    "r": {"type": "rough", "base": )" +
                                tex + R"(}})",
                            with("/shapes/0/material", "\"p\"")));
  EXPECT_EQ(s.textures.size(), 7u);
  const auto& p = std::get<PhongMaterial>(s.materials[0].model);
  EXPECT_EQ(p.ambient.texture, 0);
  EXPECT_EQ(p.diffuse.texture, 1);
  EXPECT_EQ(p.specular.texture, 2);
  EXPECT_EQ(p.reflect.texture, 3);
  EXPECT_EQ(std::get<MirrorMaterial>(s.materials[1].model).reflectance.texture, 4);
  EXPECT_EQ(std::get<DielectricMaterial>(s.materials[2].model).tint.texture, 5);
  EXPECT_EQ(std::get<RoughMaterial>(s.materials[3].model).base.texture, 6);
  // A plain colour stays plain.
  EXPECT_FALSE(albedo_of(load(base_scene())).textured());
  EXPECT_EQ(albedo_of(load(base_scene())).value, Color(0.5));
}

TEST(SceneJsonTextures, EightBitPngIsDecodedFromSrgbAndExrIsLinear) {
  TempDir dir;
  write_texture(dir.path() / "textures/a.png", Color(128 / 255.0), Color(1.0));
  write_texture(dir.path() / "textures/b.exr", Color(0.5), Color(2.0));
  J scene = with_albedo(R"({"type": "image", "file": "textures/a.png"})");
  scene = with("/materials/lin", R"({"type": "phong", "diffuse": {"type": "image",
                 "file": "textures/b.exr", "scale": 2, "offset": [0.5, 0]}})",
               scene);
  const Scene s = load(scene, (dir.path() / "scene.json").string());
  ASSERT_EQ(s.texture_images.size(), 2u);
  // IEC 61966-2-1: code c / 255 = 0.50196 -> ((c/255 + 0.055) / 1.055)^2.4 = 0.21586.
  const double linear = std::pow((128.0 / 255.0 + 0.055) / 1.055, 2.4);
  const Image& png = s.texture_images[s.textures[0].image];
  EXPECT_NEAR(png.at(0, 0).r, linear, 1e-6);
  EXPECT_EQ(png.at(1, 0), Color(1.0));
  const Image& exr = s.texture_images[s.textures[1].image];
  EXPECT_EQ(exr.at(0, 0), Color(0.5));
  EXPECT_EQ(exr.at(1, 0), Color(2.0));
  EXPECT_EQ(s.textures[1].scale, Vec2(2));
  EXPECT_EQ(s.textures[1].offset, Vec2(0.5, 0));
  EXPECT_EQ(s.textures[0].file, (dir.path() / "textures/a.png").lexically_normal().string());
}

TEST(SceneJsonTextures, EachFileIsLoadedOnce) {
  TempDir dir;
  write_texture(dir.path() / "t.png", Color(0.2), Color(0.4));
  J scene = with_albedo(R"({"type": "image", "file": "t.png"})");
  scene = with("/materials/other", R"({"type": "phong", "diffuse": {"type": "image",
                 "file": "./t.png", "scale": 3}, "specular": {"type": "image", "file": "t.png"}})",
               scene);
  const Scene s = load(scene, (dir.path() / "scene.json").string());
  EXPECT_EQ(s.textures.size(), 3u);
  EXPECT_EQ(s.texture_images.size(), 1u);
  for (const Texture& t : s.textures) EXPECT_EQ(t.image, 0);
}

TEST(SceneJsonTextures, BadTextureObjects) {
  const std::string colours = R"("even": [1, 1, 1], "odd": [0, 0, 0])";
  EXPECT_EQ(error_of(with_albedo(R"({"even": [1, 1, 1]})")),
            "scene.json: /materials/white/albedo: missing required key 'type' of a texture; "
            "valid types: checker, image");
  EXPECT_EQ(error_of(with_albedo(R"({"type": "chequer"})")),
            "scene.json: /materials/white/albedo/type: unknown texture type 'chequer'; did you "
            "mean 'checker'? valid texture types: checker, image");
  EXPECT_EQ(error_of(with_albedo(R"({"type": "checker", )" + colours + R"(, "scael": 2})")),
            "scene.json: /materials/white/albedo/scael: unknown key; did you mean 'scale'? valid "
            "keys: type, even, odd, scale, offset");
  EXPECT_TRUE(contains(error_of(with_albedo(R"({"type": "image", "file": "a.png", "even": 1})")),
                       "/materials/white/albedo/even: unknown key; valid keys: type, file, "
                       "scale, offset"));
  EXPECT_EQ(error_of(with_albedo(R"({"type": "checker", "odd": [0, 0, 0]})")),
            "scene.json: /materials/white/albedo: missing required key 'even'");
  EXPECT_EQ(error_of(with_albedo(R"({"type": "checker", "even": {"type": "checker"},
                                     "odd": [0, 0, 0]})")),
            "scene.json: /materials/white/albedo/even: expected a number >= 0 or an array of 3 "
            "numbers >= 0, found {\"type\":\"checker\"}");
  EXPECT_EQ(error_of(with_albedo(R"({"type": "checker", "even": [1, -1, 1], "odd": [0, 0, 0]})")),
            "scene.json: /materials/white/albedo/even/1: expected a number >= 0, found -1");
  EXPECT_EQ(error_of(with_albedo(R"({"type": "checker", )" + colours + R"(, "scale": 0})")),
            "scene.json: /materials/white/albedo/scale: expected a number > 0, found 0");
  EXPECT_EQ(error_of(with_albedo(R"({"type": "checker", )" + colours + R"(, "scale": [1, -2]})")),
            "scene.json: /materials/white/albedo/scale/1: expected a number > 0, found -2");
  EXPECT_EQ(error_of(with_albedo(R"({"type": "checker", )" + colours + R"(, "scale": "big"})")),
            "scene.json: /materials/white/albedo/scale: expected a number > 0 or an array of 2 "
            "numbers > 0 [Su, Sv], found \"big\"");
  EXPECT_EQ(error_of(with_albedo(R"({"type": "checker", )" + colours + R"(, "offset": [1]})")),
            "scene.json: /materials/white/albedo/offset: expected an array of 2 numbers, found an "
            "array of 1");
  EXPECT_EQ(error_of(with_albedo(R"("textures/wood.png")")),
            "scene.json: /materials/white/albedo: expected a number >= 0 (grey), an array of 3 "
            "numbers >= 0 [r, g, b] or a texture such as {\"type\": \"image\", \"file\": ...}, "
            "found \"textures/wood.png\"");
  // Emission takes a colour only.
  EXPECT_EQ(
      error_of(with("/materials/white/emission", R"({"type": "checker"})")),
      "scene.json: /materials/white/emission: expected a number >= 0 or an array of 3 numbers "
      ">= 0, found {\"type\":\"checker\"}");
}

TEST(SceneJsonTextures, BadImageFiles) {
  TempDir dir;
  const std::string path = (dir.path() / "scene.json").string();
  const auto error_with_file = [&](const std::string& file) {
    return error_of(with("/materials/floor", R"({"type": "phong", "diffuse": {"type": "image",
                           "file": ")" + file + R"("}})"),
                    path);
  };
  EXPECT_EQ(error_with_file("textures/missing.png"),
            path +
                ": /materials/floor/diffuse/file: texture image 'textures/missing.png' not "
                "found (resolved to " +
                (dir.path() / "textures/missing.png").string() + ")");
  dir.write("broken.png", "not a PNG");
  EXPECT_TRUE(contains(error_with_file("broken.png"),
                       path + ": /materials/floor/diffuse/file: cannot read '" +
                           (dir.path() / "broken.png").string() + "'"));
  dir.write("picture.gif", "GIF89a");
  EXPECT_TRUE(contains(error_with_file("picture.gif"),
                       "/materials/floor/diffuse/file: cannot read '" +
                           (dir.path() / "picture.gif").string() +
                           "': unknown image format '.gif'; valid: .exr, .pfm, .png, .jpg"));
  EXPECT_EQ(error_with_file(""),
            path + ": /materials/floor/diffuse/file: expected a non-empty string, found \"\"");
}

TEST(SceneJsonTextures, ReflectanceAboveOneWarnsPerColour) {
  Scene s;
  EXPECT_TRUE(contains(warnings_of(with_albedo(R"({"type": "checker", "even": [1.5, 0.5, 0.5],
                                                   "odd": [0, 0, 0]})"),
                                   &s),
                       "/materials/white/albedo/even: albedo [1.5,0.5,0.5] is above 1"));
  TempDir dir;
  write_texture(dir.path() / "hot.exr", Color(0.5), Color(3.0));
  EXPECT_TRUE(contains(warnings_of(with_albedo(R"({"type": "image", "file": "hot.exr"})"), &s,
                                   (dir.path() / "scene.json").string()),
                       "/materials/white/albedo/file: albedo image has values up to 3, above 1"));
  EXPECT_EQ(warnings_of(with("/materials/m", R"({"type": "phong", "diffuse": {"type": "image",
                                "file": "hot.exr"}})"),
                        &s, (dir.path() / "scene.json").string()),
            "");  // diffuse of phong is not checked, as for plain colours
}

}  // namespace
}  // namespace candela::test
