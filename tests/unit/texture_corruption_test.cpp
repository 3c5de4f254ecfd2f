// Corrupted texture files (issue 17): a NaN/inf texel, a truncated file of every format, and
// magnitudes that would overflow a float film, each a one-line error naming the file pointer.
#include <algorithm>
#include <cmath>
#include <cstdlib>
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

// The InputError message of f(); a test failure if it throws none.
template <class F>
std::string error_of_call(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return "";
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

// What fuzz/fuzz_image found (fuzz/regressions/image/): each file ends in one clean error.
TEST(TextureCorruption, FuzzRegressionsAreCleanErrors) {
  const std::filesystem::path dir =
      std::filesystem::path(CANDELA_SOURCE_DIR) / "fuzz/regressions/image";
  // OpenEXR allocated the 1.6 GB that the mutated 'channels' attribute declares before reading
  // it; the headers are now checked against the file's length first.
  const std::string exr = (dir / "exr_attribute_beyond_the_file.exr").string();
  EXPECT_TRUE(contains(error_of_call([&] { read_image(exr); }),
                       "corrupt EXR header: attribute 'channel' declares 1677918208 bytes, 209 "
                       "remain (231 bytes in the file)"));
  // An empty IDAT chunk: stb_image's memcpy(NULL, src, 0) stopped UBSan (nonnull-attribute) in
  // the fuzz build before stb refused the file's mutated chunk. The chunk walk now refuses that
  // chunk first (its length is beyond the file); EmptyIdatChunkDecodes keeps stb's path.
  const std::string png = (dir / "png_empty_idat.png").string();
  EXPECT_TRUE(contains(error_of_call([&] { read_image(png); }),
                       "corrupt PNG: chunk '\\xc2\\x0c\\xff\\x1b' declares 3485515776 bytes"));
  // A 134-byte PNG whose second IDAT chunk declares 1 996 488 723 bytes: stb grew its buffer to
  // 2 GB for it before reading (an out-of-memory in the long fuzz run); chunks are now checked
  // against the file's length first.
  const std::string big = (dir / "png_chunk_beyond_the_file.png").string();
  EXPECT_TRUE(contains(error_of_call([&] { read_image(big); }),
                       "corrupt PNG: chunk 'IDAT' declares 1996488723 bytes, 62 remain (134 "
                       "bytes in the file)"));
}

// A valid PNG with an empty IDAT chunk before its data (the specification allows zero-length
// chunks): stb copies 0 bytes to its still-null buffer, memcpy(NULL, src, 0), which the
// sanitizer build must let through (src/candela/CMakeLists.txt); the pixels decode unchanged.
TEST(TextureCorruption, EmptyIdatChunkDecodes) {
  TempDir dir;
  const std::filesystem::path name = dir.path() / "t.png";
  write_image(name.string(), test_image());
  std::string bytes = bytes_of(name);
  const size_t idat = bytes.find("IDAT");
  ASSERT_NE(idat, std::string::npos);
  // length 0, "IDAT", CRC-32 of "IDAT" (0x35af061e), inserted before the first IDAT's length.
  bytes.insert(idat - 4, std::string("\0\0\0\0IDAT\x35\xaf\x06\x1e", 12));
  write_bytes(name, bytes);
  const Image image = read_image(name.string());
  const Image expected = test_image();
  ASSERT_EQ(image.width, 16);
  ASSERT_EQ(image.height, 16);
  double worst = 0;
  for (size_t i = 0; i < image.rgb.size(); ++i)
    worst = std::max(worst, std::abs(static_cast<double>(image.rgb[i]) - expected.rgb[i]));
  // 8-bit sRGB codes: half a code step at the top of the curve is below 0.005 in linear.
  EXPECT_LT(worst, 0.005);
}

// The pixels a header declares must fit in memory before a decoder allocates them (stb and
// OpenEXR allocate from the header alone): with the limit lowered below a 16 x 16 image, every
// format is refused with the estimate.
TEST(TextureCorruption, DecodedImageMustFitInMemory) {
  TempDir dir;
  for (const char* ext : {"png", "exr"}) {
    const std::string name = (dir.path() / (std::string("t.") + ext)).string();
    write_image(name, test_image());
    setenv("CANDELA_MEMORY_LIMIT_BYTES", "1000", 1);
    const std::string e = error_of_call([&] { read_image(name); });
    unsetenv("CANDELA_MEMORY_LIMIT_BYTES");
    EXPECT_TRUE(contains(e, "16 x 16 pixels need about")) << ext << ": " << e;
    EXPECT_NO_THROW(read_image(name)) << ext;
  }
  const std::string hdr =
      (std::filesystem::path(CANDELA_SOURCE_DIR) / "scenes/env/sky.hdr").string();
  setenv("CANDELA_MEMORY_LIMIT_BYTES", "1000", 1);
  const std::string e = error_of_call([&] { read_image(hdr); });
  unsetenv("CANDELA_MEMORY_LIMIT_BYTES");
  EXPECT_TRUE(contains(e, "pixels need about")) << e;
}

}  // namespace
}  // namespace candela::test
