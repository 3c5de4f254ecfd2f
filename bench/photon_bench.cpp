// Photon mapping (docs/PERFORMANCE.md, "photon and sppm"): photons traced per second on
// caustic.json, kd-tree build time and k-nearest-neighbour queries per second; and the
// equal-time comparison of path, photon and sppm on caustic.json's caustic: each renders for the
// same wall time (photon's photon tracing included) and its RMSE over the caustic region is
// taken against a long sppm reference. The caustic region: the pixels where the photon map's
// caustic estimate along the pixel centre ray exceeds a quarter of its largest value.
// 2 worker threads. BM_PhotonPreparePhases: the phases of photon's prepare for 2M photons on
// Bitterli's Cornell box (docs/PERFORMANCE.md, "Photon prepare").
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <memory>

#include "candela/core/log.h"
#include "candela/core/parallel.h"
#include "candela/integrators/photon.h"
#include "candela/job/render_job.h"
#include "candela/photon/irradiance_cache.h"
#include "candela/scene/scene_json.h"

namespace candela::bench {

namespace {

std::unique_ptr<Scene> caustic_scene(int width, int height) {
  auto s =
      std::make_unique<Scene>(load_scene(std::string(CANDELA_SOURCE_DIR) + "/scenes/caustic.json"));
  s->camera.width = width;
  s->camera.height = height;
  return s;
}

struct Tracing {
  std::unique_ptr<Scene> scene = caustic_scene(8, 8);
  Accel accel{*scene};
  LightSampler lights{*scene, accel.bounds()};
};

void BM_PhotonTrace(benchmark::State& state) {
  ThreadLimit limit(2);
  Tracing t;
  PhotonMapOptions o;
  o.global_photons = static_cast<uint64_t>(state.range(0));
  o.caustic_photons = 0;
  double trace = 0.0, build = 0.0;
  size_t stored = 0;
  for (auto _ : state) {
    const PhotonMaps maps = build_photon_maps(PhotonContext{*t.scene, t.accel, t.lights}, o);
    trace += maps.trace_s;
    build += maps.build_s;
    stored = maps.global.size();
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["emitted/s"] = static_cast<double>(o.global_photons) * n / trace;
  state.counters["stored"] = static_cast<double>(stored);
  state.counters["build_s"] = build / n;
}
BENCHMARK(BM_PhotonTrace)->Arg(1000000)->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_PhotonMapQuery(benchmark::State& state) {
  ThreadLimit limit(1);
  Tracing t;
  PhotonMapOptions o;
  o.global_photons = 1000000;
  o.caustic_photons = 0;
  const PhotonMaps maps = build_photon_maps(PhotonContext{*t.scene, t.accel, t.lights}, o);
  std::vector<PhotonNeighbor> out;
  size_t i = 0, found = 0;
  const int k = static_cast<int>(state.range(0));
  for (auto _ : state) {
    const Photon& p = maps.global[(i++ * 7919) % maps.global.size()];
    maps.global.nearest(Vec3(p.p), k, 0.2, &out);
    found += out.size();
  }
  state.counters["queries/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["found"] = static_cast<double>(found) / static_cast<double>(state.iterations());
  state.counters["photons"] = static_cast<double>(maps.global.size());
}
BENCHMARK(BM_PhotonMapQuery)->Arg(50)->Arg(100)->Arg(400);

// --- prepare phases (issue 18) --------------------------------------------------------------
// `photon`'s prepare on Bitterli's Cornell box (../shared/verify/cornell/bitterli_cc0): photon
// tracing (global and caustic maps, as the integrator's defaults trace them), the kd-tree builds,
// and the irradiance cache (every 8th photon, k = 100). Args: photons emitted for the global map,
// worker threads. Counters: seconds per phase (wall), photons stored, cache entries.
struct Bitterli {
  std::unique_ptr<Scene> scene = std::make_unique<Scene>(load_scene(
      std::string(CANDELA_SHARED_DIR) + "/verify/cornell/bitterli_cc0/tungsten_scene.json"));
  Accel accel{*scene};
  LightSampler lights{*scene, accel.bounds()};
};

void BM_PhotonPreparePhases(benchmark::State& state) {
  set_log_level(LogLevel::kWarning);
  static Bitterli b;  // shared by the cases: the scene load is not a phase
  ThreadLimit limit(static_cast<int>(state.range(1)));
  PhotonMapOptions o;
  o.global_photons = static_cast<uint64_t>(state.range(0));
  o.caustic_photons = 200000;
  o.max_depth = b.scene->render.max_depth.value_or(16);
  EstimateOptions e;
  e.max_radius = 0.02 * bounding_sphere_radius(b.accel.bounds());
  // Wall and process CPU time (all threads) per phase: on a shared machine the CPU time is the
  // cost, and the wall time on an idle one is about CPU / threads for these parallel phases.
  const auto cpu_now = [] {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  };
  double trace = 0.0, build = 0.0, cache = 0.0, maps_cpu = 0.0, tree_cpu = 0.0, cache_cpu = 0.0;
  size_t stored = 0, entries = 0;
  for (auto _ : state) {
    double c0 = cpu_now();
    const PhotonMaps maps = build_photon_maps(PhotonContext{*b.scene, b.accel, b.lights}, o);
    maps_cpu += cpu_now() - c0;
    // The kd-tree build once more on its own, for its CPU time.
    std::vector<Photon> copy = maps.global.photons();
    c0 = cpu_now();
    const PhotonMap rebuilt(std::move(copy));
    tree_cpu += cpu_now() - c0;
    const auto t0 = std::chrono::steady_clock::now();
    c0 = cpu_now();
    const IrradianceCache irradiance(maps.global, e, 8);
    cache_cpu += cpu_now() - c0;
    cache += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    trace += maps.trace_s;
    build += maps.build_s;
    stored = rebuilt.size();
    entries = irradiance.size();
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["trace_s"] = trace / n;
  state.counters["kdtree_s"] = build / n;
  state.counters["irradiance_s"] = cache / n;
  state.counters["total_s"] = (trace + build + cache) / n;
  // The global tree's CPU time stands for both maps' (the caustic map is empty here).
  state.counters["trace_cpu"] = (maps_cpu - tree_cpu) / n;
  state.counters["kdtree_cpu"] = tree_cpu / n;
  state.counters["irradiance_cpu"] = cache_cpu / n;
  state.counters["total_cpu"] = (maps_cpu + cache_cpu) / n;
  state.counters["stored"] = static_cast<double>(stored);
  state.counters["entries"] = static_cast<double>(entries);
  set_log_level(LogLevel::kInfo);
}
BENCHMARK(BM_PhotonPreparePhases)
    ->Args({2000000, 2})
    ->Args({2000000, 1})
    ->Args({200000, 2})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

// --- equal time ----------------------------------------------------------------------------

constexpr int kW = 320, kH = 240;

struct Reference {
  std::unique_ptr<Film> film;
  std::vector<char> region;
  int count = 0;
};

const Reference& reference() {
  static const Reference ref = [] {
    Reference r;
    set_log_level(LogLevel::kWarning);
    auto scene = caustic_scene(kW, kH);
    scene->render.integrator = "sppm";
    apply_setting_override(*scene, "sppm.photons=1000000");
    RenderControl control;
    control.spp = 512;
    RenderResult res = render_scene(*scene, control);
    r.film = std::move(res.film);
    // The caustic region from the caustic map of a photon render.
    scene->render.integrator = "photon";
    RenderControl c1;
    c1.spp = 1;
    RenderResult ph = render_scene(*scene, c1);
    const auto& integrator = dynamic_cast<const PhotonIntegrator&>(*ph.prepared);
    const Camera camera(scene->camera);
    std::vector<double> caustic(kW * kH);
    double largest = 0.0;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        Pcg32 rng(static_cast<uint64_t>(y * kW + x), 1);
        uint64_t rays = 0;
        caustic[y * kW + x] = luminance(
            integrator.radiance(camera.generate_ray(x + 0.5, y + 0.5), rng, &rays).caustic);
        largest = std::max(largest, caustic[y * kW + x]);
      }
    for (double c : caustic) {
      r.region.push_back(c > 0.25 * largest);
      r.count += c > 0.25 * largest;
    }
    return r;
  }();
  return ref;
}

double region_rmse(const Film& film, const Reference& ref) {
  double sum = 0.0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      if (!ref.region[y * kW + x]) continue;
      const Color d = film.pixel(x, y) - ref.film->pixel(x, y);
      sum += (d.r * d.r + d.g * d.g + d.b * d.b) / 3.0;
    }
  return std::sqrt(sum / ref.count);
}

// Arg: seconds of wall time per integrator. Counters: each one's RMSE and the ratios.
void BM_CausticEqualTime(benchmark::State& state) {
  ThreadLimit limit(2);
  const Reference& ref = reference();
  const double budget = static_cast<double>(state.range(0));
  for (auto _ : state) {
    for (const char* name : {"path", "photon", "sppm"}) {
      auto scene = caustic_scene(kW, kH);
      scene->render.integrator = name;
      scene->render.seed = 5;
      RenderControl control;
      control.spp = kUnlimitedSpp;     // passes until the time is used
      control.time_budget_s = budget;  // photon tracing counts against it (render_job.h)
      RenderResult res = render_scene(*scene, control);
      state.counters[std::string("rmse_") + name] = region_rmse(*res.film, ref);
      state.counters[std::string("spp_") + name] =
          static_cast<double>(res.film->sample_count(0, 0));
      state.counters[std::string("wall_s_") + name] = res.prepare_s + res.render_s;
    }
  }
  state.counters["region_px"] = ref.count;
  state.counters["path/photon"] = state.counters["rmse_path"] / state.counters["rmse_photon"];
  state.counters["path/sppm"] = state.counters["rmse_path"] / state.counters["rmse_sppm"];
}
BENCHMARK(BM_CausticEqualTime)->Arg(10)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

}  // namespace candela::bench
