// The per-pixel driver shared by every integrator that estimates pixels independently (`local`,
// `whitted`, `path`, `photon`, `radiosity`, and `sppm`'s camera passes), after pbrt-v4's
// RayIntegrator::EvaluatePixelSample (pbrt 4e section 1.3.4): for each sample it makes the
// camera ray and the sample's random numbers, zeroes the light path expression outputs, calls
// the integrator's estimate, then applies one policy to what comes back:
//   1. `--paths` (render.paths): the image is the matching part only (docs/LPE.md);
//   2. bad samples: a NaN, infinite or negative value in the image or any layer replaces the
//      whole sample (image, layers) by black; the samples are counted and reported once;
//   3. the OpenGL model's framebuffer clamp of the image to [0, 1] (OpenGL 2.1 section 2.14.8),
//      the layers staying unclamped so that they sum to the unclamped image;
//   4. the film write: the image, each layer, the AOVs.
// The integrator supplies only `radiance(ray, sample)`. Passes run over the whole image in 16x16
// tiles (render_loop.h), so a stop at any time leaves a uniform image.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <span>
#include <vector>

#include "candela/camera/camera.h"
#include "candela/core/parallel.h"
#include "candela/core/rng.h"
#include "candela/film/film.h"
#include "candela/geometry/accel/traversal_stats.h"
#include "candela/lpe/render_expressions.h"
#include "candela/render/render_loop.h"

