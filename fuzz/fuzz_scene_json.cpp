// libFuzzer target: candela's JSON scene format (scene/scene_json.h), then an 8x8 render.
#include <cstddef>
#include <cstdint>
#include <string>

#include "candela/scene/scene_json.h"
#include "fuzz_common.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  candela::fuzz::init();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  return candela::fuzz::guarded([&] {
    // Relative "file" names resolve against the folder of the scenes they were seeded from.
    candela::Scene scene =
        candela::load_scene_from_string(text, CANDELA_SOURCE_DIR "/scenes/fuzz.json");
    candela::fuzz::render_tiny(scene);
  });
}
