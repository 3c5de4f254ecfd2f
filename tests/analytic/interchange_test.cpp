// Interchange (issue 14, DESIGN.md section 6): `candela convert` round trips bit for bit, and
// Bitterli's Cornell box imported from pbrt-v4 and from Tungsten renders the same with every
// integrator.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "candela/scene/convert_scene.h"
#include "render_util.h"

namespace candela::test {
namespace {

namespace fs = std::filesystem;

const std::string kBitterli = std::string(CANDELA_SHARED_DIR) + "/verify/cornell/bitterli_cc0/";

std::unique_ptr<Scene> small(const std::string& path, int size) {
  auto scene = std::make_unique<Scene>(load_scene(path));
  scene->camera.width = size;
  scene->camera.height = size;
  return scene;
}

const std::vector<std::string> kIntegrators = {"local",  "whitted", "path",
                                               "photon", "sppm",    "radiosity"};

// Small settings for the costly integrators: each test compares two renders by one algorithm, so
// coarse settings serve as well as the defaults.
std::vector<std::string> quick_settings(const std::string& integrator) {
  if (integrator == "photon") return {"photon.count=20000", "photon.caustic_count=20000"};
  if (integrator == "radiosity") return {"radiosity.patches=200"};
  return {};
}

// Rendering the converted file equals rendering the original, pixel for pixel and bit for bit.
void expect_round_trip(const std::string& input, const std::vector<std::string>& integrators) {
  const fs::path folder = fs::temp_directory_path() / "candela_convert_test";
  fs::create_directories(folder);
  const std::string out = (folder / (fs::path(input).stem().string() + "_converted.json")).string();
  const ConvertResult converted = convert_scene(input, out);
  std::printf("%s (%s): %zu meshes written, %zu notes\n", input.c_str(), converted.format.c_str(),
              converted.meshes.size(), converted.notes.size());
  for (const std::string& integrator : integrators) {
    const Rendered a = render(small(input, 24), integrator, 4, quick_settings(integrator));
    const Rendered b = render(small(out, 24), integrator, 4, quick_settings(integrator));
    ASSERT_EQ(a.film().width(), b.film().width());
    int differing = 0;
    for (int y = 0; y < a.film().height(); ++y)
      for (int x = 0; x < a.film().width(); ++x)
        differing += !(a.film().pixel(x, y) == b.film().pixel(x, y));
    EXPECT_EQ(differing, 0) << input << " with " << integrator;
  }
}

TEST(Convert, NativeSceneRoundTripsBitForBit) {
  expect_round_trip(std::string(CANDELA_SOURCE_DIR) + "/scenes/cornell_box.json", {"path"});
}

TEST(Convert, PbrtCornellRoundTripsBitForBit) {
  expect_round_trip(kBitterli + "pbrt-v4_scene.pbrt", kIntegrators);
}

TEST(Convert, TungstenCornellRoundTripsBitForBit) {
  expect_round_trip(kBitterli + "tungsten_scene.json", kIntegrators);
}

// sppm's film holds one estimate per pixel (its variance is not a sample variance: issue 18), so
// its standard errors come from batch means: the mean of `batches` renders with different seeds,
// and the spread of the batches.
void expect_sppm_agreement(const std::string& a_path, const std::string& b_path) {
  constexpr int kBatches = 4, kPasses = 8, kSize = 32, kBlock = 8;
  constexpr int kBlocks = kSize / kBlock;
  // [scene][block][channel] sums and sums of squares over the batches.
  double sum[2][kBlocks * kBlocks][3] = {}, sum2[2][kBlocks * kBlocks][3] = {};
  for (int scene = 0; scene < 2; ++scene)
    for (int batch = 0; batch < kBatches; ++batch) {
      auto s = small(scene == 0 ? a_path : b_path, kSize);
      s->render.seed = static_cast<uint64_t>(100 + batch);
      const Rendered r = render(std::move(s), "sppm", kPasses);
      for (int b = 0; b < kBlocks * kBlocks; ++b) {
        const int bx = (b % kBlocks) * kBlock, by = (b / kBlocks) * kBlock;
        const RegionEstimate e = region_estimate(r.film(), bx, by, bx + kBlock, by + kBlock);
        for (int c = 0; c < 3; ++c) {
          sum[scene][b][c] += e.mean[c];
          sum2[scene][b][c] += e.mean[c] * e.mean[c];
        }
      }
    }
  double worst = 0.0;
  for (int b = 0; b < kBlocks * kBlocks; ++b)
    for (int c = 0; c < 3; ++c) {
      double mean[2], var_of_mean[2];
      for (int k = 0; k < 2; ++k) {
        mean[k] = sum[k][b][c] / kBatches;
        var_of_mean[k] = std::max(0.0, (sum2[k][b][c] / kBatches - mean[k] * mean[k]) * kBatches /
                                           (kBatches - 1)) /
                         kBatches;
      }
      const double se = std::sqrt(var_of_mean[0] + var_of_mean[1]);
      EXPECT_NEAR(mean[1], mean[0], 0.03 * mean[0] + 5.0 * se)
          << "sppm block " << b << " channel " << c;
      if (mean[0] > 0) worst = std::max(worst, std::abs(mean[1] / mean[0] - 1));
    }
  std::printf("sppm: largest block difference %.2f %% (%d batches of %d passes)\n", 100 * worst,
              kBatches, kPasses);
}

// The two imports describe the same box: every integrator gives the same picture of both, within
// the agreement bound of render_util.h (mean 1 %, 8 x 8 blocks 3 %, each + 5 SE). local and
// whitted take 9 stratified samples per pixel: with one ray through each pixel centre of this
// symmetric view, some centres fall exactly on an edge where two walls meet, and which wall such a
// ray hits depends on the last bit of the vertices (the two files round them differently).
TEST(Interchange, PbrtAndTungstenCornellAgreeWithEveryIntegrator) {
  for (const std::string& integrator : kIntegrators) {
    if (integrator == "sppm") {
      expect_sppm_agreement(kBitterli + "tungsten_scene.json", kBitterli + "pbrt-v4_scene.pbrt");
      continue;
    }
    const int spp = integrator == "local" || integrator == "whitted" ? 9 : 64;
    const auto sets = quick_settings(integrator);
    const Rendered pbrt =
        render(small(kBitterli + "pbrt-v4_scene.pbrt", 32), integrator, spp, sets);
    const Rendered tungsten =
        render(small(kBitterli + "tungsten_scene.json", 32), integrator, spp, sets);
    expect_agreement(tungsten.film(), pbrt.film(), integrator.c_str());
  }
}

}  // namespace
}  // namespace candela::test
