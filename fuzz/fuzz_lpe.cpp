// libFuzzer target: light path expressions (lpe/lpe.h): parse, to_string round trip, the
// automaton both ways, then an 8x8 path-traced render with the expression as an LPE layer.
#include <cstddef>
#include <cstdint>
#include <string>

#include "candela/lpe/lpe.h"
#include "candela/scene/scene_json.h"
#include "fuzz_common.h"

namespace {

const candela::Scene& base_scene() {
  static const candela::Scene scene = candela::load_scene_from_string(
      candela::fuzz::small_scene(
          R"({"type": "sphere", "center": [0, 0, 0], "radius": 0.5, "material": "floor"})"),
      "fuzz_lpe.json");
  return scene;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  candela::fuzz::init();
  base_scene();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace candela;
  const std::string text(reinterpret_cast<const char*>(data), size);
  return fuzz::guarded([&] {
    const lpe::Expression e = lpe::Expression::parse(text);
    // The round trip of lpe.h: parse(to_string()) has the same to_string().
    if (lpe::Expression::parse(e.to_string()).to_string() != e.to_string()) __builtin_trap();
    const lpe::Automaton eye(e, lpe::Automaton::Direction::kEyeToLight);
    const lpe::Automaton light(e, lpe::Automaton::Direction::kLightToEye);
    Scene scene = base_scene();
    scene.render.lpe_layers = {{"fuzz", text}};
    fuzz::render_tiny(scene);
  });
}
