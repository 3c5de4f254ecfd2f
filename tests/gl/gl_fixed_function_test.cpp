// The fixed-function `gl` (per-vertex lighting, Gouraud interpolation; OpenGL 2.1 sections
// 2.14.1 and 3.5.1) against `local` (per pixel):
//  - inside flat quads lit by directional lights and seen by the infinite viewer, the lighting
//    equation is the same at every point of a quad, so per-vertex and per-pixel lighting agree:
//    within 2/255 per channel (../shared/notes/opengl.md measured 0 for flat triangles);
//  - elsewhere they differ, and the difference is Gouraud interpolation: a CPU emulation that
//    evaluates the equation at the triangle's vertices, clamps each to [0, 1] (section 2.14.6)
//    and interpolates with perspective-correct barycentrics matches `gl` within 2/255, while the
//    per-pixel `local` image differs by far more.
// Silhouette pixels (3x3 neighbourhood hitting more than one shape or the background) are left
// out, as in gl_parity_test.cpp.
#include <gtest/gtest.h>

#include <cstdio>

#include "candela/integrators/opengl_lighting.h"
#include "candela/materials/opengl_coefficients.h"
#include "gl_test_util.h"

namespace candela {
namespace {

using gltest::centre_hits;
using gltest::max_difference;
using gltest::near_change;
using gltest::render;
using gltest::scene_from;

const char* const kQuads = R"({
  "camera": {"position": [0.5, 1.5, 5], "look_at": [0, 0.8, 0], "fov": 45, "resolution": [64, 64]},
  "render": {"spp": 1, "local": {"local_viewer": false}},
  "ambient": [0.1, 0.1, 0.1],
  "materials": {
    "floor": {"type": "phong", "ambient": [0.3, 0.3, 0.3], "diffuse": [0.6, 0.55, 0.5],
              "specular": [0.4, 0.4, 0.4], "shininess": 10},
    "wall": {"type": "diffuse", "albedo": [0.3, 0.6, 0.4]},
    "tilted": {"type": "phong", "ambient": [0.1, 0, 0], "diffuse": [0.8, 0.2, 0.2],
               "specular": [0.9, 0.9, 0.9], "shininess": 3}
  },
  "lights": [
    {"type": "directional", "direction": [-1, -2, -1.5], "intensity": [0.7, 0.7, 0.6],
     "ambient": [0.05, 0.05, 0.05], "specular": [1, 1, 1]},
    {"type": "directional", "direction": [1, -0.5, -1], "intensity": [0.2, 0.25, 0.4]}
  ],
  "shapes": [
    {"type": "quad", "vertices": [[-3, 0, -3], [-3, 0, 3], [3, 0, 3], [3, 0, -3]], "material": "floor"},
    {"type": "quad", "vertices": [[-3, 0, -2], [3, 0, -2], [3, 3, -2], [-3, 3, -2]], "material": "wall"},
    {"type": "quad", "vertices": [[-1.2, 0.2, 0.5], [0.2, 0.2, 1], [0.2, 1.4, 0.2], [-1.2, 1.4, -0.3]],
     "material": "tilted"}
  ]
})";

std::vector<bool> away_from_silhouettes(const std::vector<std::optional<Hit>>& hits,
                                        int* left_out) {
  const auto edges = near_change(64, 64, [&](int x, int y) {
    const auto& h = hits[static_cast<size_t>(y) * 64 + x];
    return h ? h->shape : -1L;
  });
  std::vector<bool> include(hits.size());
  *left_out = 0;
  for (size_t i = 0; i < hits.size(); ++i) {
    include[i] = hits[i] && !edges[i];
    *left_out += hits[i] && edges[i] ? 1 : 0;
  }
  return include;
}

TEST(GlFixedFunction, FlatQuadsUnderDirectionalLightsMatchLocal) {
  const Scene scene = scene_from(kQuads);
  const Accel accel(scene);
  int left_out = 0;
  const auto include = away_from_silhouettes(centre_hits(scene, accel), &left_out);
  const auto d = max_difference(*render(scene, "gl"), *render(scene, "local"),
                                [&](int x, int y) { return include[y * 64 + x]; });
  std::printf(
      "fixed-function, flat quads: %d pixels compared, %d silhouette pixels left out, max "
      "difference %.3f/255\n",
      d.compared, left_out, d.max_255);
  EXPECT_GT(d.compared, 3000);
  EXPECT_LE(d.max_255, 2.0);
}

