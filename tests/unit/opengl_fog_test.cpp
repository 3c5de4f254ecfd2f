// OpenGL 2.1 fog (specification section 3.10; integrators/opengl_fog.h): the factor of each mode
// against its closed form, the clamp to [0, 1], and the blend C = f C_r + (1 - f) C_f.
#include <gtest/gtest.h>

#include <cmath>

#include "candela/integrators/opengl_fog.h"

namespace candela {
namespace {

Fog make_fog(Fog::Mode mode, double density, double start, double end) {
  Fog f;
  f.mode = mode;
  f.density = density;
  f.start = start;
  f.end = end;
  return f;
}

TEST(OpenGLFog, LinearIsEndMinusZOverEndMinusStartClamped) {
  const Fog fog = make_fog(Fog::Mode::kLinear, 1.0, 2.0, 10.0);
  EXPECT_DOUBLE_EQ(fog_factor(fog, 2.0), 1.0);        // at start: no fog
  EXPECT_DOUBLE_EQ(fog_factor(fog, 10.0), 0.0);       // at end: all fog
  EXPECT_DOUBLE_EQ(fog_factor(fog, 4.0), 6.0 / 8.0);  // (10 - 4) / (10 - 2)
  EXPECT_DOUBLE_EQ(fog_factor(fog, 7.5), 2.5 / 8.0);
  EXPECT_DOUBLE_EQ(fog_factor(fog, 0.5), 1.0);   // nearer than start: 1.1875 clamped
  EXPECT_DOUBLE_EQ(fog_factor(fog, 25.0), 0.0);  // beyond end: -1.875 clamped
  // end < start is allowed by OpenGL: the fog thins with distance.
  const Fog reversed = make_fog(Fog::Mode::kLinear, 1.0, 10.0, 2.0);
  EXPECT_DOUBLE_EQ(fog_factor(reversed, 4.0), (2.0 - 4.0) / (2.0 - 10.0));
}

TEST(OpenGLFog, ExpIsExpOfMinusDensityZ) {
  const Fog fog = make_fog(Fog::Mode::kExp, 0.3, 0.0, 1.0);
  for (double z : {0.0, 0.5, 1.0, 3.0, 10.0})
    EXPECT_DOUBLE_EQ(fog_factor(fog, z), std::exp(-0.3 * z)) << z;
  EXPECT_DOUBLE_EQ(fog_factor(fog, 0.0), 1.0);
  // Start and end do not enter exp fog.
  EXPECT_DOUBLE_EQ(fog_factor(make_fog(Fog::Mode::kExp, 0.3, 5.0, 6.0), 2.0), std::exp(-0.6));
  // Density 0: no fog at any distance.
  EXPECT_DOUBLE_EQ(fog_factor(make_fog(Fog::Mode::kExp, 0.0, 0.0, 1.0), 1e9), 1.0);
}

TEST(OpenGLFog, Exp2IsExpOfMinusDensityZSquared) {
  const Fog fog = make_fog(Fog::Mode::kExp2, 0.25, 0.0, 1.0);
  for (double z : {0.0, 1.0, 2.0, 4.0, 8.0})
    EXPECT_DOUBLE_EQ(fog_factor(fog, z), std::exp(-(0.25 * z) * (0.25 * z))) << z;
  EXPECT_NEAR(fog_factor(fog, 4.0), std::exp(-1.0), 1e-15);  // density z = 1
}

TEST(OpenGLFog, DefaultsAreOpenGLs) {
  const Fog fog;  // OpenGL 2.1 table 6.8: EXP, density 1, start 0, end 1, colour (0, 0, 0)
  EXPECT_EQ(fog.mode, Fog::Mode::kExp);
  EXPECT_EQ(fog.density, 1.0);
  EXPECT_EQ(fog.start, 0.0);
  EXPECT_EQ(fog.end, 1.0);
  EXPECT_EQ(fog.color, Color(0.0));
  EXPECT_DOUBLE_EQ(fog_factor(fog, 2.0), std::exp(-2.0));
}

TEST(OpenGLFog, BlendIsFTimesColourPlusOneMinusFTimesFogColour) {
  Fog fog = make_fog(Fog::Mode::kLinear, 1.0, 0.0, 4.0);
  fog.color = Color(0.5, 0.6, 0.7);
  const Color c(1.0, 0.2, 0.0);
  const Color out = apply_fog(fog, c, 1.0);  // f = 3/4
  EXPECT_DOUBLE_EQ(out.r, 0.75 * 1.0 + 0.25 * 0.5);
  EXPECT_DOUBLE_EQ(out.g, 0.75 * 0.2 + 0.25 * 0.6);
  EXPECT_DOUBLE_EQ(out.b, 0.75 * 0.0 + 0.25 * 0.7);
  EXPECT_EQ(apply_fog(fog, c, 100.0), fog.color);  // f = 0
  EXPECT_EQ(apply_fog(fog, c, 0.0), c);            // f = 1
}

TEST(OpenGLFog, DistanceIsEuclideanFromTheEye) {
  CameraDesc camera;
  camera.position = Vec3(1, 2, 3);
  camera.look_at = Vec3(1, 2, 0);
  // A point off the view axis: radial distance 5, eye-plane depth only 4.
  EXPECT_DOUBLE_EQ(fog_distance(camera, Vec3(4, 2, -1)), 5.0);
}

}  // namespace
}  // namespace candela
