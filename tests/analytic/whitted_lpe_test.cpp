// Light path expressions in `whitted` (docs/LPE.md, "whitted"): layers of disjoint expressions
// that cover Whitted's paths L [DG]? S* E sum to the image exactly (same tree, same samples);
// `--paths "L D E"` and `"L [DG] E"` are `local` (model brdf, shadows) exactly, being the same
// local term at the first hit; `"L D? S* E"` is the whole image; `"L S+ D E"` is zero because a
// ray tree has no event between a light and its local term (while `path` finds caustics there);
// `"L D S+ E"` and `"L D E"` agree with `path` given the same expression within 5 standard errors.
#include <gtest/gtest.h>

#include <cmath>

#include "candela/core/error.h"
#include "candela/lpe/lpe.h"
#include "film_stats.h"
#include "lpe_render.h"

namespace candela {
namespace {

using test::region_estimate;
using test::RegionEstimate;
using test::render_lpe;
using test::Rendered;

// Diffuse, Phong, a mirror, glass, a visible area light, a point light and an environment.
const char* kMixed = R"({
  "camera": {"position": [0, 1.5, 5], "look_at": [0, 0.6, 0], "fov": 40, "resolution": [32, 32]},
  "render": {"spp": 1, "max_depth": 6,
             "whitted": {"model": "brdf", "shadows": true, "area_samples": 4, "min_weight": 0}},
  "materials": {"white": {"type": "diffuse", "albedo": [0.6, 0.6, 0.6]},
                "phong": {"type": "phong", "diffuse": [0.4, 0.4, 0.2], "specular": [0.4, 0.4, 0.4],
                          "shininess": 30},
                "mirror": {"type": "mirror", "reflectance": [0.9, 0.9, 0.9]},
                "glass": {"type": "dielectric", "ior": 1.5},
                "lamp": {"type": "diffuse", "albedo": [0, 0, 0], "emission": [5, 5, 5]}},
  "lights": [{"type": "point", "position": [2, 3, 2], "intensity": [4, 4, 4]},
             {"type": "environment", "radiance": [0.2, 0.25, 0.3]}],
  "shapes": [
    {"type": "quad", "vertices": [[-3, 0, -3], [-3, 0, 3], [3, 0, 3], [3, 0, -3]], "material": "white"},
    {"type": "quad", "vertices": [[-2, 0, -1.5], [2, 0, -1.5], [2, 2, -1.5], [-2, 2, -1.5]], "material": "mirror"},
    {"type": "sphere", "center": [-0.9, 0.5, 0], "radius": 0.5, "material": "glass"},
    {"type": "sphere", "center": [1.0, 0.4, 0.6], "radius": 0.4, "material": "phong"},
    {"type": "quad", "vertices": [[-1, 2.2, -1], [-1, 2.2, 1], [1, 2.2, 1], [1, 2.2, -1]], "material": "lamp"}]})";

double layer_mean(const Film& f, size_t layer) {
  double sum = 0.0;
  for (int y = 0; y < f.height(); ++y)
    for (int x = 0; x < f.width(); ++x) sum += f.layer_pixel(x, y, layer).g;
  return sum / (f.width() * f.height());
}

// Largest |a - b| / max(1, |b|) over pixels and channels; `a` is layer sum or an image.
template <typename A>
double worst_difference(const Film& b, A a) {
  double worst = 0.0;
  for (int y = 0; y < b.height(); ++y)
    for (int x = 0; x < b.width(); ++x) {
      const Color ca = a(x, y), cb = b.pixel(x, y);
      for (int c = 0; c < 3; ++c)
        worst = std::max(worst, std::abs(ca[c] - cb[c]) / std::max(1.0, std::abs(cb[c])));
    }
  return worst;
}

void expect_layers_sum_to_image(const Rendered& r) {
  const Film& f = r.film();
  const size_t n = f.layer_names().size();
  const double worst = worst_difference(f, [&](int x, int y) {
    Color sum(0.0);
    for (size_t l = 0; l < n; ++l) sum += f.layer_pixel(x, y, l);
    return sum;
  });
  std::printf("%zu layers sum to the image: largest difference %.3g\n", n, worst);
  EXPECT_LE(worst, 1e-12);
  // Every class is present in this scene, so a class that was dropped would show.
  const double image = test::image_estimate(f).mean.g;
  for (size_t l = 0; l < n; ++l) EXPECT_GT(layer_mean(f, l), 1e-3 * image) << f.layer_names()[l];
}

