#include "candela/render/render_loop.h"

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

int run_tiled_passes(int width, int height, RenderControl& control,
                     const std::function<void(const Tile&, int pass)>& fn, int first_pass) {
  std::vector<Tile> tiles;
  for (int y = 0; y < height; y += kTileSize)
    for (int x = 0; x < width; x += kTileSize)
      tiles.push_back(Tile{x, y, std::min(x + kTileSize, width), std::min(y + kTileSize, height)});
  control.samples_total = static_cast<uint64_t>(width) * height * (control.spp - first_pass);
  int passes = 0;
  for (int pass = first_pass; pass < control.spp; ++pass) {
    if (control.cancel || control.out_of_time()) break;
    parallel_for(static_cast<int>(tiles.size()), [&](int i) {
      if (control.cancel) return;
      fn(tiles[i], pass);
      control.samples_done += tiles[i].pixel_count();
    });
    if (control.cancel) break;
    ++passes;
  }
  return passes;
}

}  // namespace candela
