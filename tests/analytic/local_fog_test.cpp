// `local` with OpenGL fog (OpenGL 2.1 section 3.10; integrators/opengl_fog.h): every covered
// pixel equals the OpenGL equation evaluated independently (local_reference.h), clamped, then
// blended with the fog colour by the closed-form factor of each mode at the eye distance of the
// reference hit; misses keep the background. model brdf ignores fog (bit-identical images).
#include <gtest/gtest.h>

#include <cmath>

#include "candela/job/render_job.h"
#include "candela/scene/scene_json.h"
#include "fog_closed_form.h"
#include "local_reference.h"

namespace candela {
namespace {

namespace ref = reference;
using ref::V;

std::unique_ptr<Film> render_text(const std::string& json,
                                  const std::vector<std::string>& sets = {}) {
  Scene scene = load_scene_from_string(json, "test.json");
  for (const std::string& s : sets) apply_setting_override(scene, s);
  RenderControl control;
  return std::move(render_scene(scene, control).film);
}

// The floor and two spheres of local_render_test.cpp, lit by a point light, with the floor
// receding to 8 units so that the fog varies across the image.
ref::Scene fog_scene() {
  ref::Scene s;
  s.mats = {{"floor", V(0.2, 0.25, 0.3), V(0.6, 0.6, 0.55), V(0.3), 12.0, V(0.0), false},
            {"gold", V(0.2), V(1, 0.8, 0), V(1.0), 100.0, V(0.0), false},
            {"plastic", V(0.1, 0.0, 0.0), V(0.7, 0.1, 0.1), V(0.5, 0.5, 0.6), 20.0, V(0.0), false}};
  s.spheres = {{V(-0.7, 0.5, 0), 0.5, 1}, {V(0.8, 0.4, -2.5), 0.4, 2}};
  s.quads = {{V(-8, 0, -8), V(0, 0, 16), V(16, 0, 0), 0}};
  ref::Light l;
  l.position = V(1.5, 3, 2.5);
  l.diffuse = V(0.9, 0.8, 0.7);
  l.ambient = V(0.05, 0.1, 0.05);
  l.att = V(1.0, 0.05, 0.01);
  s.lights = {l};
  return s;
}

// The scene's JSON with "fog": `fog` spliced in at the top level.
std::string with_fog(const ref::Scene& s, const std::string& fog) {
  std::string json = ref::to_json(s);
  return json.insert(1, "\"fog\": " + fog + ", ");
}

struct FogCase {
  std::string mode;
  double density, start, end;
  V color;
  std::string json() const {
    return fmt::format(
        R"({{"mode": "{}", "density": {:.17g}, "start": {:.17g}, "end": {:.17g}, "color": {}}})",
        mode, density, start, end, ref::js(color));
  }
};

void expect_fogged_reference(const FogCase& fog) {
  const ref::Scene s = fog_scene();
  const auto fogged = render_text(with_fog(s, fog.json()));
  const auto clear = render_text(ref::to_json(s));
  int compared = 0, misses = 0;
  double f_min = 1.0, f_max = 0.0;
  for (int y = 0; y < s.h; ++y)
    for (int x = 0; x < s.w; ++x) {
      V o, d;
      ref::camera_ray(s, x, y, o, d);
      const auto hit = ref::trace(s, o, d);
      if (!hit) {  // no fragment: the background, unfogged
        EXPECT_EQ(fogged->pixel(x, y), clear->pixel(x, y));
        ++misses;
        continue;
      }
      if (hit->edge_distance < 1e-6) continue;
      const double f = test::closed_form_fog_factor(fog.mode, fog.density, fog.start, fog.end,
                                                    glm::length(hit->p - s.eye));
      f_min = std::min(f_min, f);
      f_max = std::max(f_max, f);
      const V expected = f * ref::opengl(s, *hit, d) + (1.0 - f) * fog.color;
      const Color got = fogged->pixel(x, y), unfogged = clear->pixel(x, y);
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(got[c], expected[c], 1e-5 * std::abs(expected[c]) + 1e-9)
            << fog.mode << " pixel (" << x << ", " << y << ") channel " << c;
        // The unfogged render blended by the same factor: the same to rounding.
        EXPECT_NEAR(got[c], f * unfogged[c] + (1.0 - f) * fog.color[c], 1e-12);
      }
      ++compared;
    }
  std::printf("%s fog: %d pixels compared, %d misses, f in [%.3f, %.3f]\n", fog.mode.c_str(),
              compared, misses, f_min, f_max);
  EXPECT_GT(compared, 1500);
  EXPECT_GT(misses, 100);         // the sky above the floor's far edge
  EXPECT_LT(f_min, 0.5);          // the far floor is heavily fogged,
  EXPECT_GT(f_max - f_min, 0.3);  // the near objects much less
}

TEST(LocalFog, LinearMatchesTheClosedForm) {
  expect_fogged_reference({"linear", 1.0, 3.0, 12.0, V(0.6, 0.65, 0.7)});
}

TEST(LocalFog, ExpMatchesTheClosedForm) {
  expect_fogged_reference({"exp", 0.12, 0.0, 1.0, V(0.5, 0.5, 0.55)});
}

TEST(LocalFog, Exp2MatchesTheClosedForm) {
  expect_fogged_reference({"exp2", 0.1, 0.0, 1.0, V(0.3, 0.35, 0.4)});
}

TEST(LocalFog, UnclampedColourIsFoggedUnclamped) {
  // clamp false: the fog blends the colour as the equation gives it (above 1 included).
  ref::Scene s = fog_scene();
  s.lights[0].diffuse = V(4.0);
  s.opt.clamp = false;
  const FogCase fog{"exp", 0.1, 0.0, 1.0, V(0.5)};
  const auto film = render_text(with_fog(s, fog.json()));
  int above_one = 0;
  for (int y = 0; y < s.h; ++y)
    for (int x = 0; x < s.w; ++x) {
      V o, d;
      ref::camera_ray(s, x, y, o, d);
      const auto hit = ref::trace(s, o, d);
      if (!hit || hit->edge_distance < 1e-6) continue;
      const double f = std::exp(-0.1 * glm::length(hit->p - s.eye));
      const V expected = f * ref::opengl(s, *hit, d) + (1.0 - f) * fog.color;
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(film->pixel(x, y)[c], expected[c], 1e-5 * expected[c]);
      above_one += expected.x > 1.0 ? 1 : 0;
    }
  EXPECT_GT(above_one, 20);
}

TEST(LocalFog, ModelBrdfIgnoresFogAndSaysSo) {
  const ref::Scene s = fog_scene();
  ::testing::internal::CaptureStderr();
  const auto fogged = render_text(with_fog(s, R"({"density": 0.5})"), {"local.model=brdf"});
  const std::string log = ::testing::internal::GetCapturedStderr();
  const auto clear = render_text(ref::to_json(s), {"local.model=brdf"});
  for (int y = 0; y < s.h; ++y)
    for (int x = 0; x < s.w; ++x) ASSERT_EQ(fogged->pixel(x, y), clear->pixel(x, y));
  EXPECT_NE(log.find("local (model brdf): `fog` is OpenGL's fog"), std::string::npos) << log;
}

}  // namespace
}  // namespace candela

