// Fresnel, Schlick, conductor Fresnel and the GGX terms against ../shared/verify/FORMULAS.md
// (sections 2 and 6), and the OpenGL coefficients of each material type (DESIGN.md section 2).
#include <gtest/gtest.h>

#include "candela/core/rng.h"
#include "candela/core/sampling.h"
#include "candela/materials/brdf.h"
#include "candela/materials/fresnel.h"
#include "candela/materials/opengl_coefficients.h"

namespace candela {
namespace {

double cosd(double deg) {
  return std::cos(radians(deg));
}

TEST(Fresnel, DielectricAirToGlassTable) {
  const double theta[] = {0, 15, 30, 45, 60, 70, 75, 80, 85, 89};
  const double f15[] = {0.04,     0.0400808, 0.0415226, 0.0502399, 0.0891867,
                        0.171043, 0.253061,  0.387704,  0.6128,    0.904185};
  const double s15[] = {0.04,     0.04,    0.0400414, 0.0420693, 0.07,
                        0.158395, 0.25473, 0.40991,   0.648492,  0.919102};
  const double f133[] = {0.0200593, 0.0201137, 0.0211125, 0.0275214, 0.0591256,
                         0.132657,  0.211427,  0.346916,  0.582728,  0.896047};
  const double s133[] = {0.0200593, 0.0200594, 0.0201016, 0.0221716, 0.0506825,
                         0.140914,  0.239249,  0.397653,  0.64119,   0.917422};
  for (int i = 0; i < 10; ++i) {
    EXPECT_NEAR(fresnel_dielectric(cosd(theta[i]), 1.5), f15[i], 1e-6) << theta[i];
    EXPECT_NEAR(fresnel_schlick(cosd(theta[i]), 1.5), s15[i], 1e-6) << theta[i];
    EXPECT_NEAR(fresnel_dielectric(cosd(theta[i]), 1.33), f133[i], 1e-6) << theta[i];
    EXPECT_NEAR(fresnel_schlick(cosd(theta[i]), 1.33), s133[i], 1e-6) << theta[i];
  }
}

TEST(Fresnel, DielectricFromInsideAndTIR) {
  // Negative cosine = arriving from inside the glass (FORMULAS.md "Inside" table).
  const double theta[] = {0, 20, 30, 40, 41, 45, 60};
  const double f15[] = {0.04, 0.0417285, 0.0551902, 0.245291, 0.379751, 1, 1};
  const double s15[] = {0.04, 0.0400547, 0.0442703, 0.245583, 0.400976, 1, 1};
  const double f133[] = {0.0200593, 0.0207233, 0.0250899, 0.0542474, 0.0624040, 0.134187, 1};
  for (int i = 0; i < 7; ++i) {
    EXPECT_NEAR(fresnel_dielectric(-cosd(theta[i]), 1.5), f15[i], 1e-6) << theta[i];
    EXPECT_NEAR(fresnel_schlick(-cosd(theta[i]), 1.5), s15[i], 1e-6) << theta[i];
    EXPECT_NEAR(fresnel_dielectric(-cosd(theta[i]), 1.33), f133[i], 1e-6) << theta[i];
  }
  // Critical angle asin(1/1.5) = 41.8103 deg: just below it transmits, just above reflects all.
  EXPECT_LT(fresnel_dielectric(-cosd(41.81), 1.5), 1.0);
  EXPECT_EQ(fresnel_dielectric(-cosd(41.811), 1.5), 1.0);
}

TEST(Fresnel, ReciprocityAcrossTheInterface) {
  // F(1 -> 1.5 at 50 deg) equals F(1.5 -> 1 at theta_t).
  const double theta_t = std::asin(std::sin(radians(50.0)) / 1.5);
  EXPECT_NEAR(fresnel_dielectric(cosd(50.0), 1.5), fresnel_dielectric(-std::cos(theta_t), 1.5),
              1e-15);
}

TEST(Fresnel, ConductorTestValues) {
  const double theta[] = {0, 30, 60, 80, 89};
  const double f[] = {0.923372, 0.922938, 0.918411, 0.938558, 0.992126};
  for (int i = 0; i < 5; ++i)
    EXPECT_NEAR(fresnel_conductor(cosd(theta[i]), Color(0.2), Color(3.0)).g, f[i], 1e-6);
}

TEST(Ggx, DistributionIsNormalisedAndAlphaOneIsUniform) {
  // int D(h) cos(theta_h) dw_h = 1 (FORMULAS.md section 6), by midpoint quadrature in mu.
  for (double alpha : {0.1, 0.25, 0.5, 1.0}) {
    const int n = 200000;
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
      const double mu = (i + 0.5) / n;
      sum += ggx_d(mu, alpha) * mu * 2.0 * kPi / n;
    }
    EXPECT_NEAR(sum, 1.0, 2e-4) << alpha;
  }
  EXPECT_NEAR(ggx_d(0.3, 1.0), kInvPi, 1e-15);
}

TEST(Brdf, LambertAndNormalisedPhong) {
  const Scene scene;  // no textures
  const Vec2 uv(0.0);
  const Vec3 n(0, 0, 1);
  const Material lambert{"d", DiffuseMaterial{Color(0.5)}, Color(0.0), false};
  EXPECT_NEAR(eval_brdf(lambert, scene, uv, n, glm::normalize(Vec3(1, 0, 1)), n).r, 0.159155, 1e-6);
  // Modified Phong k_s (n+2)/(2 pi) cos^n(alpha): at normal incidence its albedo is 1
  // (FORMULAS.md section 6), checked by Monte Carlo-free quadrature over the hemisphere.
  const Material phong{"p", PhongMaterial{Color(0.0), Color(0.0), Color(1.0), 10.0, Color(0.0)},
                       Color(0.0), false};
  double albedo = 0.0;
  const int nt = 2000, np = 64;
  for (int i = 0; i < nt; ++i)
    for (int j = 0; j < np; ++j) {
      const double theta = (i + 0.5) / nt * kPi / 2, phi = (j + 0.5) / np * 2 * kPi;
      const Vec3 wi(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                    std::cos(theta));
      albedo += eval_brdf(phong, scene, uv, n, wi, n).r * std::cos(theta) * std::sin(theta) *
                (kPi / 2 / nt) * (2 * kPi / np);
    }
  EXPECT_NEAR(albedo, 1.0, 1e-4);
  // Below the surface there is no reflection.
  EXPECT_EQ(eval_brdf(lambert, scene, uv, n, Vec3(0, 0, -1), n).r, 0.0);
}

TEST(OpenGLCoefficientsTest, TableOfDesignMd) {
  const Scene scene;  // no textures
  const Vec2 uv(0.0);
  const Material d{"d", DiffuseMaterial{Color(0.7)}, Color(1, 2, 3), false};
  const auto kd = opengl_coefficients(d, scene, uv, true);
  EXPECT_EQ(kd.ambient, Color(0.7));
  EXPECT_EQ(kd.diffuse, Color(0.7));
  EXPECT_EQ(kd.specular, Color(0.0));
  EXPECT_EQ(kd.emission, Color(1, 2, 3));
  EXPECT_EQ(opengl_coefficients(d, scene, uv, false).emission, Color(0.0));  // front side only
  Material two = d;
  two.two_sided = true;
  EXPECT_EQ(opengl_coefficients(two, scene, uv, false).emission, Color(1, 2, 3));
  const Material m{"m", MirrorMaterial{Color(0.9)}, Color(0.0), false};
  EXPECT_EQ(opengl_coefficients(m, scene, uv, true).diffuse, Color(0.0));
  const Material p{"p", PhongMaterial{Color(0.2), Color(1, 0.8, 0), Color(1), 100, Color(0)},
                   Color(0.0), false};
  EXPECT_EQ(opengl_coefficients(p, scene, uv, true).shininess, 100.0);
  EXPECT_EQ(opengl_coefficients(p, scene, uv, true).diffuse, Color(1, 0.8, 0));
}

}  // namespace
}  // namespace candela
