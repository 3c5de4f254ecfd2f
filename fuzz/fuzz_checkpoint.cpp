// libFuzzer target: checkpoints (render/checkpoint.h) through render_scene's resume (the CLI's
// `--resume`): a fixed 8x8 scene, the input as its checkpoint file.
// CANDELA_FUZZ_WRITE_SEED=FILE writes a valid checkpoint of that scene to FILE and exits (the
// seed of fuzz/corpus/checkpoint/).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "candela/core/render_control.h"
#include "candela/job/render_job.h"
#include "candela/render/checkpoint.h"
#include "candela/scene/scene_json.h"
#include "fuzz_common.h"

namespace {

candela::Scene base_scene() {
  candela::Scene scene = candela::load_scene_from_string(
      candela::fuzz::small_scene(
          R"({"type": "sphere", "center": [0, 0, 0], "radius": 0.5, "material": "floor"})"),
      "fuzz_checkpoint.json");
  scene.path.clear();  // the fingerprint's scene hash is 0: seeds stay valid
  scene.render.max_depth = 3;
  return scene;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  candela::fuzz::init();
  if (const char* seed = std::getenv("CANDELA_FUZZ_WRITE_SEED")) {
    candela::Scene scene = base_scene();
    candela::RenderControl control;
    control.spp = 1;
    const candela::RenderResult r = candela::render_scene(scene, control);
    candela::write_checkpoint(seed, scene, 2, *r.film);
    std::exit(0);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace candela;
  const std::string path = fuzz::write_temp("fuzz.checkpoint", data, size);
  return fuzz::guarded([&] {
    Scene scene = base_scene();
    RenderControl control;
    control.threads = 1;
    control.spp = 2;
    control.time_budget_s = 5.0;
    render_scene(scene, control, path);
  });
}
