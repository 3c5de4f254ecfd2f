// The scenes the benchmarks measure, built once per process: Bitterli's Cornell box (from
// scenes/cornell_box.json when it loads, else built here from the shared reference geometry) and
// a generated terrain of 2M triangles. Each comes with its Embree acceleration structure and the
// ray sets of docs/PERFORMANCE.md: the 1024x1024 camera rays in tile order and 1M random rays.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "candela/geometry/accel.h"
#include "candela/scene/scene.h"

namespace candela::bench {

enum class SceneId { kCornell, kTerrain };

inline constexpr int kResolution = 1024;  // camera rays: one per pixel of a 1024x1024 image
inline constexpr int kRandomRayCount = 1 << 20;

// Camera rays through the pixel centres (spp 1, as the local integrator traces them), grouped in
// the renderer's 16x16 tiles, row-major inside a tile, so that 16 consecutive rays are one tile
// row: the packets Accel::intersect_coherent traces.
struct PrimaryRays {
  std::vector<Ray> rays;
  std::vector<int> tile_begin;  // tile i holds rays [tile_begin[i], tile_begin[i+1])
  int tile_count() const { return static_cast<int>(tile_begin.size()) - 1; }
};

struct BenchScene {
  std::string name;
  std::string source;  // where the scene came from (file path or "built in code from ...")
  Scene scene;         // camera 1024x1024, integrator local, spp 1
  std::unique_ptr<Accel> accel;
  PrimaryRays primary;
  std::vector<Ray> random;  // origins uniform in the scene bounds, directions uniform on S^2
};

// Built on first use (the terrain's BVH takes seconds), then shared by every benchmark.
BenchScene& bench_scene(SceneId id);

// The scenes themselves, without rays or BVH.
Scene make_cornell_scene(std::string* source);
Scene make_terrain_scene(int quads_per_side);

PrimaryRays make_primary_rays(const Scene& scene);
std::vector<Ray> make_random_rays(const Bounds3& bounds, int count, uint64_t seed);

}  // namespace candela::bench