namespace candela {

// How camera samples are placed in a pixel.
enum class PixelSampling {
  // Monte Carlo: Owen-scrambled (0,2)-sequence positions and a PCG stream per (pixel, pass)
  // that draws the lens point and is left to the estimate (progressive_camera_ray).
  kProgressive,
  // `local` and `whitted`: the pixel centre at spp 1 (exactly reproducible from the formulas,
  // DESIGN.md section 2), correlated multi-jittered strata otherwise; the lens at the same
  // point; no PCG stream (sample_pattern() gives a per-sample hash for the estimate's own
  // stratification).
  kStratified,
};

// One camera sample as the estimate sees it.
struct PixelSample {
  PixelSample(int px, int py, int sample_pass) : x(px), y(py), pass(sample_pass) {}
  int x, y, pass;
  Pcg32 rng{Pcg32::Unseeded{}};  // kProgressive: the stream (after the lens point); unused by
                                 // kStratified, which leaves it unseeded
  AovSample* aov = nullptr;      // non-null when AOVs are written: the first hit fills it
  Color* lpe = nullptr;          // non-null with expressions: one zeroed entry per expression
                                 // (the layers in order, then --paths), the estimate adds to them
  uint64_t* rays = nullptr;      // rays traced, for the progress counter
};

struct PixelDriverOptions {
  PixelDriverOptions(const char* integrator, const Camera& cam, uint64_t render_seed,
                     PixelSampling placement = PixelSampling::kProgressive)
      : name(integrator), camera(&cam), seed(render_seed), sampling(placement) {}
  const char* name;  // the integrator, for the bad-sample report
  const Camera* camera = nullptr;
  uint64_t seed = 0;
  PixelSampling sampling = PixelSampling::kProgressive;
  const RenderExpressions* expressions = nullptr;  // null or empty: no light path expressions
  bool aovs = false;           // write albedo, normal, depth (Film::enable_aovs)
  bool display_clamp = false;  // clamp the image to [0, 1] (the OpenGL model)
};

struct PixelDriverResult {
  int passes = 0;                // completed over the whole image
  uint64_t invalid_samples = 0;  // replaced by black
};

// The policy on a bad sample: usable if finite and non-negative in every channel, and at most
// kMaxSampleValue: the film is written in float (largest 3.4e38), and so is its variance layer,
// which squares the samples, so a sample above (3.4e38)^(1/2) = 1.8e19 would write inf there;
// 1e18 is that with margin (issue 17: a value finite in double must not become inf in float).
inline constexpr double kMaxSampleValue = 1e18;
inline bool valid_sample(const Color& c) {
  return c.r >= 0.0 && c.g >= 0.0 && c.b >= 0.0 && c.r <= kMaxSampleValue &&
         c.g <= kMaxSampleValue && c.b <= kMaxSampleValue;
}

// Makes sample `pass` of pixel (x, y): its camera ray, and its stream. (Inline,
// as write_pixel_sample: called once per sample.)
inline Ray make_pixel_sample(const PixelDriverOptions& o, int width, int spp, PixelSample* s) {
  if (o.sampling == PixelSampling::kProgressive)
    return progressive_camera_ray(*o.camera, o.seed, s->x, s->y, width, s->pass, &s->rng);
  const Vec2 u = pixel_sample(o.seed, s->x, s->y, width, s->pass, spp);
  return o.camera->generate_ray(s->x + u.x, s->y + u.y, u);
}

// A hash of (seed, pixel, pass) for an estimate's own stratification patterns (`whitted`'s area
// light samples), the same whatever the thread or tile order.
inline uint32_t sample_pattern(uint64_t seed, int width, const PixelSample& s) {
  return static_cast<uint32_t>(hash_combine(pixel_seed(seed, s.x, s.y, width), s.pass));
}

// Steps 1-4 above for one sample whose estimate is L (lpe: as PixelSample::lpe, may be null).
// Returns false if the sample was bad (and written as black).
inline bool write_pixel_sample(Film& film, const PixelDriverOptions& o, int x, int y, Color L,
                               Color* lpe, const AovSample* aov) {
  const RenderExpressions* e = lpe ? o.expressions : nullptr;
  const size_t layers = e ? e->layer_count : 0;
  if (e && e->filter_paths) L = lpe[e->paths_index()];  // --paths: only the matching paths
  bool ok = valid_sample(L);
  for (size_t i = 0; i < layers; ++i) ok = ok && valid_sample(lpe[i]);
  if (!ok) {  // never written into the image: counted and replaced by black
    L = Color(0.0);
    for (size_t i = 0; i < layers; ++i) lpe[i] = Color(0.0);
  }
  film.add_sample(x, y, o.display_clamp ? clamp01(L) : L);
  for (size_t i = 0; i < layers; ++i) film.add_layer_sample(x, y, i, lpe[i]);
  if (aov) film.add_aov(x, y, *aov);
  return ok;
}

// Logs the bad-sample count of a finished render (nothing if there were none).
void report_invalid_samples(const char* integrator, uint64_t invalid);

namespace pixel_driver_detail {
// The passes of render_pixels and render_pixel_tiles: tile_fn(tile, pass, &rays) renders one
// tile of one pass and returns its bad samples.
template <class TileFn>
PixelDriverResult run_passes(Film& film, RenderControl& control, const PixelDriverOptions& o,
                             TileFn&& tile_fn) {
  std::atomic<uint64_t> invalid{0};
  PixelDriverResult result;
  result.passes = run_tiled_passes(film, control, [&](const Tile& tile, int pass) {
    uint64_t rays = 0;
    const uint64_t bad = tile_fn(tile, pass, &rays);
    control.rays_traced += rays;
    if (bad) invalid += bad;
  });
  result.invalid_samples = invalid.load();
  report_invalid_samples(o.name, result.invalid_samples);
  return result;
}
}  // namespace pixel_driver_detail

// Renders control.spp passes (those the film does not have yet) with
//   Color radiance(const Ray& camera_ray, PixelSample& sample)
// called once per sample, concurrently from several threads.
template <class Radiance>
PixelDriverResult render_pixels(Film& film, RenderControl& control, const PixelDriverOptions& o,
                                Radiance&& radiance) {
  const int width = film.width(), spp = control.spp;
  const size_t expressions = o.expressions ? o.expressions->expressions.size() : 0;
  if (o.aovs) film.enable_aovs();
  return pixel_driver_detail::run_passes(
      film, control, o, [&](const Tile& tile, int pass, uint64_t* rays) {
        uint64_t bad = 0;
        std::array<Color, lpe::Automaton::kMaxExpressions> lpe_out;
        accel::TraversalStats* traversal =
            film.has_traversal() ? &accel::thread_traversal_stats() : nullptr;
        for (int y = tile.y0; y < tile.y1; ++y)
          for (int x = tile.x0; x < tile.x1; ++x) {
            PixelSample s(x, y, pass);
            s.rays = rays;
            AovSample aov;
            if (o.aovs) s.aov = &aov;
            if (expressions) {
              std::fill_n(lpe_out.begin(), expressions, Color(0.0));
              s.lpe = lpe_out.data();
            }
            // The traversal counts of this sample's rays (all on this thread).
            const accel::TraversalStats before = traversal ? *traversal : accel::TraversalStats{};
            const Ray ray = make_pixel_sample(o, width, spp, &s);
            const Color L = radiance(ray, s);
            if (!write_pixel_sample(film, o, x, y, L, s.lpe, s.aov)) ++bad;
            if (traversal)
              film.add_traversal(x, y, traversal->nodes - before.nodes,
                                 traversal->primitives - before.primitives);
          }
        return bad;
      });
}

// The same for integrators that trace a tile's camera rays together (`local`: Embree's
// coherent packets):
//   void radiance_tile(std::span<const Ray> camera_rays, std::span<Color> out, uint64_t* rays)
// gets every camera ray of one tile and pass, in row order. No AOVs or expressions. With
// traversal counts (Film::enable_traversal) each ray is handed over alone, so that its counts
// are its pixel's.
template <class RadianceTile>
PixelDriverResult render_pixel_tiles(Film& film, RenderControl& control,
                                     const PixelDriverOptions& o, RadianceTile&& radiance_tile) {
  const int width = film.width(), spp = control.spp;
  return pixel_driver_detail::run_passes(
      film, control, o, [&](const Tile& tile, int pass, uint64_t* rays) {
        Ray camera_rays[kTileSize * kTileSize];
        Color values[kTileSize * kTileSize];
        int n = 0;
        for (int y = tile.y0; y < tile.y1; ++y)
          for (int x = tile.x0; x < tile.x1; ++x) {
            PixelSample s(x, y, pass);
            camera_rays[n++] = make_pixel_sample(o, width, spp, &s);
          }
        accel::TraversalStats* traversal =
            film.has_traversal() ? &accel::thread_traversal_stats() : nullptr;
        if (!traversal)
          radiance_tile(std::span<const Ray>(camera_rays, n), std::span<Color>(values, n), rays);
        uint64_t bad = 0;
        int i = 0;
        for (int y = tile.y0; y < tile.y1; ++y)
          for (int x = tile.x0; x < tile.x1; ++x, ++i) {
            if (traversal) {
              const accel::TraversalStats before = *traversal;
              radiance_tile(std::span<const Ray>(camera_rays + i, 1),
                            std::span<Color>(values + i, 1), rays);
              film.add_traversal(x, y, traversal->nodes - before.nodes,
                                 traversal->primitives - before.primitives);
            }
            if (!write_pixel_sample(film, o, x, y, values[i], nullptr, nullptr)) ++bad;
          }
        return bad;
      });
}

// One pass of camera samples over a width x height image whose estimates are kept by the
// integrator rather than written to a film (`sppm`'s camera passes, which store a visible point
// per pixel): fn(const Ray& camera_ray, PixelSample& sample) once per pixel, tiles in parallel.
// Adds the rays traced to control.rays_traced.
template <class Fn>
void for_each_camera_sample(const PixelDriverOptions& o, int width, int height, int pass, int spp,
                            RenderControl& control, Fn&& fn) {
  const std::vector<Tile> tiles = image_tiles(width, height);
  parallel_for(static_cast<int>(tiles.size()), [&](int i) {
    const Tile& tile = tiles[static_cast<size_t>(i)];
    uint64_t rays = 0;
    for (int y = tile.y0; y < tile.y1; ++y)
      for (int x = tile.x0; x < tile.x1; ++x) {
        PixelSample s(x, y, pass);
        s.rays = &rays;
        const Ray ray = make_pixel_sample(o, width, spp, &s);
        fn(ray, s);
      }
    control.rays_traced += rays;
  });
}

}  // namespace candela
