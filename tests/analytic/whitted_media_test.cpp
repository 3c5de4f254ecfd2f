// `whitted` with participating media (integrators/whitted.h; no in-scattering): every segment is
// attenuated by Beer-Lambert, exp(-sigma_t d), and each light's direct term by the shadow ray's
// transmittance. A floor and a wall in a global homogeneous medium under one point light (no
// ambient, unclamped): each pixel is the render without the medium times
// exp(-sigma_t (|p - eye| + |light - p|)), per channel (chromatic sigma_t).
#include <gtest/gtest.h>

#include <cmath>

#include "candela/camera/camera.h"
#include "candela/geometry/accel.h"
#include "render_util.h"

namespace candela {
namespace {

using test::render_json;
using test::Rendered;

std::string media_scene(bool with_medium) {
  return std::string(R"({
  "camera": {"position": [0, 1.2, 4], "look_at": [0, 0.6, 0], "fov": 45, "resolution": [24, 18]},
  "render": {"integrator": "whitted", "spp": 1,
             "whitted": {"clamp": false, "shadows": true, "area_samples": 1}},
  "ambient": 0,)") +
         (with_medium ? R"(
  "media": {"haze": {"type": "homogeneous", "sigma_a": [0.05, 0.1, 0.2], "sigma_s": [0.1, 0.05, 0.0]}},
  "medium": "haze",)"
                      : "") +
         R"(
  "materials": {"white": {"type": "diffuse", "albedo": [0.7, 0.7, 0.7]}},
  "lights": [{"type": "point", "position": [0.8, 2.5, 1.5], "intensity": [4, 4, 4],
              "attenuation": [1, 0, 0]}],
  "shapes": [
    {"type": "quad", "vertices": [[-4, 0, -3], [-4, 0, 3], [4, 0, 3], [4, 0, -3]], "material": "white"},
    {"type": "quad", "vertices": [[-4, 0, -3], [4, 0, -3], [4, 4, -3], [-4, 4, -3]], "material": "white"}]
})";
}

TEST(WhittedMedia, HomogeneousMediumIsBeerLambertAlongTheEyeAndShadowSegments) {
  const Rendered with = render_json(media_scene(true));
  const Rendered without = render_json(media_scene(false));
  const Scene& scene = *with.scene;
  const Accel accel(scene);
  const Camera camera(scene.camera);
  const Color sigma_t(0.15, 0.15, 0.2);
  const Vec3 eye(0, 1.2, 4), light(0.8, 2.5, 1.5);
  double worst = 0.0, t_min = 1.0;
  int compared = 0;
  for (int y = 0; y < 18; ++y)
    for (int x = 0; x < 24; ++x) {
      const auto hit = accel.intersect(camera.generate_ray(x + 0.5, y + 0.5));
      if (!hit) {  // escaping through an unbounded medium: no light reaches the eye
        EXPECT_EQ(with.film().pixel(x, y), Color(0.0));
        continue;
      }
      const double d = glm::length(hit->p - eye) + glm::length(light - hit->p);
      const Color plain = without.film().pixel(x, y);
      for (int c = 0; c < 3; ++c) {
        const double T = std::exp(-sigma_t[c] * d);
        t_min = std::min(t_min, T);
        const double expected = plain[c] * T;
        worst = std::max(
            worst, std::abs(with.film().pixel(x, y)[c] - expected) / std::max(1e-3, expected));
      }
      ++compared;
    }
  std::printf("%d pixels, transmittance down to %.3f, largest relative error %.3g\n", compared,
              t_min, worst);
  EXPECT_GT(compared, 300);
  EXPECT_LT(t_min, 0.1);
  // The shadow ray leaves the surface offset along the normal and stops short of the light
  // (geometry/ray.h's epsilons, about 1e-4 units), so its length differs from |light - p| by
  // that much: sigma_t 1e-4 relative at most.
  EXPECT_LE(worst, 1e-4);
}

TEST(WhittedMedia, VacuumMediumRendersBitIdentically) {
  std::string vacuum = media_scene(true);
  vacuum.replace(vacuum.find(R"("sigma_a": [0.05, 0.1, 0.2], "sigma_s": [0.1, 0.05, 0.0])"),
                 std::string(R"("sigma_a": [0.05, 0.1, 0.2], "sigma_s": [0.1, 0.05, 0.0])").size(),
                 R"("sigma_a": 0, "sigma_s": 0)");
  const Rendered a = render_json(vacuum);
  const Rendered b = render_json(media_scene(false));
  for (int y = 0; y < 18; ++y)
    for (int x = 0; x < 24; ++x) ASSERT_EQ(a.film().pixel(x, y), b.film().pixel(x, y));
}

}  // namespace
}  // namespace candela
