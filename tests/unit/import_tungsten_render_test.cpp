// Imported Tungsten scenes rendered against candela scenes written by hand with the same content:
// a quad light given by its "power" (radiance = power / (pi A), Tungsten's Quad.cpp and
// Primitive.cpp) over a diffuse floor, within 5 standard errors per 4 x 4 block with independent
// seeds; and the camera's handedness (an asymmetric scene keeps its left on the left).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "candela/job/render_job.h"
#include "import_tungsten_test_util.h"

namespace candela::test {
namespace {

std::unique_ptr<Film> render(const Scene& scene_in, uint64_t seed, int spp) {
  auto scene = std::make_unique<Scene>(scene_in);
  scene->render.integrator = "path";
  scene->render.seed = seed;
  RenderControl control;
  control.spp = spp;
  return std::move(render_scene(*scene, control).film);
}

// A floor [-1, 1]^2 at y = 0 (albedo 0.5) under a 0.5 x 0.25 light at y = 1 facing down with
// power 3 W per channel: L = 3 / (pi 0.125). Camera above, looking down at the floor.
TEST(ImportTungstenRender, PowerEmitterMatchesTheHandWrittenCandelaScene) {
  const std::string tungsten = R"({
    "bsdfs": [{"name": "floor", "type": "lambert", "albedo": 0.5}],
    "primitives": [
      {"type": "quad", "bsdf": "floor", "transform": {"scale": [2, 1, 2]}},
      {"type": "quad", "bsdf": {"type": "null"}, "power": 3,
       "transform": {"position": [0, 1, 0], "scale": [0.5, 1, 0.25], "rotation": [180, 0, 0]}}],
    "camera": {"type": "pinhole", "fov": 70, "resolution": [32, 32], "reconstruction_filter": "box",
               "transform": {"position": [0, 2.5, 0], "look_at": [0, 0, 0], "up": [0, 0, -1]}},
    "integrator": {"type": "path_tracer", "max_bounces": 4}, "renderer": {"spp": 64}})";
  const double L = 3.0 / (kPi * 0.5 * 0.25);
  const std::string candela = R"({
    "camera": {"position": [0, 2.5, 0], "look_at": [0, 0, 0], "up": [0, 0, -1], "fov": 70,
               "resolution": [32, 32]},
    "render": {"integrator": "path", "spp": 64, "max_depth": 3},
    "materials": {"floor": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]},
                  "lamp": {"type": "diffuse", "albedo": [0, 0, 0], "emission": [)" +
                              std::to_string(L) + "," + std::to_string(L) + "," +
                              std::to_string(L) + R"(]}},
    "shapes": [
      {"type": "quad", "vertices": [[-1, 0, -1], [-1, 0, 1], [1, 0, 1], [1, 0, -1]], "material": "floor"},
      {"type": "quad", "vertices": [[-0.25, 1, -0.125], [0.25, 1, -0.125], [0.25, 1, 0.125],
                                    [-0.25, 1, 0.125]], "material": "lamp"}]})";
  const Scene imported = load_scene(write_tungsten_file("power.json", tungsten));
  const Scene hand = load_scene_from_string(candela, "power_candela.json");
  EXPECT_EQ(imported.render.max_depth, hand.render.max_depth);
  const auto a = render(imported, 1, 256), b = render(hand, 2, 256);
  double worst = 0.0;
  Color mean_a(0.0), mean_b(0.0);
  for (int by = 0; by < 32; by += 4)
    for (int bx = 0; bx < 32; bx += 4) {
      Color ma(0.0), mb(0.0), var(0.0);
      for (int y = by; y < by + 4; ++y)
        for (int x = bx; x < bx + 4; ++x) {
          ma += a->pixel(x, y), mb += b->pixel(x, y);
          var += a->pixel_variance(x, y) + b->pixel_variance(x, y);
        }
      mean_a += ma, mean_b += mb;
      for (int c = 0; c < 3; ++c) {
        const double se = std::sqrt(var[c]) / 16.0, d = std::abs(ma[c] - mb[c]) / 16.0;
        EXPECT_LE(d, 5.0 * se + 1e-12) << "block " << bx << "," << by << " channel " << c;
        if (se > 0) worst = std::max(worst, d / se);
      }
    }
  std::printf(
      "power emitter: image mean %.5f (tungsten import) vs %.5f (candela); worst 4x4 "
      "block %.2f SE\n",
      mean_a.r / 1024, mean_b.r / 1024, worst);
  EXPECT_GT(mean_b.r, 0.0);
}

// Emissive quads: red at x = -1, green at x = +1, seen from +z (red on the left of the image)
// and from -z (green on the left); each is two quads back to back, 0.02 apart.
TEST(ImportTungstenRender, CameraKeepsLeftOnTheLeft) {
  const auto scene_from = [](double z) {
    return std::string(R"({
      "primitives": [
        {"type": "quad", "emission": [1, 0, 0], "bsdf": {"type": "null"},
         "transform": {"position": [-1, 0, 0.01], "rotation": [90, 0, 0], "scale": 1.5}},
        {"type": "quad", "emission": [1, 0, 0], "bsdf": {"type": "null"},
         "transform": {"position": [-1, 0, -0.01], "rotation": [-90, 0, 0], "scale": 1.5}},
        {"type": "quad", "emission": [0, 1, 0], "bsdf": {"type": "null"},
         "transform": {"position": [1, 0, 0.01], "rotation": [90, 0, 0], "scale": 1.5}},
        {"type": "quad", "emission": [0, 1, 0], "bsdf": {"type": "null"},
         "transform": {"position": [1, 0, -0.01], "rotation": [-90, 0, 0], "scale": 1.5}}],
      "camera": {"type": "pinhole", "fov": 90, "resolution": [16, 8],
                 "transform": {"position": [0, 0, )") +
           std::to_string(z) + R"(], "look_at": [0, 0, 0], "up": [0, 1, 0]}}})";
  };
  const auto front = render(load_scene(write_tungsten_file("front.json", scene_from(3))), 0, 4);
  EXPECT_GT(front->pixel(4, 4).r, 0.5);  // the red quad (x = -1) on the left
  EXPECT_EQ(front->pixel(4, 4).g, 0.0);
  EXPECT_GT(front->pixel(11, 4).g, 0.5);
  const auto back = render(load_scene(write_tungsten_file("back.json", scene_from(-3))), 0, 4);
  EXPECT_GT(back->pixel(4, 4).g, 0.5);  // seen from behind, green is on the left
  EXPECT_GT(back->pixel(11, 4).r, 0.5);
}

}  // namespace
}  // namespace candela::test