TEST(WhittedLpe, DisjointLayersCoveringAllPathsSumToTheImage) {
  // By the local term at the end of the specular chain: emission or background, diffuse, glossy.
  expect_layers_sum_to_image(
      render_lpe(kMixed, "whitted", "", {{"l", "L S* E"}, {"d", "L D S* E"}, {"g", "L G S* E"}}));
  // By the event next to the eye.
  expect_layers_sum_to_image(
      render_lpe(kMixed, "whitted", "",
                 {{"e", "L E"}, {"d", "L .* D E"}, {"g", "L .* G E"}, {"s", "L .* S E"}}));
  // Without G (the seed's two-way split) the highlight is an S: L S* E holds it.
  expect_layers_sum_to_image(
      render_lpe(kMixed, "whitted", "", {{"ls", "L S* E"}, {"lds", "L D S* E"}}));
  // The opengl model: its ambient terms are D (docs/LPE.md); unclamped so that the layers,
  // which are never clamped, can sum to the image.
  expect_layers_sum_to_image(render_lpe(kMixed, "whitted", "",
                                        {{"l", "L S* E"}, {"d", "L D S* E"}, {"g", "L G S* E"}},
                                        {"whitted.model=opengl", "whitted.clamp=false"}));
}

TEST(WhittedLpe, WhittedExpressionIsTheWholeImage) {
  // Whitted computes only L [DG]? S* E, all of which "L D? S* E" matches with G counted as S.
  const Rendered all = render_lpe(kMixed, "whitted", "L D? S* E");
  const Rendered plain = render_lpe(kMixed, "whitted", "");
  EXPECT_LE(worst_difference(plain.film(), [&](int x, int y) { return all.film().pixel(x, y); }),
            1e-12);
}

TEST(WhittedLpe, CausticsAreZeroInWhittedButNotInPath) {
  // A ray tree lights a point only by shadow rays, so nothing lies between L and D: zero.
  const Rendered caustics = render_lpe(kMixed, "whitted", "L S+ D E");
  EXPECT_EQ(test::image_estimate(caustics.film()).mean, Color(0.0));
  // The scene does have such paths (light focused by the glass sphere and the mirror): `path`
  // finds them, so the zero above is Whitted's, not the scene's.
  const Rendered path = render_lpe(kMixed, "path", "L S+ D E", {}, {"spp=16"});
  const RegionEstimate e = test::image_estimate(path.film());
  std::printf("path L S+ D E: mean %.4g +- %.2g\n", e.mean.g, e.standard_error.g);
  EXPECT_GT(e.mean.g, 5.0 * e.standard_error.g);
}

// Diffuse and Phong spheres on a floor in front of a mirror, a glass sphere, point and spot
// lights, no emitters (so `local` and `whitted` light every point by the same point lights).
const char* kPointLit = R"({
  "camera": {"position": [0, 1.4, 5], "look_at": [0, 0.6, 0], "fov": 40, "resolution": [32, 32]},
  "render": {"spp": 1, "max_depth": 8,
             "local": {"model": "brdf", "shadows": true},
             "whitted": {"model": "brdf", "shadows": true, "min_weight": 0}},
  "materials": {"white": {"type": "diffuse", "albedo": [0.7, 0.7, 0.7]},
                "red": {"type": "diffuse", "albedo": [0.7, 0.2, 0.1]},
                "phong": {"type": "phong", "diffuse": [0.3, 0.4, 0.5], "specular": [0.5, 0.5, 0.5],
                          "shininess": 20},
                "mirror": {"type": "mirror", "reflectance": [0.9, 0.9, 0.9]},
                "glass": {"type": "dielectric", "ior": 1.5}},
  "lights": [{"type": "point", "position": [2, 4, 3], "intensity": [20, 20, 20]},
             {"type": "spot", "position": [-2, 3, 1], "direction": [0.5, -1, -0.2],
              "intensity": [10, 10, 14], "cutoff": 35, "exponent": 4}],
  "shapes": [
    {"type": "quad", "vertices": [[-3, 0, -3], [-3, 0, 3], [3, 0, 3], [3, 0, -3]], "material": "white"},
    {"type": "quad", "vertices": [[-2, 0, -1.5], [2, 0, -1.5], [2, 2, -1.5], [-2, 2, -1.5]], "material": "mirror"},
    {"type": "sphere", "center": [-0.6, 0.5, 0.3], "radius": 0.5, "material": "glass"},
    {"type": "sphere", "center": [0.8, 0.45, 0.2], "radius": 0.45, "material": "red"},
    {"type": "sphere", "center": [0.1, 0.3, 1.2], "radius": 0.3, "material": "phong"}]})";

