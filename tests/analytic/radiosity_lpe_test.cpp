// Light path expressions in `radiosity` (docs/LPE.md, "radiosity"): in a closed box of uniform
// emission E and reflectance rho every Neumann term is known, b_k = rho^k E, so each expression's
// image is a closed form (L D^k E shows rho^k E / pi); layers of disjoint expressions sum to the
// image in every display mode; in final_gather display `L D E` is direct light, as `local`
// (model brdf, shadows) computes it; expressions outside L D* E are black; an expression the
// hierarchical solver cannot separate is an error naming method full.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <array>
#include <cmath>

#include "candela/core/error.h"
#include "film_stats.h"
#include "lpe_render.h"

namespace candela {
namespace {

using test::region_estimate;
using test::RegionEstimate;
using test::render_lpe;
using test::Rendered;

constexpr double kE = 1.0, kRho = 0.6;  // emitted radiosity (W/m^2) and reflectance

// Six inward-facing emitting diffuse quads around the camera (as radiosity_test's closed box).
std::string closed_box() {
  const std::string shapes = test::closed_box_quads("m");
  return fmt::format(R"({{
    "camera": {{"position": [0.2, -0.1, 0.9], "look_at": [-0.3, 0.2, -1], "fov": 70, "resolution": [16, 16]}},
    "render": {{"spp": 2, "radiosity": {{"patches": 200, "tolerance": 1e-9}}}},
    "materials": {{"m": {{"type": "diffuse", "albedo": [{r}, {r}, {r}], "emission": [{l}, {l}, {l}]}}}},
    "shapes": [{s}]}})",
                     fmt::arg("r", kRho), fmt::arg("l", kE / kPi), fmt::arg("s", shapes));
}

void expect_uniform(const Film& f, double radiance, double relative, const std::string& what) {
  for (int y = 0; y < f.height(); ++y)
    for (int x = 0; x < f.width(); ++x)
      ASSERT_NEAR(f.pixel(x, y).g, radiance, relative * radiance) << what << " " << x << "," << y;
}

TEST(RadiosityLpe, ClosedBoxBounceTermsAreRhoToTheK) {
  // Hemicube rows of a closed box sum to 1 (float storage: 2e-6, as radiosity_test), so the
  // Neumann terms are rho^k E exactly and L D^k E shows rho^k E / pi.
  const std::string json = closed_box();
  const double l = kE / kPi, r = kRho;
  const struct {
    const char* expression;
    double radiance;
  } cases[] = {
      {"L E", l},
      {"L D E", r * l},
      {"L D D E", r * r * l},
      {"L D D+ E", r * r * l / (1 - r)},  // cofinite: B - E less b_1
      {"L (D D)* E", l / (1 - r * r)},    // periodic: even k, summed to the tolerance
      {"L D (D D D)* E", r * l / (1 - r * r * r)},
      {"L .* E", l / (1 - r)},  // everything: B / pi
  };
  for (const char* mode : {"flat", "smooth"})
    for (const auto& c : cases) {
      const Rendered img = render_lpe(json, "radiosity", c.expression, {},
                                      {fmt::format("radiosity.display={}", mode)});
      expect_uniform(img.film(), c.radiance, 2e-6, fmt::format("{} {}", mode, c.expression));
    }
  // Final gather: the gathered patch values carry one more D; L D D+ E is rho times the mean of
  // (B - E) / pi over rays that all hit uniform patches: exact. L D E is the direct light of the
  // emitting walls, rho L_e in expectation (next-event estimation of one wall point per sample,
  // noisy next to the edges: 5 standard errors).
  const std::vector<std::string> fg = {"radiosity.display=final_gather", "radiosity.final_gather=8",
                                       "spp=8"};
  expect_uniform(render_lpe(json, "radiosity", "L D D+ E", {}, fg).film(), r * r * l / (1 - r),
                 2e-6, "final_gather L D D+ E");
  expect_uniform(render_lpe(json, "radiosity", "L E", {}, fg).film(), l, 1e-12, "final_gather L E");
  const RegionEstimate direct =
      test::image_estimate(render_lpe(json, "radiosity", "L D E", {}, fg).film());
  std::printf("final_gather L D E: %.6f +- %.2g, expected %.6f\n", direct.mean.g,
              direct.standard_error.g, r * l);
  EXPECT_NEAR(direct.mean.g, r * l, 5.0 * direct.standard_error.g);
  // Not vacuous: the bound tells direct light from direct light plus the emitter seen (L E).
  EXPECT_GT(std::abs(direct.mean.g - (l + r * l)), 5.0 * direct.standard_error.g);
}

double worst_layer_sum_difference(const Film& f) {
  double worst = 0.0;
  for (int y = 0; y < f.height(); ++y)
    for (int x = 0; x < f.width(); ++x) {
      Color sum(0.0);
      for (size_t i = 0; i < f.layer_names().size(); ++i) sum += f.layer_pixel(x, y, i);
      for (int c = 0; c < 3; ++c)
        worst = std::max(
            worst, std::abs(sum[c] - f.pixel(x, y)[c]) / std::max(1.0, std::abs(f.pixel(x, y)[c])));
    }
  return worst;
}

