// sppm at its default settings (only render.integrator = "sppm": default_spp passes, the
// default photons and radius) on Bitterli's Cornell box, in Tungsten's format and as
// scenes/cornell_box.json, against Tungsten's reference render (issue 18's bound): the image
// mean within 1 % and every 4 x 4 and 8 x 8 block within 2 %, each plus 5 standard errors (the
// render's own, sppm_variance.h), at 32 x 32.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "../unit/reference_image_util.h"
#include "candela/core/log.h"
#include "candela/job/render_job.h"
#include "candela/scene/load_scene.h"
#include "candela/scene/scene_json.h"

namespace candela::test {
namespace {

const std::string kFolder = std::string(CANDELA_SHARED_DIR) + "/verify/cornell/bitterli_cc0";

void expect_within_bound(const std::string& scene_path, bool drop_spp, int size, uint64_t seed,
                         const std::string& what) {
  const std::string exr = kFolder + "/cornell-box_TungstenRender.exr";
  if (!std::filesystem::exists(scene_path) || !std::filesystem::exists(exr))
    GTEST_SKIP() << "the Bitterli Cornell box is not on this machine";
  set_log_level(LogLevel::kWarning);
  auto scene = std::make_unique<Scene>(load_scene(scene_path));
  scene->camera.width = scene->camera.height = size;
  scene->render.integrator = "sppm";
  if (drop_spp) scene->render.spp.reset();
  if (seed != 0) scene->render.seed = seed;
  RenderControl control;  // spp 0: the integrator's default_spp
  const RenderResult result = render_scene(*scene, control);
  set_log_level(LogLevel::kInfo);
  const Image reference = load_reference(exr, size, size);
  const ReferenceComparison c =
      compare_to_reference(*result.film, reference, {0.01, 5.0}, {{8, 0.02, 5.0}, {4, 0.02, 5.0}});
  print_comparison(c, what);
  EXPECT_TRUE(c.mean_ok) << what << ": image mean outside 1 % + 5 SE";
  for (const BlockResult& b : c.blocks)
    for (const RegionError& e : b.failed)
      ADD_FAILURE() << what << ": " << b.tolerance.size << "x" << b.tolerance.size << " block ("
                    << e.x0 << ", " << e.y0 << ") channel " << e.channel << ": " << e.render
                    << " vs " << e.reference << " (SE " << e.standard_error << ")";
}

int size_from_env() {
  const char* s = std::getenv("CANDELA_SPPM_DEFAULTS_SIZE");
  return s ? std::atoi(s) : 32;
}
uint64_t seed_from_env() {
  const char* s = std::getenv("CANDELA_SPPM_DEFAULTS_SEED");
  return s ? std::strtoull(s, nullptr, 10) : 0;
}

TEST(SppmDefaults, TungstenCornellBoxWithinTheBound) {
  expect_within_bound(kFolder + "/tungsten_scene.json", false, size_from_env(), seed_from_env(),
                      "sppm defaults, tungsten cornell box");
}

TEST(SppmDefaults, CandelaCornellBoxWithinTheBound) {
  // The file's "spp": 1 (for `local`) is dropped, as issue 18 drops it from the file, so that
  // default_spp applies as with `-i sppm` on a scene without spp.
  expect_within_bound(std::string(CANDELA_SOURCE_DIR) + "/scenes/cornell_box.json", true,
                      size_from_env(), seed_from_env(), "sppm defaults, scenes/cornell_box.json");
}

}  // namespace
}  // namespace candela::test
