// `photon` and `sppm` rendered: the Cornell box against `path` (image mean 1 %, 8 x 8 blocks
// 3 %, plus 5 standard errors); caustic.json's caustic region against `path` within 5 % (plus 5
// standard errors), and against `path --paths "L S+ D E"` for the caustic map alone; sppm's error
// on a mirror caustic with a closed form falling as passes grow; bad input.
#include <gtest/gtest.h>

#include <cmath>

#include "candela/core/error.h"
#include "candela/core/log.h"
#include "candela/integrators/photon.h"
#include "candela/integrators/sppm.h"
#include "candela/render/render_loop.h"
#include "render_util.h"

namespace candela {
namespace {

using test::expect_agreement;
using test::region_estimate;
using test::RegionEstimate;
using test::render;
using test::scene_file;

TEST(PhotonCornellBox, PhotonAndSppmAgreeWithPath) {
  set_log_level(LogLevel::kWarning);
  const auto path = render(scene_file("scenes/cornell_box.json", 64, 64), "path", 512);
  const auto photon = render(scene_file("scenes/cornell_box.json", 64, 64), "photon", 16);
  expect_agreement(path.film(), photon.film(), "photon, final gathering");
  const auto sppm = render(scene_file("scenes/cornell_box.json", 64, 64), "sppm", 64);
  expect_agreement(path.film(), sppm.film(), "sppm, 64 passes");
  set_log_level(LogLevel::kInfo);
}

// render.max_depth 1 is direct light only, for photon and sppm as for path.
TEST(PhotonDepth, MaxDepthOneIsDirectLightAsInPath) {
  set_log_level(LogLevel::kWarning);
  const auto scene = [] {
    auto s = scene_file("scenes/cornell_box.json", 32, 32);
    s->render.max_depth = 1;
    return s;
  };
  const auto path = render(scene(), "path", 256);
  expect_agreement(path.film(), render(scene(), "photon", 64).film(), "photon, max_depth 1");
  expect_agreement(path.film(), render(scene(), "sppm", 64).film(), "sppm, max_depth 1");
  set_log_level(LogLevel::kInfo);
}

// colour_bleeding.json (a red carpet in a white room: light reflected by the carpet tints the
// walls, L D D E) at 32 x 24: photon with final gathering against path, as for the Cornell box.
TEST(PhotonColourBleeding, AgreesWithPath) {
  set_log_level(LogLevel::kWarning);
  const auto path = render(scene_file("scenes/colour_bleeding.json", 32, 24), "path", 1024);
  const auto photon = render(scene_file("scenes/colour_bleeding.json", 32, 24), "photon", 8);
  expect_agreement(path.film(), photon.film(), "photon, colour bleeding");
  set_log_level(LogLevel::kInfo);
}

// The caustic of caustic.json: the pixels where the photon map's caustic estimate (along each
// pixel's centre ray) exceeds a quarter of its largest value.
struct CausticRegion {
  std::vector<char> inside;
  int width = 0, count = 0;
  bool operator()(int x, int y) const { return inside[static_cast<size_t>(y) * width + x] != 0; }
};

CausticRegion caustic_region(const test::Rendered& photon) {
  const auto& integrator = dynamic_cast<const PhotonIntegrator&>(*photon.result.prepared);
  const Scene& s = *photon.scene;
  const Camera camera(s.camera);
  CausticRegion region;
  region.width = s.camera.width;
  std::vector<double> caustic(static_cast<size_t>(s.camera.width) * s.camera.height);
  double largest = 0.0;
  for (int y = 0; y < s.camera.height; ++y)
    for (int x = 0; x < s.camera.width; ++x) {
      Pcg32 rng(static_cast<uint64_t>(y * 1000 + x), 3);
      uint64_t rays = 0;
      const auto parts = integrator.radiance(camera.generate_ray(x + 0.5, y + 0.5), rng, &rays);
      caustic[static_cast<size_t>(y) * s.camera.width + x] = luminance(parts.caustic);
      largest = std::max(largest, luminance(parts.caustic));
    }
  for (double c : caustic) {
    region.inside.push_back(c > 0.25 * largest);
    region.count += c > 0.25 * largest;
  }
  return region;
}

void expect_region_near(const Film& reference, const Film& film, const CausticRegion& region,
                        double rel, const char* what) {
  const RegionEstimate a = region_estimate(reference, 0, 0, film.width(), film.height(), region);
  const RegionEstimate b = region_estimate(film, 0, 0, film.width(), film.height(), region);
  std::printf(
      "%s: caustic region (%d pixels) mean (%.5f, %.5f, %.5f) vs (%.5f, %.5f, %.5f) "
      "+- (%.5f, %.5f, %.5f)\n",
      what, region.count, b.mean.r, b.mean.g, b.mean.b, a.mean.r, a.mean.g, a.mean.b,
      a.standard_error.r, a.standard_error.g, a.standard_error.b);
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(b.mean[c], a.mean[c],
                rel * a.mean[c] + 5.0 * std::hypot(a.standard_error[c], b.standard_error[c]))
        << what << " channel " << c;
}

// caustic.json with the camera narrowed onto the caustic beside the sphere.
std::unique_ptr<Scene> caustic_scene() {
  auto scene = scene_file("scenes/caustic.json", 64, 48);
  scene->camera.look_at = Vec3(-1.6, 0.0, -0.5);
  scene->camera.fov_deg = 16.0;
  return scene;
}

TEST(PhotonCaustic, CausticRegionAgreesWithPath) {
  set_log_level(LogLevel::kWarning);
  const auto photon = render(caustic_scene(), "photon", 16);
  const CausticRegion region = caustic_region(photon);
  ASSERT_GT(region.count, 8);
  const auto path = render(caustic_scene(), "path", 2048);
  expect_region_near(path.film(), photon.film(), region, 0.05, "photon");
  const auto sppm = render(caustic_scene(), "sppm", 64);
  expect_region_near(path.film(), sppm.film(), region, 0.05, "sppm");
  // The caustic map alone against path tracing restricted to the caustic's light paths: the
  // photon image's caustic part at the same pixels equals `path --paths "L S+ D E"`.
  auto caustic_only = caustic_scene();
  caustic_only->render.paths = "L S+ D E";
  const auto lpe = render(std::move(caustic_only), "path", 2048);
  const auto& integrator = dynamic_cast<const PhotonIntegrator&>(*photon.result.prepared);
  const Camera camera(photon.scene->camera);
  Film caustic_film(64, 48);
  for (int pass = 0; pass < 64; ++pass)
    for (int y = 0; y < 48; ++y)
      for (int x = 0; x < 64; ++x) {
        Pcg32 rng;
        const Ray ray = progressive_camera_ray(camera, 1, x, y, 64, pass, &rng);
        uint64_t rays = 0;
        caustic_film.add_sample(x, y, integrator.radiance(ray, rng, &rays).caustic);
      }
  expect_region_near(lpe.film(), caustic_film, region, 0.05, "caustic map vs path L S+ D E");
  set_log_level(LogLevel::kInfo);
}

// --- A mirror caustic with a closed form: a point light I at height 1 over a diffuse floor
// (rho = 0.5) under a horizontal mirror (reflectance 0.9) at height 2. With max_depth 2 the
// floor receives direct light I cos / d^2 and the mirror's caustic, the light of the mirror image
// at height 3 times the reflectance: L = rho/pi (I / d^3 + 0.9 I 3 / d'^3), d, d' the distances
// to (0, 1, 0) and (0, 3, 0). Path tracing cannot render it (a point light seen in a mirror).
TEST(SppmConvergence, MirrorCausticErrorFallsWithPasses) {
  set_log_level(LogLevel::kWarning);
  const char* json = R"({
    "camera": {"position": [0, 1.2, 4.5], "look_at": [0, 0, 0], "fov": 40, "resolution": [48, 48]},
    "render": {"max_depth": 2, "sppm": {"photons": 100000, "radius": 0.1}},
    "materials": {"floor": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]},
                  "mirror": {"type": "mirror", "reflectance": [0.9, 0.9, 0.9]}},
    "lights": [{"type": "point", "position": [0, 1, 0], "intensity": [1, 1, 1],
                "attenuation": [0, 0, 1]}],
    "shapes": [
      {"type": "quad", "material": "floor", "vertices": [[-4, 0, 4], [4, 0, 4], [4, 0, -4], [-4, 0, -4]]},
      {"type": "quad", "material": "mirror", "vertices": [[-4, 2, -4], [4, 2, -4], [4, 2, 3], [-4, 2, 3]]}]})";
  const auto scene = [&] {
    return std::make_unique<Scene>(load_scene_from_string(json, "mirror.json"));
  };
  // The expected radiance of the floor point each pixel's centre ray sees directly.
  const Scene reference_scene = load_scene_from_string(json, "mirror.json");
  const Camera camera(reference_scene.camera);
  std::vector<double> truth(48 * 48, -1.0);
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 48; ++x) {
      const Ray r = camera.generate_ray(x + 0.5, y + 0.5);
      if (!(r.direction.y < 0.0)) continue;
      const Vec3 p = r.at(-r.origin.y / r.direction.y);
      if (std::abs(p.x) > 1.5 || std::abs(p.z) > 1.5) continue;
      const double d = std::hypot(p.x, 1.0, p.z), dm = std::hypot(p.x, 3.0, p.z);
      truth[y * 48 + x] = 0.5 / kPi * (1.0 / (d * d * d) + 0.9 * 3.0 / (dm * dm * dm));
    }
  double previous = kInfinity;
  for (const int passes : {2, 8, 32}) {
    const auto sppm = render(scene(), "sppm", passes);
    double sum_sq = 0.0, sum_rel = 0.0;
    int n = 0;
    for (int y = 0; y < 48; ++y)
      for (int x = 0; x < 48; ++x) {
        const double t = truth[y * 48 + x];
        if (t < 0.0) continue;
        const double rel = sppm.film().pixel(x, y).r / t - 1.0;
        sum_sq += rel * rel;
        sum_rel += rel;
        ++n;
      }
    const double rmse = std::sqrt(sum_sq / n);
    std::printf("sppm %2d passes: relative RMSE %.4f, mean relative error %+.4f over %d pixels\n",
                passes, rmse, sum_rel / n, n);
    EXPECT_LT(rmse, previous) << passes << " passes";
    previous = rmse;
  }
  EXPECT_LT(previous, 0.05);
  set_log_level(LogLevel::kInfo);
}

