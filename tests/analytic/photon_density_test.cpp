// The photon map's radiance estimate (photon/density_estimate.h) on a diffuse plane under a point
// light, against ../shared/verify/FORMULAS.md section 8: I = 1 W/sr at h = 1 above a plane of
// rho = 0.5, L = rho I cos(theta) / (pi d^2). With a fixed radius r the expectation is known
// exactly, E[L] = (rho/pi) Phi (1 - h / sqrt(h^2 + r^2)) / (2 pi r^2); with k nearest neighbours
// each estimate is unbiased up to O(r_k^2) and has relative noise ~ 1/sqrt(k), so the mean ratio
// to the closed form over many independent query points is tested within 5 of its standard
// errors, for each filter. A light with attenuation (1, 0, 0) (no falloff) gives rho I cos / pi.
#include <gtest/gtest.h>

#include <cmath>

#include "candela/photon/density_estimate.h"
#include "candela/photon/photon_tracer.h"
#include "candela/scene/scene_json.h"

namespace candela {
namespace {

struct Plane {
  Scene scene;
  Accel accel;
  LightSampler lights;
  PhotonMaps maps;
  Plane(const std::string& attenuation, uint64_t photons)
      : scene(load_scene_from_string(
            R"({"camera": {"position": [0, 5, 5], "look_at": [0, 0, 0], "fov": 40, "resolution": [8, 8]},
                "materials": {"grey": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]}},
                "lights": [{"type": "point", "position": [0, 1, 0], "intensity": [1, 1, 1],
                            "attenuation": )" +
                attenuation + R"(}],
                "shapes": [{"type": "quad", "material": "grey",
                  "vertices": [[-200, 0, 200], [200, 0, 200], [200, 0, -200], [-200, 0, -200]]}]})",
            "plane.json")),
        accel(scene),
        lights(scene, accel.bounds()) {
    PhotonMapOptions o;
    o.global_photons = photons;
    o.caustic_photons = 0;
    o.max_depth = 0;  // photons reflected by the plane leave the scene anyway
    o.seed = 17;
    maps = build_photon_maps(PhotonContext{scene, accel, lights}, o);
  }
  Color estimate(const EstimateOptions& o, const Vec3& x) const {
    const Bsdf bsdf(scene.materials[0], scene, Vec2(0.0), Vec3(0, 1, 0), true);
    std::vector<PhotonNeighbor> scratch;
    return radiance_estimate(maps.global, o, x, Vec3(0, 1, 0), Vec3(0, 1, 0), bsdf, &scratch);
  }
};

TEST(PhotonDensity, FixedRadiusBoxEstimateHasTheExactExpectation) {
  const Plane plane("[0, 0, 1]", 2000000);
  EstimateOptions o;
  o.k = 1 << 30;  // never reached: a fixed-radius estimate
  o.max_radius = 0.1;
  o.filter = PhotonFilter::kBox;
  const double L = plane.estimate(o, Vec3(0.0)).r;
  const double phi = 4.0 * kPi, h = 1.0, r = 0.1;
  const double expected =
      (0.5 / kPi) * phi * (1.0 - h / std::sqrt(h * h + r * r)) / (2 * kPi * r * r);
  EXPECT_NEAR(expected, 0.157971, 1e-6);  // FORMULAS.md's table
  // Poisson: relative standard error 1 / sqrt(expected count), count = N (1 - h/sqrt(h^2+r^2))/2.
  const double count = 2e6 * (1.0 - h / std::sqrt(h * h + r * r)) / 2.0;
  std::printf("fixed radius 0.1: %.6f, expected %.6f (true radiance 0.159155), %.0f photons\n", L,
              expected, count);
  EXPECT_NEAR(L, expected, 5.0 * expected / std::sqrt(count));
}

// The mean over an 8 x 8 grid of query points (0.14 apart, beyond two k-NN radii) of the
// estimate's ratio to the closed form.
void expect_knn_ratio(const Plane& plane, PhotonFilter filter, bool falloff, const char* what) {
  EstimateOptions o;
  o.k = 400;
  o.max_radius = 1.0;
  o.filter = filter;
  double sum = 0.0, sum_sq = 0.0;
  int n = 0;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j) {
      const Vec3 x(-0.5 + i / 7.0, 0.0, -0.5 + j / 7.0);
      const double d2 = 1.0 + x.x * x.x + x.z * x.z, cos_theta = 1.0 / std::sqrt(d2);
      const double truth = 0.5 / kPi * cos_theta / (falloff ? d2 : 1.0);
      const double ratio = plane.estimate(o, x).r / truth;
      sum += ratio;
      sum_sq += ratio * ratio;
      ++n;
    }
  const double mean = sum / n;
  const double se = std::sqrt((sum_sq / n - mean * mean) / (n - 1));
  std::printf("%s: mean ratio %.5f, standard error %.5f\n", what, mean, se);
  EXPECT_NEAR(mean, 1.0, 5.0 * se) << what;
  EXPECT_LT(se, 0.01) << what;  // ~ 1/sqrt(k * 64): the test is sharp enough to see a 5 % error
}

TEST(PhotonDensity, NearestNeighbourEstimatesMatchTheClosedFormForEachFilter) {
  const Plane plane("[0, 0, 1]", 2000000);
  expect_knn_ratio(plane, PhotonFilter::kBox, true, "box, k = 400");
  expect_knn_ratio(plane, PhotonFilter::kCone, true, "cone k_c = 1.1, k = 400");
  expect_knn_ratio(plane, PhotonFilter::kEpanechnikov, true, "epanechnikov, k = 400");
}

TEST(PhotonDensity, AttenuationOtherThanInverseSquareIsHonoured) {
  // f(d) = 1 / (1 + 0 d + 0 d^2): E = I cos(theta), no falloff (DESIGN.md's attenuation).
  const Plane plane("[1, 0, 0]", 2000000);
  expect_knn_ratio(plane, PhotonFilter::kCone, false, "no falloff, cone, k = 400");
}

TEST(PhotonDensity, FilterWeightsIntegrateToOne) {
  // The integral of W/A over the disk of radius r, by the midpoint rule in the radius.
  for (const PhotonFilter f :
       {PhotonFilter::kBox, PhotonFilter::kCone, PhotonFilter::kEpanechnikov}) {
    EstimateOptions o;
    o.filter = f;
    const double r = 0.3;
    double integral = 0.0;
    const int n = 100000;
    for (int i = 0; i < n; ++i) {
      const double d = (i + 0.5) / n * r;
      integral += filter_weight(o, d * d, r) * 2.0 * kPi * d * (r / n);
    }
    EXPECT_NEAR(integral, 1.0, 1e-8);
  }
}

}  // namespace
}  // namespace candela
