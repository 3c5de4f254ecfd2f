// sppm's standard error (the spread of its passes' estimates, sppm.h) covers its actual error:
// an isotropic point light I at the centre of a diffuse sphere of radius r and albedo rho, seen
// from the centre, is L = rho I / (pi r^2 (1 - rho)) everywhere (FORMULAS.md section 5). The
// irradiance on the sphere is uniform and a ball of radius R about a point of the sphere cuts
// exactly pi R^2 of its surface (Archimedes' cap area 2 pi r h with R^2 = 2 r h), so the density
// estimate has no smoothing bias here: the error is the noise alone. With 10 seeds, the error of
// the image mean and of each 8 x 8 block exceeds 3 SE at most once, and the measured scatter
// agrees with the reported SE within a factor of 2 (the SE is neither too small nor absurd).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

#include "../unit/reference_image_util.h"
#include "candela/core/log.h"
#include "candela/job/render_job.h"
#include "candela/scene/load_scene.h"
#include "render_util.h"

namespace candela {
namespace {

using test::region_estimate;
using test::RegionEstimate;
using test::render_json;

constexpr double kIntensity = 1.0, kRho = 0.5;
const double kExpected = kRho * kIntensity / (kPi * (1.0 - kRho));  // r = 1: 0.318310

std::string lit_sphere(uint64_t seed) {
  return fmt::format(R"({{
    "camera": {{"position": [0, 0, 0], "look_at": [1, 0.3, -1], "fov": 70, "resolution": [32, 32]}},
    "render": {{"integrator": "sppm", "spp": 16, "seed": {seed},
                "sppm": {{"photons": 4000, "radius": 0.05}}}},
    "materials": {{"m": {{"type": "diffuse", "albedo": [{rho}, {rho}, {rho}]}}}},
    "lights": [{{"type": "point", "position": [0, 0, 0], "intensity": [{i}, {i}, {i}]}}],
    "shapes": [{{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"}}]}})",
                     fmt::arg("seed", seed), fmt::arg("rho", kRho), fmt::arg("i", kIntensity));
}

// Film::set_pixel with a variance (added for sppm): pixel() and pixel_variance() return what was
// set, for count >= 2; one sample has variance 0 as for add_sample.
TEST(SppmStandardError, FilmKeepsTheVarianceItWasGiven) {
  Film film(2, 1);
  film.set_pixel(0, 0, Color(0.5, 2.0, 0.0), 64, Color(1e-4, 3e-2, 0.0));
  film.set_pixel(1, 0, Color(0.5), 1, Color(1.0));
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(film.pixel(0, 0)[c], Color(0.5, 2.0, 0.0)[c], 1e-15);
    EXPECT_NEAR(film.pixel_variance(0, 0)[c], Color(1e-4, 3e-2, 0.0)[c], 1e-15);
    EXPECT_EQ(film.pixel_variance(1, 0)[c], 0.0);
  }
}

TEST(SppmStandardError, CoversTheErrorInALitSphere) {
  set_log_level(LogLevel::kWarning);
  constexpr int kSeeds = 10, kBlock = 8, kSize = 32;
  constexpr int kBlocks = (kSize / kBlock) * (kSize / kBlock);
  std::vector<double> means;
  double mean_se = 0.0, block_z2 = 0.0;
  int mean_misses = 0;
  std::vector<int> block_misses(kBlocks, 0);
  for (int seed = 0; seed < kSeeds; ++seed) {
    const auto r = render_json(lit_sphere(1000 + seed));
    const RegionEstimate image = region_estimate(r.film(), 0, 0, kSize, kSize);
    ASSERT_GT(image.standard_error.r, 0.0) << "sppm reports a standard error of 0";
    const double z = (image.mean.r - kExpected) / image.standard_error.r;
    std::printf("seed %d: image mean %.6f (expected %.6f), SE %.6f, z %+.2f\n", seed, image.mean.r,
                kExpected, image.standard_error.r, z);
    means.push_back(image.mean.r);
    mean_se += image.standard_error.r / kSeeds;
    if (std::abs(z) > 3.0) ++mean_misses;
    for (int b = 0; b < kBlocks; ++b) {
      const int x0 = (b % (kSize / kBlock)) * kBlock, y0 = (b / (kSize / kBlock)) * kBlock;
      const RegionEstimate e = region_estimate(r.film(), x0, y0, x0 + kBlock, y0 + kBlock);
      const double zb = (e.mean.r - kExpected) / e.standard_error.r;
      block_z2 += zb * zb / (kSeeds * kBlocks);
      if (std::abs(zb) > 3.0) ++block_misses[b];
    }
  }
  double mean = 0.0, scatter = 0.0;
  for (double m : means) mean += m / kSeeds;
  for (double m : means) scatter += (m - mean) * (m - mean) / (kSeeds - 1);
  scatter = std::sqrt(scatter);
  std::printf(
      "image mean: scatter of the %d estimates %.6f, mean reported SE %.6f (ratio %.2f); "
      "RMS of block errors / SE %.2f\n",
      kSeeds, scatter, mean_se, scatter / mean_se, std::sqrt(block_z2));
  EXPECT_LE(mean_misses, 1) << "image mean outside 3 SE";
  for (int b = 0; b < kBlocks; ++b) EXPECT_LE(block_misses[b], 1) << "block " << b;
  EXPECT_GT(scatter / mean_se, 0.5);
  EXPECT_LT(scatter / mean_se, 2.0);
  EXPECT_GT(std::sqrt(block_z2), 0.5);
  EXPECT_LT(std::sqrt(block_z2), 2.0);
  set_log_level(LogLevel::kInfo);
}

}  // namespace
}  // namespace candela

namespace candela {
namespace {

// Exploration (disabled: about 6 s per seed at 32^2), for docs/INTEGRATORS.md: over seeds, the
// scatter of Bitterli's Cornell box's image mean and 8 x 8 / 4 x 4 block means against the
// reported SE, and the error of the seeds' mean against Tungsten's reference, at default
// settings. Environment: SEEDS (10), SIZE (32), PASSES, PHOTONS, INTEGRATOR (sppm).
//   build/tests/sppm_standard_error_test --gtest_also_run_disabled_tests --gtest_filter='*Cornell*'
TEST(SppmStandardError, DISABLED_CornellScatterAgainstReportedSe) {
  set_log_level(LogLevel::kWarning);
  const int seeds = std::getenv("SEEDS") ? std::atoi(std::getenv("SEEDS")) : 10;
  const int size = std::getenv("SIZE") ? std::atoi(std::getenv("SIZE")) : 32;
  std::vector<std::vector<double>> means;  // per region: per seed
  std::vector<double> se_sum;
  std::vector<int> sizes;
  std::vector<double> refs;
  const Image reference =
      test::load_reference(std::string(CANDELA_SHARED_DIR) +
                               "/verify/cornell/bitterli_cc0/cornell-box_TungstenRender.exr",
                           size, size);
  for (int seed = 0; seed < seeds; ++seed) {
    auto scene = std::make_unique<Scene>(load_scene(
        std::string(CANDELA_SHARED_DIR) + "/verify/cornell/bitterli_cc0/tungsten_scene.json"));
    scene->camera.width = scene->camera.height = size;
    scene->render.integrator = std::getenv("INTEGRATOR") ? std::getenv("INTEGRATOR") : "sppm";
    scene->render.seed = 100 + seed;
    if (std::getenv("PHOTONS"))
      apply_setting_override(*scene, std::string("sppm.photons=") + std::getenv("PHOTONS"));
    RenderControl control;
    if (std::getenv("PASSES")) control.spp = std::atoi(std::getenv("PASSES"));
    const RenderResult result = render_scene(*scene, control);
    size_t k = 0;
    for (const int block : {size, 8, 4})
      for (int y = 0; y < size; y += block)
        for (int x = 0; x < size; x += block)
          for (int c = 0; c < 3; ++c, ++k) {
            const RegionEstimate e = region_estimate(*result.film, x, y, x + block, y + block);
            if (means.size() <= k) {
              means.emplace_back();
              se_sum.push_back(0.0);
              sizes.push_back(block);
              double ref = 0;
              for (int j = y; j < y + block; ++j)
                for (int i = x; i < x + block; ++i) ref += reference.at(i, j)[c] / (block * block);
              refs.push_back(ref);
            }
            means[k].push_back(e.mean[c]);
            se_sum[k] += e.standard_error[c] / seeds;
          }
  }
  for (const int block : {size, 8, 4}) {
    std::vector<double> ratios;
    double worst_bias = 0, worst_z = 0;
    size_t worst_k = 0;
    for (size_t k = 0; k < means.size(); ++k) {
      if (sizes[k] != block || se_sum[k] <= 0) continue;
      double m = 0, v = 0;
      for (double x : means[k]) m += x / seeds;
      for (double x : means[k]) v += (x - m) * (x - m) / (seeds - 1);
      ratios.push_back(std::sqrt(v) / se_sum[k]);
      const double bias = (m - refs[k]) / refs[k];
      if (std::abs(bias) > std::abs(worst_bias)) {
        worst_bias = bias;
        worst_z = (m - refs[k]) / (std::sqrt(v / seeds));
        worst_k = k;
      }
    }
    std::printf(
        "%dx%d regions: largest error of the %d-seed mean %+.2f %% (z %+.1f from the "
        "scatter) at region %zu\n",
        block, block, seeds, 100 * worst_bias, worst_z, worst_k);
    std::sort(ratios.begin(), ratios.end());
    double rms = 0;
    for (double r : ratios) rms += r * r / ratios.size();
    std::printf("%dx%d regions: scatter / mean SE: RMS %.2f, min %.2f, median %.2f, max %.2f\n",
                block, block, std::sqrt(rms), ratios.front(), ratios[ratios.size() / 2],
                ratios.back());
  }
  set_log_level(LogLevel::kInfo);
}

}  // namespace
}  // namespace candela
