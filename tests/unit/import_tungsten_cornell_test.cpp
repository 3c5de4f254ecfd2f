// Acceptance test of issue 14 for the Tungsten importer: Bitterli's Cornell box in Tungsten's
// format (../shared/verify/cornell/bitterli_cc0/, CC0) loads, and `path` renders it within 1 % of
// the image mean and 3 % + 5 SE per 8 x 8 block of Tungsten's own reference render
// (cornell-box_TungstenRender.exr, 1024 x 1024, box-downsampled to 32 x 32).
//
// The reference is linear radiance: Tungsten writes its hdr_output_file from the raw colour
// buffer (OutputBuffer::save, src/core/cameras/OutputBuffer.hpp), and the camera's "filmic"
// tonemap applies to the LDR file only; the image means below agree to a fraction of a percent,
// which a tonemapped file would not.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <memory>

#include "candela/job/render_job.h"
#include "candela/scene/load_scene.h"
#include "candela/scene/scene_json.h"
#include "reference_image_util.h"

namespace candela::test {
namespace {

const std::string kFolder = std::string(CANDELA_SHARED_DIR) + "/verify/cornell/bitterli_cc0";

TEST(ImportTungstenCornell, LoadsWithTheBitterliLayout) {
  const std::string path = kFolder + "/tungsten_scene.json";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is not on this machine";
  EXPECT_EQ(detect_scene_format(path), SceneFormat::kTungsten);
  const Scene scene = load_scene(path);
  EXPECT_EQ(scene.format, "tungsten");
  EXPECT_EQ(scene.shapes.size(), 8u);  // 6 quads (walls, light) and 2 cubes
  EXPECT_EQ(scene.camera.width, 1024);
  EXPECT_EQ(scene.render.max_depth, 63);  // max_bounces 64 counts segments
  EXPECT_EQ(scene.render.spp, 64);
}

TEST(ImportTungstenCornell, PathMatchesTungstensReferenceRender) {
  const std::string path = kFolder + "/tungsten_scene.json";
  const std::string exr = kFolder + "/cornell-box_TungstenRender.exr";
  if (!std::filesystem::exists(path) || !std::filesystem::exists(exr))
    GTEST_SKIP() << "the Bitterli Cornell box is not on this machine";
  constexpr int kSize = 32;
  auto scene = std::make_unique<Scene>(load_scene(path));
  scene->camera.width = scene->camera.height = kSize;
  scene->render.integrator = "path";
  scene->render.seed = 7;
  RenderControl control;
  control.spp = 512;
  const RenderResult result = render_scene(*scene, control);

  const Image reference = load_reference(exr, kSize, kSize);
  const ReferenceComparison c =
      compare_to_reference(*result.film, reference, {0.01, 5.0}, {{8, 0.03, 5.0}, {4, 0.03, 5.0}});
  print_comparison(c, "tungsten cornell box, path 32x32 512 spp");
  EXPECT_TRUE(c.mean_ok);
  EXPECT_EQ(c.blocks[0].failures, 0) << "8x8 blocks outside 3 % + 5 SE";
  for (const RegionError& e : c.blocks[0].failed)
    ADD_FAILURE() << "block (" << e.x0 << ", " << e.y0 << ") channel " << e.channel << ": "
                  << e.render << " vs " << e.reference << " (SE " << e.standard_error << ")";
}

}  // namespace
}  // namespace candela::test
