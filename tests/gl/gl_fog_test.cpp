// `gl` with OpenGL fog (OpenGL 2.1 section 3.10; gl/gl_fog.h) against `local` (integrators/
// opengl_fog.h), 64x64, one test per fog mode:
//  - per pixel (`gl.per_pixel`): the GLSL program fogs each fragment at length(eye position),
//    `local` each pixel at its hit's eye distance: within 2/255 per channel over every covered
//    pixel away from silhouettes (gl_parity_test.cpp's rule; the scene has no spot light);
//  - fixed function: glFog with GL_NV_fog_distance's radial distance, interpolated per vertex.
//    On the finely tessellated spheres (triangles of about a pixel) Gouraud lighting and the
//    interpolated distance are within 2/255 of `local` too; the floor's two large triangles are
//    left out (there the interpolated distance and colour differ, as OpenGL's do).
// The fog is strong (the far floor is mostly fog colour) so that a wrong distance would show.
#include <gtest/gtest.h>

#include <cstdio>
#include <functional>

#include "candela/gl/gl_api.h"
#include "candela/gl/headless_context.h"
#include "candela/integrators/opengl_fog.h"
#include "gl_test_util.h"

namespace candela {
namespace {

using gltest::centre_hits;
using gltest::max_difference;
using gltest::near_change;
using gltest::render;
using gltest::scene_from;

std::string fog_scene(const std::string& fog) {
  return R"({
  "camera": {"position": [0.3, 1.4, 4.5], "look_at": [0, 0.4, -1], "fov": 45, "resolution": [64, 64]},
  "render": {"spp": 1},
  "ambient": [0.1, 0.12, 0.15],
  "fog": )" +
         fog + R"(,
  "materials": {
    "floor": {"type": "phong", "ambient": [0.2, 0.25, 0.3], "diffuse": [0.6, 0.6, 0.55],
              "specular": [0.3, 0.3, 0.3], "shininess": 12},
    "gold": {"type": "phong", "ambient": [0.2, 0.2, 0.2], "diffuse": [1, 0.8, 0],
             "specular": [1, 1, 1], "shininess": 40},
    "matte": {"type": "diffuse", "albedo": [0.2, 0.5, 0.8]}
  },
  "lights": [{"type": "point", "position": [1.5, 3, 2], "intensity": [3, 2.5, 2],
              "ambient": [0.1, 0.1, 0], "attenuation": [0.5, 0.2, 0.05]},
             {"type": "directional", "direction": [-1, -2, -1], "intensity": [0.3, 0.3, 0.35]}],
  "shapes": [
    {"type": "quad", "vertices": [[-4, 0, -9], [-4, 0, 3], [4, 0, 3], [4, 0, -9]], "material": "floor"},
    {"type": "sphere", "center": [-0.8, 0.6, 0], "radius": 0.6, "material": "gold"},
    {"type": "sphere", "center": [0.9, 0.5, -2.5], "radius": 0.5, "material": "matte"},
    {"type": "sphere", "center": [-1.2, 0.7, -6], "radius": 0.7, "material": "gold"}
  ]
})";
}

// Whether this OpenGL has GL_NV_fog_distance (gl_fog.cpp asks for GL_EYE_RADIAL_NV with it).
bool radial_fog_available() {
  HeadlessGlContext context(1, 1, HeadlessGlContext::Format::kRgba8);
  const auto* list = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
  return list && std::string(" ").append(list).append(" ").find(" GL_NV_fog_distance ") !=
                     std::string::npos;
}

// The largest per-channel |a - (f b + (1 - f) C_f)| x 255 over the pixels where include(x, y),
// f the closed-form factor at the eye distance of the pixel's centre hit: how far `a` (fogged) is
// from `b` (unfogged) blended as OpenGL 2.1 section 3.10 says.
// With `eye_plane` the distance is |z_eye| instead (the approximation section 3.10 allows, which
// candela does not use).
double fog_blend_difference(const Film& a, const Film& b, const Fog& fog,
                            const std::vector<std::optional<Hit>>& hits, const Scene& scene,
                            const std::function<bool(int, int)>& include, bool eye_plane = false) {
  const Vec3 forward = glm::normalize(scene.camera.look_at - scene.camera.position);
  double worst = 0.0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      if (!include(x, y)) continue;
      const Vec3 p = hits[static_cast<size_t>(y) * 64 + x]->p;
      const double z = eye_plane ? std::abs(glm::dot(p - scene.camera.position, forward))
                                 : fog_distance(scene.camera, p);
      const Color expected = apply_fog(fog, b.pixel(x, y), z);
      for (int c = 0; c < 3; ++c)
        worst = std::max(worst, std::abs(a.pixel(x, y)[c] - expected[c]) * 255.0);
    }
  return worst;
}

