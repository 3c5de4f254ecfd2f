// libFuzzer target: image files (image/image_io.h: PNG, HDR, EXR, PFM), read by read_image and,
// if they read, used as an image texture (the floor's albedo) of a small scene rendered 8x8.
// The extension comes from the file's magic number; an input with none is given the extension
// its first byte picks, so every reader sees garbage too.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

#include "candela/image/image_io.h"
#include "candela/scene/scene_json.h"
#include "fuzz_common.h"

namespace {

const char* extension_for(const uint8_t* data, size_t size) {
  const auto starts = [&](const char* magic, size_t n) {
    return size >= n && std::memcmp(data, magic, n) == 0;
  };
  if (starts("\x89PNG", 4)) return ".png";
  if (starts("#?", 2)) return ".hdr";
  if (starts("\x76\x2f\x31\x01", 4)) return ".exr";
  if (starts("PF", 2) || starts("Pf", 2)) return ".pfm";
  static const char* const kAll[] = {".png", ".hdr", ".exr", ".pfm"};
  return kAll[size == 0 ? 0 : data[0] % 4];
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  candela::fuzz::init();
  // CANDELA_FUZZ_WRITE_SEED=FILE.exr writes a 2x2 image to FILE and exits (fuzz/make_corpus.py).
  if (const char* seed = std::getenv("CANDELA_FUZZ_WRITE_SEED")) {
    candela::Image image(2, 2);
    image.set(0, 0, candela::Color(0.5, 0.25, 1.0));
    image.set(1, 1, candela::Color(2.0, 0.0, 0.125));
    candela::write_image(seed, image);
    std::exit(0);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace candela;
  const std::string path =
      fuzz::write_temp(std::string("fuzz") + extension_for(data, size), data, size);
  return fuzz::guarded([&] {
    read_image(path);
    Scene scene = load_scene_from_string(
        fuzz::small_scene("", R"({"type": "image", "file": ")" + path + R"("})"),
        fuzz::temp_dir() + "/scene.json");
    fuzz::render_tiny(scene);
  });
}
