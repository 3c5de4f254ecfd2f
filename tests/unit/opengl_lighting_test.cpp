// The worked examples of ../shared/verify/FORMULAS.md section 1 (OpenGL 2.1 spec section
// 2.14.1), evaluated by the functions the `local` integrator uses. Eye coordinates: the eye at
// the origin looking down -z, so the infinite viewer is v = (0, 0, 1).
#include <gtest/gtest.h>

#include "candela/integrators/opengl_lighting.h"

namespace candela {
namespace {

constexpr double kTol = 1e-5;  // FORMULAS.md: tolerance 1e-5 before 8-bit quantisation

void expect_color(const Color& c, const Color& expected) {
  EXPECT_NEAR(c.r, expected.r, kTol);
  EXPECT_NEAR(c.g, expected.g, kTol);
  EXPECT_NEAR(c.b, expected.b, kTol);
}

// Evaluates the whole equation at vertex V with normal n, as `local` does per pixel.
Color shade(const OpenGLCoefficients& k, const std::vector<LocalLight>& lights, const Vec3& V,
            const Vec3& n, bool local_viewer, bool clamp = true) {
  const Vec3 v = local_viewer ? glm::normalize(-V) : Vec3(0, 0, 1);
  Color c = opengl_base_term(k, Color(0.2));
  for (const LocalLight& l : lights) c += opengl_light_term(k, l, light_geometry(l, V), n, v, true);
  return clamp ? clamp01(c) : c;
}

LocalLight example1_light(const Vec3& attenuation) {
  LocalLight l;  // position (2, 22, 66, 1), green diffuse, white specular, no ambient
  l.position = Vec3(2, 22, 66);
  l.diffuse = Color(0, 1, 0);
  l.specular = Color(1, 1, 1);
  l.ambient = Color(0.0);
  l.attenuation = attenuation;
  return l;
}

OpenGLCoefficients seed_material() {  // the seed chapter's glMaterial code
  return OpenGLCoefficients{Color(0.2), Color(1, 0.8, 0), Color(1), 100.0, Color(0.0)};
}

TEST(OpenGLLighting, Example1InfiniteViewer) {
  const auto l = example1_light(Vec3(1, 0, 0));
  const Vec3 V(4, -2, -10), n(0, 0, 1);
  const LightGeometry g = light_geometry(l, V);
  EXPECT_NEAR(g.distance, 79.7245, 1e-4);
  EXPECT_NEAR(glm::dot(n, g.to_light), 0.953283, 1e-6);
  expect_color(shade(seed_material(), {l}, V, n, false), Color(0.346728, 1.0, 0.346728));
  EXPECT_NEAR(shade(seed_material(), {l}, V, n, false, false).g, 1.10935, kTol);
}

TEST(OpenGLLighting, Example1LocalViewer) {
  expect_color(shade(seed_material(), {example1_light(Vec3(1, 0, 0))}, Vec3(4, -2, -10),
                     Vec3(0, 0, 1), true),
               Color(0.0452063, 0.807832, 0.0452063));
}

TEST(OpenGLLighting, Example1bAttenuation) {
  const auto l = example1_light(Vec3(1, 0.01, 0.0001));
  EXPECT_NEAR(light_geometry(l, Vec3(4, -2, -10)).attenuation, 0.411041, 1e-6);
  expect_color(shade(seed_material(), {l}, Vec3(4, -2, -10), Vec3(0, 0, 1), false),
               Color(0.166078, 0.479549, 0.166078));
}

LocalLight example2_spot() {
  LocalLight l;
  l.kind = LocalLight::Kind::kSpot;
  l.position = Vec3(0, 4, -5);
  l.direction = Vec3(0, -1, 0);
  l.cutoff_deg = 30.0;
  l.cos_cutoff = std::cos(radians(30.0));
  l.exponent = 2.0;
  l.attenuation = Vec3(1, 0.1, 0.02);
  l.ambient = Color(0.1);
  l.diffuse = l.specular = Color(1.0);
  return l;
}

OpenGLCoefficients example2_material() {
  return OpenGLCoefficients{Color(0.2), Color(0.8), Color(0.5), 10.0, Color(0.05, 0, 0)};
}

TEST(OpenGLLighting, Example2SpotInsideCone) {
  const LightGeometry g = light_geometry(example2_spot(), Vec3(1, 0, -5));
  EXPECT_NEAR(g.distance, 4.12311, 1e-5);
  EXPECT_NEAR(g.attenuation, 0.570675, 1e-6);
  EXPECT_NEAR(g.spot, 0.941176, 1e-6);
  expect_color(shade(example2_material(), {example2_spot()}, Vec3(1, 0, -5), Vec3(0, 1, 0), false),
               Color(0.523795, 0.473795, 0.473795));
  expect_color(shade(example2_material(), {example2_spot()}, Vec3(1, 0, -5), Vec3(0, 1, 0), true),
               Color(0.522510, 0.472510, 0.472510));
}

TEST(OpenGLLighting, Example2OutsideConeLeavesEmissionAndGlobalAmbient) {
  EXPECT_EQ(light_geometry(example2_spot(), Vec3(3, 0, -5)).spot, 0.0);
  expect_color(shade(example2_material(), {example2_spot()}, Vec3(3, 0, -5), Vec3(0, 1, 0), false),
               Color(0.09, 0.04, 0.04));
}

TEST(OpenGLLighting, Example3NoSpecularWhenNDotLIsZero) {
  LocalLight light0;  // directional (0, -1, 1, 0): light travels along (0, 1, -1)
  light0.kind = LocalLight::Kind::kDirectional;
  light0.direction = glm::normalize(Vec3(0, 1, -1));
  LocalLight light1;  // LIGHT1 defaults (black diffuse/specular) with ambient 0.3
  light1.kind = LocalLight::Kind::kDirectional;
  light1.direction = Vec3(0, 0, -1);
  light1.diffuse = light1.specular = Color(0.0);
  light1.ambient = Color(0.3);
  const OpenGLCoefficients k{Color(0.2), Color(0.8), Color(1.0), 20.0, Color(0.0)};
  expect_color(shade(k, {light0, light1}, Vec3(0, 0, -3), glm::normalize(Vec3(0, 1, 1)), false),
               Color(0.1));
}

TEST(OpenGLLighting, Example3bDirectionalDefaults) {
  LocalLight light0;  // LIGHT0 at (0, 1, 1, 0)
  light0.kind = LocalLight::Kind::kDirectional;
  light0.direction = -glm::normalize(Vec3(0, 1, 1));
  const OpenGLCoefficients defaults{Color(0.2), Color(0.8), Color(0.0), 0.0, Color(0.0)};
  expect_color(shade(defaults, {light0}, Vec3(0, 0, -3), Vec3(0, 0, 1), false), Color(0.605685));
  OpenGLCoefficients shiny = defaults;
  shiny.specular = Color(1.0);
  shiny.shininess = 20.0;
  expect_color(shade(shiny, {light0}, Vec3(0, 0, -3), Vec3(0, 0, 1), false), Color(0.810947));
}

TEST(OpenGLLighting, ShininessZeroGivesFullSpecular) {
  // 0^0 = 1: with n_s = 0 the specular term is s_cm s_cl whenever n.l > 0.
  LocalLight l;
  l.position = Vec3(0, 0, 10);
  l.attenuation = Vec3(1, 0, 0);
  const OpenGLCoefficients k{Color(0.0), Color(0.0), Color(0.25), 0.0, Color(0.0)};
  const LightGeometry g = light_geometry(l, Vec3(0, 0, 0));
  expect_color(opengl_light_term(k, l, g, Vec3(0, 0, 1), glm::normalize(Vec3(1, 0, 0.01)), true),
               Color(0.25));
}

TEST(OpenGLLighting, ShadowedLightKeepsOnlyItsAmbient) {
  LocalLight l = example2_spot();
  const LightGeometry g = light_geometry(l, Vec3(1, 0, -5));
  const Color c = opengl_light_term(example2_material(), l, g, Vec3(0, 1, 0), Vec3(0, 0, 1), false);
  expect_color(c, Color(0.2 * 0.1 * 0.570675 * 0.941176));
}

TEST(OpenGLLighting, SpotBoundaryIsInclusive) {
  // spot = (P_pliV . s_dli)^e if it is >= cos(cutoff) (spec 2.14.1).
  LocalLight l = example2_spot();
  l.position = Vec3(0, 1, 0);
  const double x = std::tan(radians(30.0));
  EXPECT_GT(light_geometry(l, Vec3(x * (1 - 1e-9), 0, 0)).spot, 0.0);
  EXPECT_EQ(light_geometry(l, Vec3(x * (1 + 1e-9), 0, 0)).spot, 0.0);
}

}  // namespace
}  // namespace candela
