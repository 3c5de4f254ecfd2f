// The seed chapter's exercises 6.1 and 6.6 about the halfway vector h = (l + v) / |l + v|
// (docs/EXERCISES.md), checked numerically on random configurations, with the specular term
// evaluated by candela's own OpenGL lighting (integrators/opengl_lighting.h). Exercise 6.7 (the
// reflected and refracted directions from Snell's law) is Refraction.* in whitted_test.
#include <gtest/gtest.h>

#include <cmath>

#include "candela/core/rng.h"
#include "candela/core/sampling.h"
#include "candela/integrators/opengl_lighting.h"

namespace candela {
namespace {

Vec3 random_direction(Pcg32& rng) {
  return sample_uniform_sphere(Vec2(rng.next_double(), rng.next_double()));
}

// The specular part of the OpenGL equation for a directional light arriving from l (so that
// l is the same at every orientation of the surface), viewer v, normal n, shininess s.
double specular(const Vec3& l, const Vec3& v, const Vec3& n, double s) {
  OpenGLCoefficients k;
  k.specular = Color(1.0);
  k.shininess = s;
  LocalLight light;
  light.kind = LocalLight::Kind::kDirectional;
  light.direction = -l;
  light.diffuse = Color(0.0);
  light.specular = Color(1.0);
  const LightGeometry g = light_geometry(light, Vec3(0.0));
  return opengl_light_parts(k, light, g, n, v, true).specular.r;
}

// 6.1: the surface orientation that sends the most reflected light to the viewer is n = h. In
// Blinn's form the highlight (n.h)^s is 1 there and smaller at every other orientation; in
// Phong's form (r.v)^s the mirror direction r of l about n = h is v itself (r.v = 1, its
// maximum). Checked on 10^4 random (l, v) pairs, each against 100 random other orientations.
TEST(Exercise61, HalfwayVectorIsTheOrientationOfTheBrightestHighlight) {
  Pcg32 rng(61, 1);
  int compared = 0;
  for (int i = 0; i < 10000; ++i) {
    const Vec3 l = random_direction(rng), v = random_direction(rng);
    if (glm::length(l + v) < 1e-3) continue;  // l = -v: h undefined
    const Vec3 h = glm::normalize(l + v);
    const double s = 1.0 + 127.0 * rng.next_double();
    const double at_h = specular(l, v, h, s);
    EXPECT_NEAR(at_h, 1.0, 1e-12) << i;
    // Phong: reflecting l about h gives v (the seed chapter's mirror direction 2 (l.n) n - l).
    const Vec3 r = reflect_about(l, h);
    EXPECT_NEAR(glm::length(r - v), 0.0, 1e-12) << i;
    for (int j = 0; j < 100; ++j) {
      const Vec3 n = glm::normalize(h + 0.5 * random_direction(rng));
      if (glm::dot(n, l) <= 0.0 || glm::length(n - h) < 1e-6) continue;
      ++compared;
      ASSERT_LT(specular(l, v, n, s), at_h) << i;
      ASSERT_LT(glm::dot(reflect_about(l, n), v), 1.0) << i;
    }
  }
  EXPECT_GT(compared, 500000);
}

// 6.6: h lies in the plane of l and v, being their normalised sum, and bisects their angle. The
// exercise's "the same plane as v, l and n" therefore holds whenever l, v and n are coplanar,
// as in the chapter's figure (n in the plane of incidence) and at the brightest orientation
// n = h of exercise 6.1; a normal out of the plane of l and v is not in it (checked below for
// random normals).
TEST(Exercise66, HalfwayVectorLiesInThePlaneOfLightAndViewer) {
  Pcg32 rng(66, 2);
  int not_coplanar = 0;
  for (int i = 0; i < 100000; ++i) {
    const Vec3 l = random_direction(rng), v = random_direction(rng);
    if (glm::length(glm::cross(l, v)) < 1e-3) continue;  // l, v parallel: no plane
    const Vec3 h = glm::normalize(l + v);
    // det[l, v, h] = (l x v) . h = 0: coplanar.
    EXPECT_NEAR(glm::dot(glm::cross(l, v), h), 0.0, 1e-15) << i;
    // h bisects the angle of l and v: h.l - h.v = (|l|^2 - |v|^2) / |l + v| = 0, to the
    // rounding of the unit lengths (a few 1e-16) divided by |l + v|.
    EXPECT_NEAR(glm::dot(h, l), glm::dot(h, v), 1e-15 / glm::length(l + v)) << i;
    // A random normal is in general not in that plane.
    const Vec3 n = random_direction(rng);
    not_coplanar += std::abs(glm::dot(glm::normalize(glm::cross(l, v)), n)) > 1e-3;
  }
  EXPECT_GT(not_coplanar, 99000);
}

}  // namespace
}  // namespace candela