namespace candela {
namespace {

TEST(LocalFog, PhysicallyBasedIntegratorsIgnoreFogAndSaySo) {
  // path, photon, sppm and radiosity render bit-identically with and without `fog` (fixed seeds)
  // and log one line naming themselves. A floor and a wall under a point light, small settings.
  const std::string clear = R"({
    "camera": {"position": [0, 1, 4], "look_at": [0, 0.5, 0], "fov": 40, "resolution": [16, 12]},
    "render": {"spp": 2, "photon": {"count": 20000, "caustic_count": 0, "gather_rays": 2},
               "sppm": {"photons": 5000}, "radiosity": {"patches": 50, "display": "flat"}},
    "materials": {"white": {"type": "diffuse", "albedo": [0.6, 0.6, 0.6]}},
    "lights": [{"type": "point", "position": [0.5, 2, 1.5], "intensity": [3, 3, 3]}],
    "shapes": [
      {"type": "quad", "vertices": [[-3, 0, -3], [-3, 0, 3], [3, 0, 3], [3, 0, -3]], "material": "white"},
      {"type": "quad", "vertices": [[-3, 0, -2], [3, 0, -2], [3, 3, -2], [-3, 3, -2]], "material": "white"}]
  })";
  const std::string foggy = std::string(clear).insert(1, R"("fog": {"density": 0.3}, )");
  for (const char* integrator : {"path", "photon", "sppm", "radiosity"}) {
    const auto render_with = [&](const std::string& json) {
      Scene scene = load_scene_from_string(json, "test.json");
      scene.render.integrator = integrator;
      RenderControl control;
      return std::move(render_scene(scene, control).film);
    };
    ::testing::internal::CaptureStderr();
    const auto fogged = render_with(foggy);
    const std::string log = ::testing::internal::GetCapturedStderr();
    const auto plain = render_with(clear);
    for (int y = 0; y < 12; ++y)
      for (int x = 0; x < 16; ++x)
        ASSERT_EQ(fogged->pixel(x, y), plain->pixel(x, y)) << integrator << " " << x << ", " << y;
    const std::string line = fmt::format("{}: `fog` is OpenGL's fog", integrator);
    EXPECT_NE(log.find(line), std::string::npos) << log;
    EXPECT_EQ(log.find(line), log.rfind(line)) << integrator << " says it more than once";
  }
}

}  // namespace
}  // namespace candela
