// The tile loop shared by integrators that estimate pixels independently: passes of one sample
// per pixel over the whole image (so a stop at any time leaves a uniform image), each pass split
// into 16x16 tiles run in parallel. Cancellation is checked per tile, the time budget per pass.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "candela/camera/camera.h"
#include "candela/core/math.h"
#include "candela/core/render_control.h"
#include "candela/core/rng.h"
#include "candela/film/film.h"

namespace candela {

struct Tile {
  int x0, y0, x1, y1;  // pixel range [x0, x1) x [y0, y1)
  int pixel_count() const { return (x1 - x0) * (y1 - y0); }
};

inline constexpr int kTileSize = 16;

// The kTileSize x kTileSize tiles of a width x height image, in row order.
std::vector<Tile> image_tiles(int width, int height);

// Runs passes up to control.spp over `film` and calls fn(tile, pass) for every tile of each pass
// that the film does not have yet: a tile is always finished once started, so its pixels share
// one sample count, and a film loaded from a checkpoint continues exactly where it stopped.
// Returns the number of passes completed over the whole image.
int run_tiled_passes(const Film& film, RenderControl& control,
                     const std::function<void(const Tile&, int pass)>& fn);

// The fewest samples any pixel of `film` has (the passes finished over the whole image).
uint32_t min_sample_count(const Film& film);

// Seed for pixel (x, y) of an image of `width` in render `seed`: the same pixel gets the same
// random numbers whatever the thread count or tile order.
uint64_t pixel_seed(uint64_t seed, int x, int y, int width);

// Where sample `pass` of `spp` falls in pixel (x, y), in [0,1)^2: the centre for spp 1 (so that
// `local` and `whitted` are exactly reproducible from the formulas, DESIGN.md section 2),
// otherwise correlated multi-jittered samples (Kensler 2013), stratified within the pixel.
Vec2 pixel_sample(uint64_t seed, int x, int y, int width, int pass, int spp);

// The camera ray of sample `pass` of pixel (x, y) for the Monte Carlo integrators (`path`,
// `radiosity`'s final gather): the pixel position from an Owen-scrambled (0,2)-sequence seeded
// by the pixel, stratified at every pass count whatever the budget; *rng is seeded with a PCG
// stream of its own per (pixel, pass), draws the lens point and is left for the rest of the
// sample. A pixel's samples thus depend only on (seed, pixel, pass).
Ray progressive_camera_ray(const Camera& camera, uint64_t seed, int x, int y, int width, int pass,
                           Pcg32* rng);

}  // namespace candela
