// `gl` against `local` (model opengl, clamp) on analytic scenes of 64x64 pixels, one light type
// each (../shared/notes/opengl.md gives the tolerances: GLSL per fragment and flat fixed-function
// match the CPU equation to 1/255; the issue asks for 2/255 per channel).
//
// Pixels left out of a comparison, and why:
//  - silhouette and occlusion edges: every pixel whose 3x3 neighbourhood of centre rays hits
//    more than one shape (or the background). OpenGL rasterises triangles (spheres are
//    tessellated) where `local` intersects the analytic surface, so a pixel centre near an
//    edge can fall on different shapes in the two images.
//  - spot cone edges: every pixel whose 3x3 neighbourhood has hit points both inside and outside
//    a spot light's cone. The cone is a discontinuity; float (GL) and double (local) cosines put
//    it on different sides of a pixel centre there.
#include <gtest/gtest.h>

#include <cstdio>

#include "candela/gl/gl_api.h"
#include "candela/gl/gl_renderer.h"
#include "candela/gl/headless_context.h"
#include "candela/integrators/opengl_lighting.h"
#include "gl_test_util.h"

namespace candela {
namespace {

using gltest::centre_hits;
using gltest::max_difference;
using gltest::near_change;
using gltest::render;
using gltest::scene_from;

// A phong sphere, a diffuse sphere and a smooth-normal mesh triangle on a floor quad; `lights`
// is spliced in, `local` settings shared.
std::string scene_json(const std::string& lights, const std::string& extra_render = "") {
  return R"({
  "camera": {"position": [0, 1.6, 4.5], "look_at": [0, 0.5, 0], "fov": 40, "resolution": [64, 64]},
  "render": {"spp": 1)" +
         extra_render + R"(},
  "ambient": [0.1, 0.12, 0.15],
  "materials": {
    "floor": {"type": "phong", "ambient": [0.2, 0.25, 0.3], "diffuse": [0.6, 0.6, 0.55],
              "specular": [0.3, 0.3, 0.3], "shininess": 12},
    "gold": {"type": "phong", "ambient": [0.2, 0.2, 0.2], "diffuse": [1, 0.8, 0],
             "specular": [1, 1, 1], "shininess": 40},
    "matte": {"type": "diffuse", "albedo": [0.2, 0.5, 0.8]}
  },
  "lights": [)" +
         lights + R"(],
  "shapes": [
    {"type": "quad", "vertices": [[-3, 0, -3], [-3, 0, 3], [3, 0, 3], [3, 0, -3]], "material": "floor"},
    {"type": "sphere", "center": [-0.7, 0.6, 0], "radius": 0.6, "material": "gold"},
    {"type": "sphere", "center": [0.9, 0.4, 0.6], "radius": 0.4, "material": "matte"},
    {"type": "mesh", "positions": [[0.2, 0, -1.5], [1.6, 0, -1.5], [0.9, 1.4, -1.2]],
     "indices": [[0, 1, 2]], "normals": [[-0.3, 0.2, 0.93], [0.3, 0.2, 0.93], [0, 0.6, 0.8]],
     "material": "gold"}
  ]
})";
}

// The pixels compared: centre ray hits a surface, away from silhouettes and cone edges.
std::vector<bool> comparable_pixels(const Scene& scene, int* excluded_edges, int* excluded_cone) {
  const Accel accel(scene);
  const auto hits = centre_hits(scene, accel);
  const int w = scene.camera.width, h = scene.camera.height;
  const auto at = [&](int x, int y) -> const std::optional<Hit>& {
    return hits[static_cast<size_t>(y) * w + x];
  };
  const auto edges =
      near_change(w, h, [&](int x, int y) { return at(x, y) ? at(x, y)->shape : -1L; });
  const std::vector<LocalLight> lights = make_local_lights(scene);
  const auto cone = near_change(w, h, [&](int x, int y) {
    long inside = 0;
    if (at(x, y))
      for (size_t i = 0; i < lights.size(); ++i)
        if (light_geometry(lights[i], at(x, y)->p).spot > 0.0) inside |= 1L << i;
    return inside;
  });
  std::vector<bool> include(hits.size(), false);
  *excluded_edges = *excluded_cone = 0;
  for (size_t i = 0; i < hits.size(); ++i) {
    if (!hits[i]) continue;
    if (edges[i]) {
      ++*excluded_edges;
    } else if (cone[i]) {
      ++*excluded_cone;
    } else {
      include[i] = true;
    }
  }
  return include;
}

