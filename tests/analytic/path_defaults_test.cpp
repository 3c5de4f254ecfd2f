// `path` at default settings (issue 18): Bitterli's Cornell box and scenes/cornell_box.json with
// only `-i path`, at 32 x 32, against Tungsten's reference render and against candela's own long
// `path` references (tests/data/reference/, 128 x 128, with variance layers).
#include <gtest/gtest.h>

#include "defaults_accuracy.h"

namespace candela::test {
namespace {

const std::string kCornellBox = std::string(CANDELA_SOURCE_DIR) + "/scenes/cornell_box.json";
const std::string kReferences = std::string(CANDELA_SOURCE_DIR) + "/tests/data/reference";

TEST(PathDefaults, BitterliCornellBoxMatchesTungstensReference) {
  if (!std::filesystem::exists(kTungstenReference)) GTEST_SKIP() << "no Bitterli Cornell box";
  expect_within_default_bound(
      render_at_defaults(kBitterliFolder + "/tungsten_scene.json", "path", 32, kTungstenReference));
}

TEST(PathDefaults, CornellBoxJsonMatchesTungstensReference) {
  if (!std::filesystem::exists(kTungstenReference)) GTEST_SKIP() << "no Bitterli Cornell box";
  expect_within_default_bound(render_at_defaults(kCornellBox, "path", 32, kTungstenReference));
}

TEST(PathDefaults, BothScenesMatchTheirLongPathReferences) {
  if (!std::filesystem::exists(kTungstenReference)) GTEST_SKIP() << "no Bitterli Cornell box";
  expect_within_default_bound(render_at_defaults(kBitterliFolder + "/tungsten_scene.json", "path",
                                                 32,
                                                 kReferences + "/bitterli_cornell_path_128.exr"));
  expect_within_default_bound(
      render_at_defaults(kCornellBox, "path", 32, kReferences + "/cornell_box_path_128.exr"));
}

}  // namespace
}  // namespace candela::test
