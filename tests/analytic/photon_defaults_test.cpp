// Issue 18: `photon` at its default settings (only the integrator named, as `-i photon` does;
// the photon count is then chosen from the image, photon.cpp automatic_photon_count: 1M at this
// size) on Bitterli's Cornell box and scenes/cornell_box.json at 32 x 32, against Tungsten's
// reference render (box-downsampled) and candela's long `path` references
// (tests/data/reference/): image mean within 1 %, every 4 x 4 and 8 x 8 block within 2 %, each
// + 5 standard errors (defaults_accuracy.h). And the same image on 1 and 2 threads.
#include <gtest/gtest.h>

#include <memory>

#include "candela/core/log.h"
#include "candela/core/parallel.h"
#include "candela/integrators/settings_schema.h"
#include "defaults_accuracy.h"

namespace candela::test {
namespace {

const std::string kCornellBox = std::string(CANDELA_SOURCE_DIR) + "/scenes/cornell_box.json";
const std::string kReferences = std::string(CANDELA_SOURCE_DIR) + "/tests/data/reference";

ReferenceComparison photon_at_defaults(const std::string& scene, const std::string& reference) {
  set_log_level(LogLevel::kWarning);
  ReferenceComparison c = render_at_defaults(scene, "photon", 32, reference);
  set_log_level(LogLevel::kInfo);
  return c;
}

TEST(PhotonDefaults, BitterliCornellBoxMatchesTungstensReference) {
  if (!std::filesystem::exists(kTungstenReference)) GTEST_SKIP() << "no Bitterli Cornell box";
  expect_within_default_bound(
      photon_at_defaults(kBitterliFolder + "/tungsten_scene.json", kTungstenReference));
}

TEST(PhotonDefaults, CornellBoxJsonMatchesTungstensReference) {
  if (!std::filesystem::exists(kTungstenReference)) GTEST_SKIP() << "no Bitterli Cornell box";
  expect_within_default_bound(photon_at_defaults(kCornellBox, kTungstenReference));
}

TEST(PhotonDefaults, CornellBoxJsonMatchesItsLongPathReference) {
  expect_within_default_bound(
      photon_at_defaults(kCornellBox, kReferences + "/cornell_box_path_128.exr"));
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
