// The environment convention of lights/environment.h: +y up, image centre looking along -z.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "candela/core/error.h"
#include "candela/core/rng.h"
#include "candela/core/sampling.h"
#include "candela/image/image_io.h"
#include "candela/lights/environment.h"

namespace candela {
namespace {

TEST(Environment, EquirectRoundTripAndAxes) {
  Pcg32 rng(1, 1);
  for (int i = 0; i < 10000; ++i) {
    const Vec3 d = sample_uniform_sphere(Vec2(rng.next_double(), rng.next_double()));
    const Vec3 back = equirect_to_direction(direction_to_equirect(d));
    ASSERT_NEAR(glm::length(back - d), 0.0, 1e-12);
  }
  EXPECT_NEAR(direction_to_equirect(Vec3(0, 0, -1)).x, 0.5, 1e-15);
  EXPECT_NEAR(direction_to_equirect(Vec3(1, 0, 0)).x, 0.75, 1e-15);
  EXPECT_NEAR(direction_to_equirect(Vec3(0, 1, 0)).y, 0.0, 1e-15);
  EXPECT_NEAR(direction_to_equirect(Vec3(0, -1, 0)).y, 1.0, 1e-15);
}

TEST(Environment, ConstantAndImageRadianceAtPixelCentres) {
  const auto path = std::filesystem::temp_directory_path() / "candela_env_test.pfm";
  Image img(4, 2);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) img.set(x, y, Color(x + 1, y + 1, 10 * x + y));
  write_image(path.string(), img);
  Scene scene;
  scene.lights.push_back(EnvironmentLight{Color(0.5), ""});
  scene.lights.push_back(EnvironmentLight{Color(2.0), path.string()});
  const Environment env(scene);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) {
      const Vec3 d = equirect_to_direction(Vec2((x + 0.5) / 4, (y + 0.5) / 2));
      const Color L = env.radiance(d);
      EXPECT_NEAR(L.r, 0.5 + 2.0 * (x + 1), 1e-6);
      EXPECT_NEAR(L.g, 0.5 + 2.0 * (y + 1), 1e-6);
      EXPECT_NEAR(L.b, 0.5 + 2.0 * (10 * x + y), 1e-5);
    }
  // Halfway between two columns: the mean of both (bilinear), wrapping around at u = 0.
  const Color wrap = env.radiance(equirect_to_direction(Vec2(0.0, 0.25)));
  EXPECT_NEAR(wrap.r, 0.5 + 2.0 * (1 + 4) / 2.0, 1e-6);
  std::filesystem::remove(path);
}

// Issue 17: a NaN texel or one whose radiance passes the format's 1e20 limit is an error naming
// the file and the texel, not NaN in every pixel.
TEST(Environment, NonFiniteOrHugeTexelsAreRefused) {
  const auto path = std::filesystem::temp_directory_path() / "candela_env_bad_texel_test.pfm";
  const auto error_of = [&](double value, double scale) {
    Image img(4, 2);
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 4; ++x) img.set(x, y, Color(1.0));
    img.set(2, 1, Color(1.0, value, 1.0));
    write_image(path.string(), img);
    Scene scene;
    scene.lights.push_back(EnvironmentLight{Color(scale), path.string()});
    try {
      const Environment env(scene);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error_of(std::nan(""), 1.0).find("texel (2, 1) channel 1 is nan"), std::string::npos);
  EXPECT_NE(error_of(1e15, 1e6).find("above the radiance limit 1e+20"), std::string::npos);
  EXPECT_EQ(error_of(1e15, 1e4), "");  // 1e19: inside the limit
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace candela