TEST(RadiosityLpe, DisjointLayersSumToTheImageInEveryDisplayMode) {
  const std::string cornell =
      test::read_text(std::string(CANDELA_SOURCE_DIR) + "/scenes/cornell_box.json");
  const std::vector<std::pair<std::string, std::string>> layers = {
      {"emitted", "L E"}, {"direct", "L D E"}, {"two", "L D D E"}, {"more", "L D D D+ E"}};
  for (const char* mode : {"flat", "smooth", "final_gather", "two_pass"}) {
    const Rendered r =
        render_lpe(cornell, "radiosity", "", layers,
                   {fmt::format("radiosity.display={}", mode), "radiosity.patches=300",
                    "radiosity.final_gather=4", "spp=2", "resolution=32"});
    const double worst = worst_layer_sum_difference(r.film());
    std::printf("%s: 4 layers sum to the image, largest difference %.3g\n", mode, worst);
    EXPECT_LE(worst, 1e-12) << mode;
    // Every layer holds light, so a dropped class would show.
    for (size_t i = 0; i < layers.size(); ++i) {
      double sum = 0.0;
      for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) sum += r.film().layer_pixel(x, y, i).g;
      EXPECT_GT(sum, 0.0) << mode << " " << layers[i].first;
    }
  }
}

// Diffuse surfaces under a point and a spot light, no emitters.
const char* kPointLit = R"({
  "camera": {"position": [0, 2, 6], "look_at": [0, 0.5, 0], "fov": 40, "resolution": [32, 32]},
  "render": {"spp": 16, "local": {"model": "brdf", "shadows": true},
             "radiosity": {"display": "final_gather", "final_gather": 4, "patches": 400}},
  "materials": {"white": {"type": "diffuse", "albedo": [0.8, 0.8, 0.8]},
                "red": {"type": "diffuse", "albedo": [0.7, 0.2, 0.1]}},
  "lights": [{"type": "point", "position": [2, 4, 3], "intensity": [20, 18, 15]},
             {"type": "spot", "position": [-2, 3, 1], "direction": [0.5, -1, -0.2],
              "intensity": [10, 10, 14], "cutoff": 35, "exponent": 4}],
  "shapes": [
    {"type": "quad", "vertices": [[-3, 0, -3], [-3, 0, 3], [3, 0, 3], [3, 0, -3]], "material": "white"},
    {"type": "quad", "vertices": [[-3, 0, -3], [3, 0, -3], [3, 3, -3], [-3, 3, -3]], "material": "red"}]})";

TEST(RadiosityLpe, FinalGatherDirectLightEqualsLocal) {
  // In final_gather display L D E is rho/pi times the point lights' irradiance with a shadow
  // ray: `local`'s brdf model. Every 8x8 block within 5 standard errors (both jitter the pixel).
  const Rendered radiosity = render_lpe(kPointLit, "radiosity", "L D E");
  const Rendered local = render_lpe(kPointLit, "local", "");
  for (int by = 0; by < 32; by += 8)
    for (int bx = 0; bx < 32; bx += 8) {
      const RegionEstimate a = region_estimate(radiosity.film(), bx, by, bx + 8, by + 8);
      const RegionEstimate b = region_estimate(local.film(), bx, by, bx + 8, by + 8);
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(a.mean[c], b.mean[c],
                    5.0 * std::hypot(a.standard_error[c], b.standard_error[c]) + 1e-9)
            << "block " << bx << "," << by << " channel " << c;
    }
  // Not vacuous: the wall lights the floor, so the whole image is brighter.
  const double all = test::image_estimate(render_lpe(kPointLit, "radiosity", "").film()).mean.r;
  const double direct = test::image_estimate(radiosity.film()).mean.r;
  std::printf("radiosity: all %.5f, L D E %.5f\n", all, direct);
  EXPECT_GT(all, 1.01 * direct);
}

TEST(RadiosityLpe, ExpressionsOutsideLDStarEAreBlack) {
  for (const char* e : {"L S+ D E", "L G E", "L D S E"}) {
    const Rendered r = render_lpe(kPointLit, "radiosity", e, {}, {"spp=1"});
    EXPECT_EQ(test::image_estimate(r.film()).mean, Color(0.0)) << e;
  }
}

TEST(RadiosityLpe, HierarchicalNeedsMethodFullToSeparateBounces) {
  const std::vector<std::string> hierarchical = {"radiosity.method=hierarchical", "spp=1"};
  try {
    render_lpe(kPointLit, "radiosity", "L D D E", {}, hierarchical);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("method full"), std::string::npos) << e.what();
  }
  // What needs no individual term works: L D E in final_gather display, and everything else.
  EXPECT_NO_THROW(
      render_lpe(kPointLit, "radiosity", "", {{"d", "L D E"}, {"i", "L D D+ E"}}, hierarchical));
}

}  // namespace
}  // namespace candela
