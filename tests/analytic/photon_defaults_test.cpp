// Issue 18: `photon` at its default settings (only the integrator named, as `-i photon` does)
// against Tungsten's reference render of Bitterli's Cornell box
// (../shared/verify/cornell/bitterli_cc0/cornell-box_TungstenRender.exr, 1024 x 1024, linear
// radiance, box-downsampled): the image mean within 1 % and every 4 x 4 and 8 x 8 block within
// 2 %, each plus 5 standard errors of the render (from its per-pixel sample variances). Two
// scenes of the same geometry: Tungsten's own file (its 64 spp apply) and scenes/cornell_box.json
// with its "spp": 1 (meant for `local`) removed, so that photon's default_spp applies. 32 x 32,
// where the automatic photon count (photon.cpp, automatic_photon_count) is its lower bound.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "../unit/reference_image_util.h"
#include "candela/core/log.h"
#include "candela/core/parallel.h"
#include "candela/integrators/settings_schema.h"
#include "candela/job/render_job.h"
#include "candela/scene/scene_json.h"

namespace candela::test {
namespace {

const std::string kFolder = std::string(CANDELA_SHARED_DIR) + "/verify/cornell/bitterli_cc0";
constexpr int kSize = 32;

void expect_within_bound(const std::string& scene_path, bool drop_spp, const std::string& what) {
  const std::string exr = kFolder + "/cornell-box_TungstenRender.exr";
  if (!std::filesystem::exists(scene_path) || !std::filesystem::exists(exr))
    GTEST_SKIP() << "the Bitterli Cornell box is not on this machine";
  set_log_level(LogLevel::kWarning);
  auto scene = std::make_unique<Scene>(load_scene(scene_path));
  scene->camera.width = scene->camera.height = kSize;
  scene->render.integrator = "photon";
  if (drop_spp) scene->render.spp.reset();
  RenderControl control;  // spp 0: the scene's, else the integrator's default
  const RenderResult result = render_scene(*scene, control);
  set_log_level(LogLevel::kInfo);
  std::printf("%s: %d spp, prepare %.2f s, render %.2f s\n", what.c_str(), result.spp,
              result.prepare_s, result.render_s);
  const Image reference = load_reference(exr, kSize, kSize);
  const ReferenceComparison c =
      compare_to_reference(*result.film, reference, {0.01, 5.0}, {{8, 0.02, 5.0}, {4, 0.02, 5.0}});
  print_comparison(c, what);
  EXPECT_TRUE(c.mean_ok) << "image mean outside 1 % + 5 SE";
  for (const BlockResult& b : c.blocks)
    for (size_t i = 0; i < std::min<size_t>(b.failed.size(), 8); ++i) {
      const RegionError& e = b.failed[i];
      ADD_FAILURE() << b.tolerance.size << "x" << b.tolerance.size << " block (" << e.x0 << ", "
                    << e.y0 << ") channel " << e.channel << ": " << e.render << " vs "
                    << e.reference << " (SE " << e.standard_error << ")";
    }
}

TEST(PhotonDefaults, TungstenCornellBoxWithinTheBound) {
  expect_within_bound(kFolder + "/tungsten_scene.json", false, "photon defaults, tungsten file");
}

TEST(PhotonDefaults, CandelaCornellBoxWithinTheBound) {
  expect_within_bound(std::string(CANDELA_SOURCE_DIR) + "/scenes/cornell_box.json", true,
                      "photon defaults, scenes/cornell_box.json");
}

// A fixed seed gives the same image on 1 and 2 threads: photon i draws from its own stream, the
// kd-trees and the irradiance cache are functions of the photons alone, and pixels are seeded
// per pixel. Short gather rays occur (the box's corners), so their continuations are covered.
TEST(PhotonDefaults, SameImageOnOneAndTwoThreads) {
  set_log_level(LogLevel::kWarning);
  std::unique_ptr<Film> films[2];
  for (int threads = 1; threads <= 2; ++threads) {
    auto scene = std::make_unique<Scene>(
        load_scene(std::string(CANDELA_SOURCE_DIR) + "/scenes/cornell_box.json"));
    scene->camera.width = scene->camera.height = 16;
    scene->render.integrator = "photon";
    scene->render.seed = 3;
    apply_setting_override(*scene, "photon.count=30000");
    RenderControl control;
    control.spp = 2;
    const ThreadLimit limit(threads);
    films[threads - 1] = render_scene(*scene, control).film;
  }
  set_log_level(LogLevel::kInfo);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x)
      for (int c = 0; c < 3; ++c)
        ASSERT_EQ(films[0]->pixel(x, y)[c], films[1]->pixel(x, y)[c]) << x << ", " << y;
}

}  // namespace
}  // namespace candela::test