// --- mode direct_visualisation: the global map's estimate at the first hit. A plane (rho = 0.5)
// under a point light (I = 1, h = 1) seen from above: L = rho I cos(theta) / (pi d^2) (FORMULAS.md
// section 8), the k-NN estimate unbiased up to O(r_k^2) (r_k ~ 0.02 here: 0.03 %) with relative
// noise ~ 1/sqrt(k) per pixel; the mean ratio over the pixels within 5 standard errors.
TEST(PhotonDirectVisualisation, GlobalMapEstimateMatchesTheClosedForm) {
  set_log_level(LogLevel::kWarning);
  const char* json = R"({
    "camera": {"type": "orthographic", "position": [0, 3, 0], "look_at": [0, 0, 0], "up": [0, 0, -1],
               "height": 1.0, "resolution": [16, 16]},
    "render": {"spp": 1, "photon": {"mode": "direct_visualisation", "count": 2000000,
                                    "caustic_count": 0, "k": 200, "max_radius": 1}},
    "materials": {"grey": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]}},
    "lights": [{"type": "point", "position": [0, 1, 0], "intensity": [1, 1, 1]}],
    "shapes": [{"type": "quad", "material": "grey",
                "vertices": [[-200, 0, 200], [200, 0, 200], [200, 0, -200], [-200, 0, -200]]}]})";
  const auto r = test::render_json(json, {}, "photon");
  const Camera camera(r.scene->camera);
  double sum = 0.0, sum_sq = 0.0;
  int n = 0;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      const Ray ray = camera.generate_ray(x + 0.5, y + 0.5);
      const Vec3 p = ray.at(-ray.origin.y / ray.direction.y);
      const double d2 = 1.0 + p.x * p.x + p.z * p.z;
      const double truth = 0.5 / kPi / (d2 * std::sqrt(d2));
      const double ratio = r.film().pixel(x, y).r / truth;
      sum += ratio;
      sum_sq += ratio * ratio;
      ++n;
    }
  const double mean = sum / n, se = std::sqrt((sum_sq / n - mean * mean) / (n - 1));
  std::printf("direct visualisation: mean ratio %.5f, standard error %.5f over %d pixels\n", mean,
              se, n);
  EXPECT_NEAR(mean, 1.0, 5.0 * se);
  EXPECT_LT(se, 0.01);
  set_log_level(LogLevel::kInfo);
}

TEST(SppmInput, ResumeIsRefusedWithAClearError) {
  auto scene = scene_file("scenes/cornell_box.json", 16, 16);
  scene->render.integrator = "sppm";
  RenderControl control;
  control.spp = 1;
  try {
    render_scene(*scene, control, "/nonexistent.ckpt");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot resume"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace candela
