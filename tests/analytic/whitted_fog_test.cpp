// `whitted` (model opengl) with OpenGL fog (OpenGL 2.1 section 3.10; integrators/opengl_fog.h):
// every ray segment is fogged by its length, the primary one by the eye distance. Against closed
// forms: a mirror reflecting a wall behind the camera, L = f_0 [k (f_1 W + (1 - f_1) C)] +
// (1 - f_0) C, and for exp fog f_0 f_1 = exp(-density (d_0 + d_1)); `local` with fog on a scene
// without specular surfaces; the ray tree; light path expression layers still sum to the image.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>

#include "candela/camera/camera.h"
#include "fog_closed_form.h"
#include "lpe_render.h"
#include "render_util.h"

namespace candela {
namespace {

using test::render_json;
using test::Rendered;

// Camera at z = 3 looking at a mirror (reflectance k) at z = 0 facing +z; behind the camera a
// wall at z = 5 facing -z whose OpenGL colour is its ambient term a_cm a_cs = W (no lights). The
// mirror covers the whole image, and every reflected ray meets the wall.
std::string mirror_scene(const std::string& fog) {
  return R"({
  "camera": {"position": [0, 0, 3], "look_at": [0, 0, 0], "fov": 30, "resolution": [24, 24]},
  "render": {"integrator": "whitted", "spp": 1, "whitted": {"clamp": false}},
  "ambient": [1, 1, 1],
  "fog": )" +
         fog + R"(,
  "materials": {"m": {"type": "mirror", "reflectance": [0.9, 0.7, 0.5]},
                "wall": {"type": "phong", "ambient": [0.8, 0.6, 0.4], "diffuse": [0, 0, 0],
                         "specular": [0, 0, 0]}},
  "shapes": [
    {"type": "quad", "vertices": [[-9, -9, 0], [9, -9, 0], [9, 9, 0], [-9, 9, 0]], "material": "m"},
    {"type": "quad", "vertices": [[-20, -20, 5], [-20, 20, 5], [20, 20, 5], [20, -20, 5]], "material": "wall"}]
})";
}

TEST(WhittedFog, MirrorReflectionIsFoggedAlongBothSegments) {
  const Color k(0.9, 0.7, 0.5), wall(0.8, 0.6, 0.4), fog_colour(0.3, 0.4, 0.5);
  struct Case {
    std::string mode;
    double density, start, end;
  };
  for (const Case& m : {Case{"linear", 1.0, 1.0, 12.0}, Case{"exp", 0.15, 0.0, 1.0},
                        Case{"exp2", 0.12, 0.0, 1.0}}) {
    const std::string fog = fmt::format(
        R"({{"mode": "{}", "density": {}, "start": {}, "end": {}, "color": [0.3, 0.4, 0.5]}})",
        m.mode, m.density, m.start, m.end);
    const Rendered r = render_json(mirror_scene(fog));
    const Camera camera(r.scene->camera);
    double worst = 0.0, d_sum_min = 1e9, d_sum_max = 0.0;
    for (int y = 0; y < 24; ++y)
      for (int x = 0; x < 24; ++x) {
        const Ray ray = camera.generate_ray(x + 0.5, y + 0.5);
        const Vec3 d = glm::normalize(ray.direction), eye(0, 0, 3);
        const double d0 = -eye.z / d.z;  // to the mirror z = 0
        const Vec3 reflected(d.x, d.y, -d.z);
        const double d1 = 5.0 / reflected.z;  // mirror to the wall z = 5
        d_sum_min = std::min(d_sum_min, d0 + d1);
        d_sum_max = std::max(d_sum_max, d0 + d1);
        const double f0 = test::closed_form_fog_factor(m.mode, m.density, m.start, m.end, d0);
        const double f1 = test::closed_form_fog_factor(m.mode, m.density, m.start, m.end, d1);
        const Color expected =
            f0 * (k * (f1 * wall + (1.0 - f1) * fog_colour)) + (1.0 - f0) * fog_colour;
        if (m.mode == "exp") {  // Beer-Lambert along the whole path d_0 + d_1
          EXPECT_NEAR(f0 * f1, std::exp(-m.density * (d0 + d1)), 1e-12);
        }
        const Color got = r.film().pixel(x, y);
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(got[c] - expected[c]));
      }
    std::printf("%s: path lengths %.3f..%.3f, largest error %.3g\n", m.mode.c_str(), d_sum_min,
                d_sum_max, worst);
    // Embree intersects in single precision: hit points, hence distances, to about 1e-7.
    EXPECT_LE(worst, 1e-6) << m.mode;
  }
}

