// Light path expressions in `path` (docs/LPE.md): layers of disjoint expressions that cover all
// paths sum to the image exactly; `--paths "L .* E"` is the image itself; `--paths "L D E"`
// equals `local` (model brdf, shadows) for point lights and `--paths "L D? S* E"` equals
// `whitted` (model brdf) on a scene with glass and a mirror, within 5 standard errors per block.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>

#include "candela/core/error.h"
#include "film_stats.h"
#include "lpe_render.h"

namespace candela {
namespace {

using test::region_estimate;
using test::RegionEstimate;

using test::Rendered;

Rendered render(const std::string& json, const std::string& integrator, const std::string& paths,
                const std::vector<std::pair<std::string, std::string>>& layers = {},
                const std::vector<std::string>& sets = {}) {
  return test::render_lpe(json, integrator, paths, layers, sets);
}

// Glossy, diffuse and delta materials, an area light, a point light and an environment.
const char* kMixed = R"({
  "camera": {"position": [0, 1.5, 5], "look_at": [0, 0.6, 0], "fov": 40, "resolution": [24, 24]},
  "render": {"spp": 16, "max_depth": 6},
  "materials": {"floor": {"type": "rough", "base": [0.6, 0.5, 0.4], "roughness": 0.4, "metallic": 0},
                "phong": {"type": "phong", "diffuse": [0.4, 0.4, 0.2], "specular": [0.4, 0.4, 0.4],
                          "shininess": 30},
                "glass": {"type": "dielectric", "ior": 1.5},
                "metal": {"type": "conductor", "preset": "gold", "roughness": 0.3},
                "lamp": {"type": "diffuse", "albedo": [0, 0, 0], "emission": [5, 5, 5]}},
  "lights": [{"type": "point", "position": [2, 3, 2], "intensity": [4, 4, 4]},
             {"type": "environment", "radiance": [0.2, 0.25, 0.3]}],
  "shapes": [
    {"type": "quad", "vertices": [[-3, 0, -3], [-3, 0, 3], [3, 0, 3], [3, 0, -3]], "material": "floor"},
    {"type": "sphere", "center": [-0.9, 0.5, 0], "radius": 0.5, "material": "glass"},
    {"type": "sphere", "center": [0.3, 0.5, -0.4], "radius": 0.5, "material": "metal"},
    {"type": "sphere", "center": [1.2, 0.4, 0.6], "radius": 0.4, "material": "phong"},
    {"type": "quad", "vertices": [[-1, 2.5, -1], [1, 2.5, -1], [1, 2.5, 1], [-1, 2.5, 1]], "material": "lamp"}]})";

void expect_layers_sum_to_image(const Rendered& r, size_t layers) {
  const Film& f = r.film();
  double worst = 0.0;
  for (int y = 0; y < f.height(); ++y)
    for (int x = 0; x < f.width(); ++x) {
      Color sum(0.0);
      for (size_t l = 0; l < layers; ++l) sum += f.layer_pixel(x, y, l);
      const Color image = f.pixel(x, y);
      for (int c = 0; c < 3; ++c) {
        const double err = std::abs(sum[c] - image[c]);
        worst = std::max(worst, err / std::max(1e-12, std::abs(image[c])));
        ASSERT_NEAR(sum[c], image[c], 1e-12 * std::max(1.0, std::abs(image[c])))
            << x << "," << y << " channel " << c;
      }
    }
  std::printf("layers sum to the image: largest relative difference %.3g\n", worst);
}

TEST(PathLpe, DisjointLayersCoveringAllPathsSumToTheImage) {
  // Classified by the event nearest the eye; with G in the expressions glossy is its own class.
  const Rendered with_g = render(kMixed, "path", "",
                                 {{"emitted", "L E"},
                                  {"diffuse", "L .* D E"},
                                  {"glossy", "L .* G E"},
                                  {"specular", "L .* S E"}});
  expect_layers_sum_to_image(with_g, 4);
  // Every class is non-empty in this scene, so the test can tell a dropped class.
  for (size_t l = 0; l < 4; ++l) {
    const RegionEstimate e = test::image_estimate(with_g.film());
    double layer_mean = 0.0;
    for (int y = 0; y < 24; ++y)
      for (int x = 0; x < 24; ++x) layer_mean += with_g.film().layer_pixel(x, y, l).g;
    EXPECT_GT(layer_mean / (24 * 24), 1e-3 * e.mean.g) << with_g.film().layer_names()[l];
  }
  // Without G (the seed's two-way split) glossy events count as S.
  const Rendered without_g =
      render(kMixed, "path", "", {{"emitted", "L E"}, {"d", "L .* D E"}, {"s", "L .* S E"}});
  expect_layers_sum_to_image(without_g, 3);
  // By path length instead: direct, one bounce, two, the rest.
  const Rendered by_length =
      render(kMixed, "path", "",
             {{"e", "L E"}, {"one", "L . E"}, {"two", "L . . E"}, {"more", "L . . .+ E"}});
  expect_layers_sum_to_image(by_length, 4);
}

