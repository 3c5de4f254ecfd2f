#include "candela/render/render_loop.h"

#include <algorithm>
#include <vector>

#include "candela/core/parallel.h"
#include "candela/core/rng.h"
#include "candela/core/sampling.h"

namespace candela {

uint64_t pixel_seed(uint64_t seed, int x, int y, int width) {
  return hash_combine(seed, static_cast<uint64_t>(y) * static_cast<uint64_t>(width) + x);
}

Vec2 pixel_sample(uint64_t seed, int x, int y, int width, int pass, int spp) {
  if (spp <= 1) return Vec2(0.5);
  return cmj_sample(static_cast<uint32_t>(pass), static_cast<uint32_t>(spp),
                    static_cast<uint32_t>(pixel_seed(seed, x, y, width)));
}

Ray progressive_camera_ray(const Camera& camera, uint64_t seed, int x, int y, int width, int pass,
                           Pcg32* rng) {
  const uint64_t ps = pixel_seed(seed, x, y, width);
  const Vec2 u = sobol_owen_2d(static_cast<uint32_t>(pass), static_cast<uint32_t>(ps));
  *rng = Pcg32(hash_combine(ps, static_cast<uint64_t>(pass)), ps);
  const Vec2 lens = rng->next_2d();
  return camera.generate_ray(x + u.x, y + u.y, lens);
}

uint32_t min_sample_count(const Film& film) {
  uint32_t fewest = ~0u;
  for (int y = 0; y < film.height(); ++y)
    for (int x = 0; x < film.width(); ++x) fewest = std::min(fewest, film.sample_count(x, y));
  return fewest;
}

std::vector<Tile> image_tiles(int width, int height) {
  std::vector<Tile> tiles;
  for (int y = 0; y < height; y += kTileSize)
    for (int x = 0; x < width; x += kTileSize)
      tiles.push_back(Tile{x, y, std::min(x + kTileSize, width), std::min(y + kTileSize, height)});
  return tiles;
}

int run_tiled_passes(const Film& film, RenderControl& control,
                     const std::function<void(const Tile&, int pass)>& fn) {
  const int width = film.width(), height = film.height();
  const std::vector<Tile> tiles = image_tiles(width, height);
  int first_pass = control.spp;
  uint64_t remaining = 0;
  for (const Tile& t : tiles) {
    const int done = static_cast<int>(film.sample_count(t.x0, t.y0));
    first_pass = std::min(first_pass, done);
    remaining += static_cast<uint64_t>(t.pixel_count()) * std::max(0, control.spp - done);
  }
  control.samples_total = remaining;
  int passes = first_pass;
  for (int pass = first_pass; pass < control.spp; ++pass) {
    if (control.cancel || control.out_of_time()) break;
    parallel_for(static_cast<int>(tiles.size()), [&](int i) {
      const Tile& tile = tiles[i];
      if (control.cancel || static_cast<int>(film.sample_count(tile.x0, tile.y0)) > pass) return;
      fn(tile, pass);
      control.samples_done += tile.pixel_count();
    });
    if (control.cancel) break;
    ++passes;
  }
  return passes;
}

}  // namespace candela