void expect_fog_parity(const std::string& mode, const std::string& fog) {
  const Scene scene = scene_from(fog_scene(fog));
  const Accel accel(scene);
  const auto hits = centre_hits(scene, accel);
  const auto shape_at = [&](int x, int y) {
    const auto& h = hits[static_cast<size_t>(y) * 64 + x];
    return h ? h->shape : -1L;
  };
  const auto edges = near_change(64, 64, shape_at);
  const auto covered = [&](int x, int y) {
    return shape_at(x, y) >= 0 && !edges[static_cast<size_t>(y) * 64 + x];
  };
  // Per pixel: `gl --gl-per-pixel` against `local`, both fogged.
  const auto local = render(scene, "local");
  Scene per_pixel = scene;
  apply_setting_override(per_pixel, "gl.per_pixel=true");
  const auto d = max_difference(*render(per_pixel, "gl"), *local, covered);
  // The fog is strong: the farthest compared pixel keeps less than half its colour.
  double f_min = 1.0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x)
      if (covered(x, y))
        f_min = std::min(f_min,
                         fog_factor(*scene.fog, fog_distance(scene.camera, hits[y * 64 + x]->p)));
  // Fixed function: Gouraud lighting differs from per-pixel lighting by itself (a few 1/255 at
  // highlights), so the fog is checked on its own: the fogged fixed-function image against the
  // unfogged one blended by the closed form at the exact eye distance.
  Scene clear = scene;
  clear.fog.reset();
  const auto on_spheres = [&](int x, int y) { return covered(x, y) && shape_at(x, y) >= 1; };
  const auto on_floor = [&](int x, int y) { return covered(x, y) && shape_at(x, y) == 0; };
  const auto ff = render(scene, "gl");
  const auto ff_clear = render(clear, "gl");
  const double ff_spheres =
      fog_blend_difference(*ff, *ff_clear, *scene.fog, hits, scene, on_spheres);
  const double ff_floor = fog_blend_difference(*ff, *ff_clear, *scene.fog, hits, scene, on_floor);
  // GL_EYE_RADIAL_NV is in force: the eye-plane depth explains the image less well.
  const double ff_eye_plane =
      fog_blend_difference(*ff, *ff_clear, *scene.fog, hits, scene, on_spheres, true);
  std::printf(
      "%s fog: per pixel gl vs local %d pixels, max %.3f/255 at (%d, %d), fog factor down to "
      "%.3f; fixed-function fog on the spheres max %.3f/255, on the floor's two triangles "
      "%.3f/255 (the spheres against |z_eye| fog: %.3f/255)\n",
      mode.c_str(), d.compared, d.max_255, d.worst_x, d.worst_y, f_min, ff_spheres, ff_floor,
      ff_eye_plane);
  EXPECT_GT(d.compared, 2000);
  EXPECT_LE(d.max_255, 2.0);
  EXPECT_LT(f_min, 0.5);
  if (!radial_fog_available()) {
    std::printf("GL_NV_fog_distance is missing: fixed-function fog uses |z_eye|, not checked\n");
    return;
  }
  EXPECT_LE(ff_spheres, 2.0);
  EXPECT_GT(ff_eye_plane, ff_spheres + 1.0);
}

TEST(GlFog, LinearPerPixelAndFixedFunctionMatchLocal) {
  expect_fog_parity("linear",
                    R"({"mode": "linear", "start": 2, "end": 11, "color": [0.6, 0.65, 0.7]})");
}

TEST(GlFog, ExpPerPixelAndFixedFunctionMatchLocal) {
  expect_fog_parity("exp", R"({"mode": "exp", "density": 0.2, "color": [0.5, 0.5, 0.55]})");
}

TEST(GlFog, Exp2PerPixelAndFixedFunctionMatchLocal) {
  expect_fog_parity("exp2", R"({"mode": "exp2", "density": 0.15, "color": [0.35, 0.4, 0.45]})");
}

TEST(GlFog, BackgroundIsNotFogged) {
  // Pixels whose centre ray misses keep the clear colour (here the environment's), in both.
  const Scene scene = scene_from(fog_scene(R"({"mode": "exp", "density": 0.5, "color": 1})"));
  const Accel accel(scene);
  const auto hits = centre_hits(scene, accel);
  const auto gl = render(scene, "gl");
  int misses = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x)
      if (!hits[static_cast<size_t>(y) * 64 + x] && y < 8) {
        EXPECT_EQ(gl->pixel(x, y), Color(0.0)) << x << ", " << y;
        ++misses;
      }
  EXPECT_GT(misses, 100);
}

}  // namespace
}  // namespace candela