void expect_per_pixel_parity(const std::string& lights, const std::string& extra = "") {
  const Scene scene = scene_from(scene_json(lights, extra), {"gl.per_pixel=true"});
  int edges = 0, cone = 0;
  const std::vector<bool> include = comparable_pixels(scene, &edges, &cone);
  const auto gl = render(scene, "gl");
  const auto local = render(scene, "local");
  const auto d = max_difference(*gl, *local, [&](int x, int y) { return include[y * 64 + x]; });
  std::printf(
      "per-pixel gl vs local: %d pixels compared, %d silhouette and %d cone-edge pixels "
      "left out, max difference %.3f/255 at (%d, %d)\n",
      d.compared, edges, cone, d.max_255, d.worst_x, d.worst_y);
  EXPECT_GE(d.compared, 0.7 * (d.compared + edges + cone));  // most covered pixels are compared
  EXPECT_LE(d.max_255, 2.0);
}

TEST(GlPerPixel, PointLightWithAttenuationMatchesLocal) {
  expect_per_pixel_parity(
      R"({"type": "point", "position": [1.5, 3, 2], "intensity": [3, 2.5, 2], "ambient": [0.1, 0.1, 0],
          "specular": [1, 0.9, 0.8], "attenuation": [0.5, 0.2, 0.1]})");
}

TEST(GlPerPixel, SpotLightMatchesLocalAwayFromTheConeEdge) {
  expect_per_pixel_parity(
      R"({"type": "spot", "position": [0, 3, 1], "direction": [0, -1, -0.3], "intensity": [6, 6, 5],
          "cutoff": 30, "exponent": 8, "attenuation": [1, 0, 0.2]})");
}

TEST(GlPerPixel, DirectionalLightInfiniteViewerMatchesLocal) {
  expect_per_pixel_parity(
      R"({"type": "directional", "direction": [-1, -2, -1], "intensity": [0.9, 0.8, 0.7]})",
      R"(, "local": {"local_viewer": false})");
}

TEST(GlPerPixel, EmissiveQuadStandInMatchesLocal) {
  // An emissive quad becomes a spot light (cutoff 90, exponent 1) that does not light the quad
  // itself (lights/local_lights.h); both integrators must agree, the lamp included.
  std::string json =
      scene_json(R"({"type": "point", "position": [-2, 2, 2], "intensity": [1, 1, 1]})");
  json.replace(
      json.find(R"("matte": )"), 0,
      R"("lamp": {"type": "diffuse", "albedo": [0.1, 0.1, 0.1], "emission": [2, 2, 1.5]}, )");
  json.replace(
      json.rfind(']'), 0,
      R"(, {"type": "quad", "vertices": [[-0.5, 2, -0.5], [0.5, 2, -0.5], [0.5, 2, 0.5], [-0.5, 2, 0.5]],
                     "material": "lamp"})");
  const Scene scene = scene_from(json, {"gl.per_pixel=true"});
  ASSERT_EQ(make_local_lights(scene).size(), 2u);
  int edges = 0, cone = 0;
  const std::vector<bool> include = comparable_pixels(scene, &edges, &cone);
  const auto d = max_difference(*render(scene, "gl"), *render(scene, "local"),
                                [&](int x, int y) { return include[y * 64 + x]; });
  std::printf("emitter stand-in: %d compared, %d + %d left out, max %.3f/255\n", d.compared, edges,
              cone, d.max_255);
  EXPECT_GE(d.compared, 0.7 * (d.compared + edges + cone));
  EXPECT_LE(d.max_255, 2.0);
}

TEST(GlCoverage, GlCoversExactlyThePixelsWhoseCentreRayHits) {
  // Alpha = 1 where OpenGL drew a surface; pixel centres must coincide with `local`'s camera
  // rays: every pixel away from a silhouette is covered iff its centre ray hits.
  const Scene scene = scene_from(
      scene_json(R"({"type": "directional", "direction": [0, -1, 0], "intensity": [1, 1, 1]})"));
  const Accel accel(scene);
  const auto hits = centre_hits(scene, accel);
  const auto edge = near_change(64, 64, [&](int x, int y) { return hits[y * 64 + x] ? 1L : 0L; });
  HeadlessGlContext context(64, 64, HeadlessGlContext::Format::kRgba8);
  GlSceneRenderer renderer(scene, read_gl_settings(scene));
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  renderer.draw(make_gl_view(scene.camera, scene_bounds(scene)));
  const std::vector<float> rgba = context.read_rgba();
  int compared = 0, covered = 0;
  for (size_t i = 0; i < hits.size(); ++i) {
    if (edge[i]) continue;
    ++compared;
    covered += hits[i] ? 1 : 0;
    EXPECT_EQ(rgba[4 * i + 3] > 0.5f, hits[i].has_value()) << "pixel " << i % 64 << ", " << i / 64;
  }
  std::printf("coverage: %d pixels compared (%d covered), %zu edge pixels left out\n", compared,
              covered, hits.size() - compared);
  EXPECT_GT(covered, 1000);
  EXPECT_GT(compared - covered, 300);
}

}  // namespace
}  // namespace candela
