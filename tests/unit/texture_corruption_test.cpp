// Corrupted texture files (issue 17): a NaN/inf texel, a truncated file of every format, and
// magnitudes that would overflow a float film, each a one-line error naming the file pointer.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "candela/image/image_io.h"
#include "scene_test_util.h"

namespace candela::test {
namespace {

J with_texture(const std::string& file) {
  return with("/materials/white/albedo", R"({"type": "image", "file": ")" + file + R"("})");
}

std::string bytes_of(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_bytes(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary) << bytes;
}

// A 16 x 16 image with varied values (so that compressed formats have real data to lose).
Image test_image() {
  Image image(16, 16);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x)
      image.set(x, y, Color(x / 16.0, y / 16.0, ((x * 7 + y) % 5) / 5.0));
  return image;
}

TEST(TextureCorruption, NonFiniteTexelIsRefusedWithItsPosition) {
  TempDir dir;
  for (const float bad :
       {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
    Image image = test_image();
    image.rgb[3 * (2 * 16 + 5) + 1] = bad;  // texel (5, 2), channel 1 (G)
    write_image((dir.path() / "t.pfm").string(), image);
    const std::string e = error_of(with_texture("t.pfm"), (dir.path() / "s.json").string());
    EXPECT_TRUE(contains(e, "/materials/white/albedo/file: texture image"));
    EXPECT_TRUE(
        contains(e, std::string("texel (5, 2) channel 1 is ") + (std::isnan(bad) ? "nan" : "inf")));
  }
}

TEST(TextureCorruption, TruncatedFilesOfEveryFormatAreRefused) {
  TempDir dir;
  const std::filesystem::path sky =
      std::filesystem::path(CANDELA_SOURCE_DIR) / "scenes/env/sky.hdr";
  const std::string hdr = bytes_of(sky);
  ASSERT_GT(hdr.size(), 1000u);
  write_bytes(dir.path() / "whole.hdr", hdr);
  write_bytes(dir.path() / "cut.hdr", hdr.substr(0, hdr.size() - 100));
  // The whole file loads (it is the example scenes' environment map).
  EXPECT_NO_THROW(load(with_texture("whole.hdr"), (dir.path() / "s.json").string()));
  EXPECT_TRUE(contains(error_of(with_texture("cut.hdr"), (dir.path() / "s.json").string()),
                       "Radiance HDR pixel data truncated"));
  for (const char* ext : {"png", "exr", "pfm"}) {
    const std::string name = std::string("t.") + ext;
    write_image((dir.path() / name).string(), test_image());
    const std::string whole = bytes_of(dir.path() / name);
    write_bytes(dir.path() / name, whole.substr(0, whole.size() * 2 / 3));
    const std::string e = error_of(with_texture(name), (dir.path() / "s.json").string());
    EXPECT_TRUE(contains(e, "/materials/white/albedo/file: ")) << ext;
  }
}

TEST(TextureCorruption, TextureScaleAndReflectanceImageAreBounded) {
  // An image texture with scale 1e30 gave NaN in whitted (issue 17): the scale is <= 1e20.
  const J scale =
      with("/materials/white/albedo", R"({"type": "checker", "even": 1, "odd": 0, "scale": 1e30})");
  EXPECT_TRUE(contains(error_of(scale),
                       "scene.json: /materials/white/albedo/scale: expected a "
                       "texture scale <= 1e+20"));
  TempDir dir;
  Image image = test_image();
  image.rgb[0] = 1e12f;
  write_image((dir.path() / "big.pfm").string(), image);
  EXPECT_TRUE(contains(error_of(with_texture("big.pfm"), (dir.path() / "s.json").string()),
                       "/materials/white/albedo/file: expected a reflectance image with every "
                       "value <= 1000"));
}

}  // namespace
}  // namespace candela::test
