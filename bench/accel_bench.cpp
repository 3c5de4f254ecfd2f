// accel_bench: the tables of docs/ACCELERATION.md. For each scene and each structure of
// render.accel: build time, memory, SAH cost, and single-thread ray rates for the three kinds of
// ray a renderer traces: camera rays (512x512 pixel centres), diffuse rays (one cosine-
// distributed bounce from each camera hit) and shadow rays (from each camera hit towards a point
// above the scene). Rates are of Accel::raw_intersect / occluded (the structure alone, no hit
// refinement) on one thread, so they compare the structures and not the machine's core count.
// Memory: Accel::memory_bytes (Embree's memory monitor; candela's structures with their flat
// primitives).
// Usage: accel_bench [SCENE...]   (cornell, knot, terrain100k, terrain1m, stadium; default all)
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "bench_scenes.h"
#include "candela/camera/camera.h"
#include "candela/core/rng.h"
#include "candela/core/sampling.h"
#include "candela/geometry/accel.h"
#include "candela/geometry/accel/structure.h"
#include "candela/scene/scene_json.h"

namespace candela::bench {
namespace {

using Clock = std::chrono::steady_clock;

struct Rays {
  std::vector<Ray> camera, diffuse, shadow;
};

// The three ray sets, made with Embree (the structure does not change them).
Rays make_rays(const Scene& scene, int resolution) {
  Scene s = scene;
  s.render.accel = "embree";
  s.camera.width = s.camera.height = resolution;
  const Accel accel(s);
  const Camera camera(s.camera);
  Rays r;
  Pcg32 rng(3, 1);
  const Bounds3& b = accel.bounds();
  const Vec3 light = 0.5 * (b.lo + b.hi) + Vec3(0.0, 0.75 * (b.hi.y - b.lo.y) + 1.0, 0.0);
  for (int y = 0; y < resolution; ++y)
    for (int x = 0; x < resolution; ++x) {
      const Ray ray = camera.generate_ray(x + 0.5, y + 0.5);
      r.camera.push_back(ray);
      const auto hit = accel.intersect(ray);
      if (!hit) continue;
      const Vec3 n = hit->n_side();
      Vec3 s1, s2;
      orthonormal_basis(n, s1, s2);
      const Vec3 local = sample_cosine_hemisphere(Vec2(rng.next_double(), rng.next_double()));
      r.diffuse.push_back(spawn_ray(hit->p, hit->n_geo, local.x * s1 + local.y * s2 + local.z * n));
      r.shadow.push_back(shadow_ray_to(hit->p, hit->n_geo, light));
    }
  return r;
}

// Million rays per second on this thread; `limit` rays at most (brute force on big scenes).
template <class Fn>
double rate(const std::vector<Ray>& rays, size_t limit, Fn&& fn) {
  const size_t n = std::min(rays.size(), limit);
  if (n == 0) return 0.0;
  size_t count = 0;
  const auto t0 = Clock::now();
  double elapsed = 0.0;
  do {  // at least 0.3 s, so that short sets are timed accurately
    for (size_t i = 0; i < n; ++i) fn(rays[i]);
    count += n;
    elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
  } while (elapsed < 0.3);
  return static_cast<double>(count) / elapsed / 1e6;
}

struct Entry {
  std::string name;
  Scene scene;
};

Scene load(const std::string& file) {
  return load_scene(std::string(CANDELA_SOURCE_DIR) + "/scenes/" + file);
}

void run(const Entry& e) {
  const Rays rays = make_rays(e.scene, 512);
  const size_t prims = scene_triangle_count(e.scene);
  std::printf("\n### %s (%zu triangles; %zu camera, %zu diffuse, %zu shadow rays)\n\n",
              e.name.c_str(), prims, rays.camera.size(), rays.diffuse.size(), rays.shadow.size());
  std::printf(
      "| accel | build s | memory MB | nodes | references | SAH cost | camera Mrays/s | diffuse "
      "Mrays/s | shadow Mrays/s | primitives / camera ray "
      "|\n|---|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string name : {"embree", "bvh", "kdtree", "grid", "brute"}) {
    if (name == "brute" && prims > 200000) continue;  // 10^6 tests a ray: not a measurement
    Scene s = e.scene;
    s.render.accel = name;
    const auto t0 = Clock::now();
    const Accel accel(s);
    const double build = std::chrono::duration<double>(Clock::now() - t0).count();
    const size_t limit = name == "brute" ? 2000 : rays.camera.size();
    float sink = 0.0f;
    const double cam =
        rate(rays.camera, limit, [&](const Ray& r) { sink += accel.raw_intersect(r); });
    const double dif =
        rate(rays.diffuse, limit, [&](const Ray& r) { sink += accel.raw_intersect(r); });
    const double sha = rate(rays.shadow, limit, [&](const Ray& r) { sink += accel.occluded(r); });
    const std::string memory =
        fmt::format("{:.1f}", static_cast<double>(accel.memory_bytes()) / 1e6);
    std::string nodes = "–", refs = "–", sah = "–", tests = "–";
    if (const accel::BuildReport* rep = accel.structure_report()) {
      nodes = fmt::format("{}", rep->nodes);
      refs = fmt::format("{}", rep->references);
      sah = fmt::format("{:.1f}", rep->sah_cost);
      accel::TraversalStats& st = Accel::thread_traversal_stats();
      const accel::TraversalStats before = st;
      const size_t n = std::min(limit, rays.camera.size());
      for (size_t i = 0; i < n; ++i) sink += accel.raw_intersect(rays.camera[i]);
      tests = fmt::format("{:.1f}", static_cast<double>(st.primitives - before.primitives) / n);
    }
    std::printf("| %s | %.3f | %s | %s | %s | %s | %.2f | %.2f | %.2f | %s |\n", name.c_str(),
                build, memory.c_str(), nodes.c_str(), refs.c_str(), sah.c_str(), cam, dif, sha,
                tests.c_str());
    std::fflush(stdout);
    if (sink == 1.2345f) std::printf(" ");  // keeps the queries
  }
}

}  // namespace
}  // namespace candela::bench

int main(int argc, char** argv) {
  using namespace candela::bench;
  std::vector<std::string> wanted(argv + 1, argv + argc);
  const auto want = [&](const char* n) {
    return wanted.empty() || std::find(wanted.begin(), wanted.end(), n) != wanted.end();
  };
  std::string source;
  if (want("cornell")) run({"Cornell box (scenes/cornell_box.json)", make_cornell_scene(&source)});
  if (want("knot")) run({"trefoil knot (scenes/jade.json's OBJ mesh)", load("jade.json")});
  if (want("stadium"))
    run({"teapot in a stadium (scenes/teapot_in_stadium.json)", load("teapot_in_stadium.json")});
  if (want("terrain100k")) run({"terrain, 224x224 quads", make_terrain_scene(224)});
  if (want("terrain1m")) run({"terrain, 708x708 quads", make_terrain_scene(708)});
  return 0;
}