// A floor and two Phong spheres, no specular children: depth 0 everywhere.
const char* kMatte = R"({
  "camera": {"position": [0, 1.2, 5], "look_at": [0, 0.4, 0], "fov": 40, "resolution": [40, 30]},
  "render": {"spp": 1, "whitted": {"clamp": false, "shadows": false, "area_samples": 1},
             "local": {"clamp": false}},
  "fog": {"mode": "exp2", "density": 0.12, "color": [0.7, 0.7, 0.75]},
  "materials": {"floor": {"type": "diffuse", "albedo": [0.6, 0.6, 0.55]},
                "red": {"type": "phong", "diffuse": [0.7, 0.1, 0.1], "specular": [0.5, 0.5, 0.5],
                        "shininess": 20}},
  "lights": [{"type": "point", "position": [1.5, 3, 2.5], "intensity": [1, 0.9, 0.8]}],
  "shapes": [
    {"type": "quad", "vertices": [[-8, 0, -12], [-8, 0, 6], [8, 0, 6], [8, 0, -12]], "material": "floor"},
    {"type": "sphere", "center": [-0.7, 0.5, 0], "radius": 0.5, "material": "red"},
    {"type": "sphere", "center": [0.9, 0.4, -3], "radius": 0.4, "material": "red"}]
})";

TEST(WhittedFog, WithoutSpecularSurfacesEqualsLocal) {
  const Rendered w = render_json(kMatte, {}, "whitted");
  const Rendered l = render_json(kMatte, {}, "local");
  int fogged = 0;
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x) {
      const Color a = w.film().pixel(x, y), b = l.film().pixel(x, y);
      for (int c = 0; c < 3; ++c) ASSERT_NEAR(a[c], b[c], 1e-12) << x << ", " << y;
      fogged += a != Color(0.0) ? 1 : 0;
    }
  EXPECT_GT(fogged, 600);
}

TEST(WhittedFog, RayTreeShowsTheFogFactorAndSumsToThePixel) {
  const Rendered r = render_json(mirror_scene(R"({"mode": "exp", "density": 0.15})"));
  const auto explained = r.result.prepared->explain_pixel(12, 12);
  ASSERT_TRUE(explained.has_value());
  EXPECT_EQ(explained->radiance, r.film().pixel(12, 12));
  EXPECT_NE(explained->text.find("fog factor along the ray"), std::string::npos);
  EXPECT_NE(explained->json.find("\"fog\""), std::string::npos);
}

TEST(WhittedFog, LpeLayersStillSumToTheImage) {
  // The fog colour is light seen along a ray (as the background is): E S* L holds it.
  const Rendered r = test::render_lpe(
      mirror_scene(R"({"mode": "linear", "start": 1, "end": 12, "color": [0.3, 0.4, 0.5]})"),
      "whitted", "", {{"l", "L S* E"}, {"d", "L D S* E"}, {"g", "L G S* E"}});
  const Film& f = r.film();
  double worst = 0.0;
  for (int y = 0; y < f.height(); ++y)
    for (int x = 0; x < f.width(); ++x) {
      Color sum(0.0);
      for (size_t l = 0; l < 3; ++l) sum += f.layer_pixel(x, y, l);
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(sum[c] - f.pixel(x, y)[c]));
    }
  EXPECT_LE(worst, 1e-12);
}

TEST(WhittedFog, ModelBrdfIgnoresFog) {
  std::string no_fog = mirror_scene("{}");
  no_fog.erase(no_fog.find(R"("fog": {},)"), 10);
  const Rendered with = render_json(mirror_scene(R"({"density": 0.5})"), {"whitted.model=brdf"});
  const Rendered without = render_json(no_fog, {"whitted.model=brdf"});
  for (int y = 0; y < 24; ++y)
    for (int x = 0; x < 24; ++x) ASSERT_EQ(with.film().pixel(x, y), without.film().pixel(x, y));
}

}  // namespace
}  // namespace candela
