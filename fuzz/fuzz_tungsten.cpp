// libFuzzer target: Tungsten JSON (scene/importers/tungsten_importer.h) through load_scene
// (scene/scene_json.h, the CLI's entry point), the input written to a per-process temporary .json
// file; then an 8x8 render.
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
  return candela::fuzz::guarded([&] {
    candela::Scene scene = candela::load_scene(candela::fuzz::write_temp("fuzz.json", data, size));
    candela::fuzz::render_tiny(scene);
  });
}