// The OpenGL colour at a vertex: the equation of section 2.14.1 at that point, clamped.
Color vertex_colour(const Scene& scene, const std::vector<LocalLight>& lights, const Material& m,
                    const Vec3& p, const Vec3& n) {
  const OpenGLCoefficients k = opengl_coefficients(m, scene, Vec2(0.0), true);
  const Vec3 v = glm::normalize(scene.camera.position - p);  // local viewer
  Color c = opengl_base_term(k, scene.ambient);
  for (const LocalLight& l : lights) c += opengl_light_term(k, l, light_geometry(l, p), n, v, true);
  return clamp01(c);
}

TEST(GlFixedFunction, DifferenceFromLocalIsGouraudInterpolation) {
  // A point light close to the floor: the two large triangles of each quad interpolate their
  // vertex colours, which is far from the per-pixel equation.
  std::string json = kQuads;
  json.replace(json.find(R"("local_viewer": false)"), 21, R"("local_viewer": true)");
  const size_t lights_at = json.find(R"("lights": [)");
  json.replace(lights_at, json.find("\"shapes\"") - lights_at,
               R"("lights": [{"type": "point", "position": [0.5, 1, 1], "intensity": [2, 2, 2],
                  "attenuation": [0.2, 0.3, 0.5]}],
  )");
  const Scene scene = scene_from(json);
  const Accel accel(scene);
  const auto hits = centre_hits(scene, accel);
  int left_out = 0;
  const auto include = away_from_silhouettes(hits, &left_out);
  const std::vector<LocalLight> lights = make_local_lights(scene);

  Film gouraud(64, 64);
  for (size_t i = 0; i < hits.size(); ++i) {
    if (!include[i]) continue;
    const Hit& h = *hits[i];
    const auto& mesh =
        std::get<TriangleMeshShape>(scene.shapes[static_cast<size_t>(h.shape)].geometry);
    const glm::ivec3 tri = mesh.triangles[static_cast<size_t>(h.primitive)];
    const Vec3 p[3] = {mesh.positions[tri[0]], mesh.positions[tri[1]], mesh.positions[tri[2]]};
    // Barycentrics of the hit point in 3D are the perspective-correct ones (section 3.5.1).
    const Vec3 e1 = p[1] - p[0], e2 = p[2] - p[0], q = h.p - p[0];
    const double d11 = glm::dot(e1, e1), d12 = glm::dot(e1, e2), d22 = glm::dot(e2, e2);
    const double det = d11 * d22 - d12 * d12;
    const double b1 = (d22 * glm::dot(q, e1) - d12 * glm::dot(q, e2)) / det;
    const double b2 = (d11 * glm::dot(q, e2) - d12 * glm::dot(q, e1)) / det;
    const double b[3] = {1.0 - b1 - b2, b1, b2};
    const Vec3 n = glm::normalize(glm::cross(e1, e2));
    const Material& m = scene.materials[static_cast<size_t>(h.material)];
    Color c(0.0);
    for (int k = 0; k < 3; ++k) c += b[k] * vertex_colour(scene, lights, m, p[k], n);
    gouraud.add_sample(static_cast<int>(i % 64), static_cast<int>(i / 64), c);
  }
  const auto gl = render(scene, "gl");
  const auto local = render(scene, "local");
  const auto use = [&](int x, int y) { return static_cast<bool>(include[y * 64 + x]); };
  const auto vs_gouraud = max_difference(*gl, gouraud, use);
  const auto vs_local = max_difference(*gl, *local, use);
  std::printf(
      "fixed-function, point light: %d pixels compared (%d left out); max difference to "
      "the CPU Gouraud emulation %.3f/255, to per-pixel local %.1f/255 at (%d, %d)\n",
      vs_gouraud.compared, left_out, vs_gouraud.max_255, vs_local.max_255, vs_local.worst_x,
      vs_local.worst_y);
  EXPECT_GT(vs_gouraud.compared, 3000);
  EXPECT_LE(vs_gouraud.max_255, 2.0);
  EXPECT_GT(vs_local.max_255, 20.0);  // the interpolation is visible: the comparison discriminates
}

}  // namespace
}  // namespace candela