TEST(WhittedLpe, DirectLocalPathsEqualLocal) {
  // `local` (brdf, shadows) is the local term at the first hit: L [DG] E, nothing through the
  // mirror or the glass (black there: they have no local term).
  const Rendered local = render_lpe(kPointLit, "local", "");
  const Rendered dg = render_lpe(kPointLit, "whitted", "L [DG] E");
  const double worst_dg =
      worst_difference(local.film(), [&](int x, int y) { return dg.film().pixel(x, y); });
  std::printf("whitted L [DG] E vs local: largest difference %.3g\n", worst_dg);
  EXPECT_LE(worst_dg, 1e-12);
  // Layers D and G split exactly that; D alone is local without the Phong highlight.
  const Rendered split =
      render_lpe(kPointLit, "whitted", "L D E", {{"d", "L D E"}, {"g", "L G E"}});
  const double worst_split = worst_difference(local.film(), [&](int x, int y) {
    return split.film().layer_pixel(x, y, 0) + split.film().layer_pixel(x, y, 1);
  });
  EXPECT_LE(worst_split, 1e-12);
  EXPECT_GT(layer_mean(split.film(), 1), 0.0);  // the highlight is there
  // Not vacuous: whitted's whole image differs from local where the mirror and glass are.
  const Rendered full = render_lpe(kPointLit, "whitted", "");
  int differing = 0;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x)
      differing += std::abs(full.film().pixel(x, y).g - local.film().pixel(x, y).g) > 1e-3;
  std::printf("pixels where whitted differs from local: %d of 1024\n", differing);
  EXPECT_GT(differing, 50);
}

TEST(WhittedLpe, DiffuseSeenInMirrorsAndGlassAgreesWithPath) {
  // `path` with the same expression estimates the same paths by Monte Carlo: every 8x8 block
  // within 5 standard errors. A layer naming G makes glossy its own event in the whole render
  // (docs/LPE.md), so that S is delta only: `path` would otherwise count the Phong sphere's
  // glossy bounces, which `whitted` does not trace, as S.
  const std::vector<std::pair<std::string, std::string>> g_layer = {{"g", "L G E"}};
  for (const char* expression : {"L D S+ E", "L D E"}) {
    const Rendered whitted = render_lpe(kPointLit, "whitted", expression, g_layer, {"spp=16"});
    const Rendered path =
        render_lpe(kPointLit, "path", expression, g_layer, {"spp=32", "path.rr_depth=100"});
    int blocks = 0;
    for (int by = 0; by < 32; by += 8)
      for (int bx = 0; bx < 32; bx += 8) {
        const RegionEstimate ew = region_estimate(whitted.film(), bx, by, bx + 8, by + 8);
        const RegionEstimate ep = region_estimate(path.film(), bx, by, bx + 8, by + 8);
        for (int c = 0; c < 3; ++c)
          EXPECT_NEAR(ep.mean[c], ew.mean[c],
                      5.0 * std::hypot(ep.standard_error[c], ew.standard_error[c]) +
                          1e-9 * std::abs(ew.mean[c]))
              << expression << " block " << bx << "," << by << " channel " << c;
        ++blocks;
      }
    EXPECT_EQ(blocks, 16);
    const RegionEstimate ew = test::image_estimate(whitted.film());
    const RegionEstimate ep = test::image_estimate(path.film());
    std::printf("%s: whitted %.5f +- %.2g, path %.5f +- %.2g\n", expression, ew.mean.g,
                ew.standard_error.g, ep.mean.g, ep.standard_error.g);
    EXPECT_GT(ew.mean.g, 10.0 * ew.standard_error.g) << expression;
  }
}

TEST(WhittedLpe, MalformedExpressionIsAnError) {
  try {
    render_lpe(kMixed, "whitted", "L D Q E");
    ADD_FAILURE() << "no error";
  } catch (const lpe::LpeError& e) {
    EXPECT_EQ(e.column, 5);
  }
}

}  // namespace
}  // namespace candela