TEST(PathLpe, EveryPathIsTheWholeImage) {
  const Rendered all = render(kMixed, "path", "L .* E");
  const Rendered plain = render(kMixed, "path", "");
  for (int y = 0; y < 24; ++y)
    for (int x = 0; x < 24; ++x)
      for (int c = 0; c < 3; ++c)
        ASSERT_NEAR(all.film().pixel(x, y)[c], plain.film().pixel(x, y)[c],
                    1e-12 * std::max(1.0, plain.film().pixel(x, y)[c]));
}

void expect_blocks_agree(const Film& a, const Film& b, int block, const char* what) {
  int blocks = 0;
  for (int by = 0; by < a.height(); by += block)
    for (int bx = 0; bx < a.width(); bx += block) {
      const RegionEstimate ea = region_estimate(a, bx, by, bx + block, by + block);
      const RegionEstimate eb = region_estimate(b, bx, by, bx + block, by + block);
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(ea.mean[c], eb.mean[c],
                    5.0 * std::hypot(ea.standard_error[c], eb.standard_error[c]) +
                        1e-9 * std::abs(eb.mean[c]))
            << what << " block " << bx << "," << by << " channel " << c;
      ++blocks;
    }
  EXPECT_GT(blocks, 8);
}

TEST(PathLpe, DirectDiffusePathsEqualLocal) {
  // Diffuse surfaces and point lights: L D E is direct lighting, as `local` computes it.
  const char* scene = R"({
    "camera": {"position": [0, 2, 6], "look_at": [0, 0.5, 0], "fov": 40, "resolution": [32, 32]},
    "render": {"spp": 16, "local": {"model": "brdf", "shadows": true}},
    "materials": {"white": {"type": "diffuse", "albedo": [0.8, 0.8, 0.8]},
                  "red": {"type": "diffuse", "albedo": [0.7, 0.2, 0.1]}},
    "lights": [{"type": "point", "position": [2, 4, 3], "intensity": [20, 18, 15]},
               {"type": "spot", "position": [-2, 3, 1], "direction": [0.5, -1, -0.2],
                "intensity": [10, 10, 14], "cutoff": 35, "exponent": 4}],
    "shapes": [
      {"type": "quad", "vertices": [[-3, 0, -3], [-3, 0, 3], [3, 0, 3], [3, 0, -3]], "material": "white"},
      {"type": "sphere", "center": [-0.7, 0.6, 0], "radius": 0.6, "material": "red"},
      {"type": "sphere", "center": [0.8, 0.5, 0.5], "radius": 0.5, "material": "white"}]})";
  const Rendered path = render(scene, "path", "L D E");
  const Rendered local = render(scene, "local", "");
  expect_blocks_agree(path.film(), local.film(), 8, "L D E vs local");
  // Not vacuous: the full image (with interreflection) is brighter than direct lighting.
  const Rendered full = render(scene, "path", "");
  const double full_mean = test::image_estimate(full.film()).mean.g;
  const double direct_mean = test::image_estimate(local.film()).mean.g;
  std::printf("full %.6f, direct (L D E) %.6f\n", full_mean, direct_mean);
  EXPECT_GT(full_mean, direct_mean * 1.01);
}

TEST(PathLpe, WhittedPathsEqualWhitted) {
  // Point lights, a mirror, a glass sphere and diffuse surfaces: Whitted's L D? S* E. No
  // environment: `whitted` shows it to escaping rays but lights no surface with it, while for
  // `path` it is a light like any other (L D E through it would differ).
  const char* scene = R"({
    "camera": {"position": [0, 1.4, 5], "look_at": [0, 0.6, 0], "fov": 40, "resolution": [32, 32]},
    "render": {"spp": 32, "max_depth": 8,
               "whitted": {"model": "brdf", "shadows": true, "min_weight": 0}},
    "materials": {"white": {"type": "diffuse", "albedo": [0.7, 0.7, 0.7]},
                  "red": {"type": "diffuse", "albedo": [0.7, 0.2, 0.1]},
                  "mirror": {"type": "mirror", "reflectance": [0.9, 0.9, 0.9]},
                  "glass": {"type": "dielectric", "ior": 1.5}},
    "lights": [{"type": "point", "position": [2, 4, 3], "intensity": [20, 20, 20]}],
    "shapes": [
      {"type": "quad", "vertices": [[-3, 0, -3], [-3, 0, 3], [3, 0, 3], [3, 0, -3]], "material": "white"},
      {"type": "quad", "vertices": [[-2, 0, -1.5], [2, 0, -1.5], [2, 2, -1.5], [-2, 2, -1.5]], "material": "mirror"},
      {"type": "sphere", "center": [-0.6, 0.5, 0.3], "radius": 0.5, "material": "glass"},
      {"type": "sphere", "center": [0.8, 0.45, 0.2], "radius": 0.45, "material": "red"}]})";
  const Rendered path = render(scene, "path", "L D? S* E", {}, {"path.rr_depth=100"});
  const Rendered whitted = render(scene, "whitted", "");
  expect_blocks_agree(path.film(), whitted.film(), 8, "L D? S* E vs whitted");
}

TEST(PathLpe, OnlyIntegratorsThatSupportExpressionsAcceptThem) {
  EXPECT_THROW(render(kMixed, "local", "L D E"), InputError);
  EXPECT_THROW(render(kMixed, "path", "L D Q E"), InputError);
}

}  // namespace
}  // namespace candela
