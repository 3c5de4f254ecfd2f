// `gl` lights the walls of an OBJ whose emissive panel is in the same mesh (Morgan McGuire's
// Cornell box layout; tests/data/obj/cornell_one.obj), as `local` does: only the panel's own
// faces are drawn without its stand-in light (gl_geometry.cpp). Per fragment, gl matches local
// (model opengl) to 2/255 away from the edges between faces (gl_parity_test.cpp's tolerance).
#include <gtest/gtest.h>

#include <cstdio>

#include "candela/lights/local_lights.h"
#include "gl_test_util.h"

namespace candela {
namespace {

using gltest::centre_hits;
using gltest::max_difference;
using gltest::near_change;
using gltest::render;

Scene cornell_scene(const std::string& files, bool per_pixel) {
  const std::string dir = CANDELA_SOURCE_DIR "/tests/data/obj/";
  std::string shapes;
  for (const char* f : {"cornell_one.obj", "cornell_walls.obj", "cornell_light.obj"})
    if (files.find(f) != std::string::npos)
      shapes +=
          std::string(shapes.empty() ? "" : ", ") + R"({"type": "obj", "file": ")" + f + R"("})";
  const std::string json = R"({
    "camera": {"position": [0, 1, 3.4], "look_at": [0, 1, 0], "fov": 45, "resolution": [64, 64]},
    "render": {"spp": 1, "gl": {"per_pixel": )" +
                           std::string(per_pixel ? "true" : "false") + R"(}},
    "ambient": 0,
    "shapes": [)" + shapes +
                           "]}";
  return load_scene_from_string(json, dir + "gl_test.json");
}

TEST(GlNativeEmitter, OneObjCornellBoxIsLitAndMatchesLocal) {
  const Scene scene = cornell_scene("cornell_one.obj", true);
  const Accel accel(scene);
  const auto hits = centre_hits(scene, accel);
  // Faces of the one mesh: two triangles per quad face; pixels next to a change are left out.
  const auto edges = near_change(64, 64, [&](int x, int y) {
    const auto& h = hits[static_cast<size_t>(y) * 64 + x];
    return h ? static_cast<long>(h->primitive / 2) : -1L;
  });
  const auto gl = render(scene, "gl");
  const auto local = render(scene, "local");
  const auto d = max_difference(*gl, *local, [&](int x, int y) {
    return hits[static_cast<size_t>(y) * 64 + x].has_value() && !edges[y * 64 + x];
  });
  std::printf("one-OBJ Cornell box, gl vs local: %d pixels compared, max %.3f/255\n", d.compared,
              d.max_255);
  EXPECT_GT(d.compared, 1000);
  EXPECT_LE(d.max_255, 2.0);
  // The floor in front of the panel's foot is lit (it was black when the panel's light skipped
  // its whole shape): k_d I cos(theta_l) cos(theta_i) / d^2 = 0.5 * 1 * ... > 0.1.
  EXPECT_GT(gl->pixel(32, 58).r, 0.1);
  // Fixed function too (per vertex, Gouraud: the floor's four corners, each 2.06 from the panel,
  // get 0.5 * 0.728^2 / 4.25 = 0.062; only lit, not compared).
  EXPECT_GT(render(cornell_scene("cornell_one.obj", false), "gl")->pixel(32, 58).r, 0.03);
}

TEST(GlNativeEmitter, OneObjEqualsTheSplitBox) {
  const auto joined = render(cornell_scene("cornell_one.obj", true), "gl");
  const auto split = render(cornell_scene("cornell_walls.obj cornell_light.obj", true), "gl");
  int differing = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x)
      if (joined->pixel(x, y) != split->pixel(x, y)) ++differing;
  EXPECT_EQ(differing, 0);
}

}  // namespace
}  // namespace candela
