// `radiosity` on the Cornell box (scenes/cornell_box.json): the time and memory to converge at
// about 1k, 10k and 100k patches with the full form-factor matrix and with hierarchical
// radiosity, and form factors per second of each method (docs/PERFORMANCE.md, "radiosity").
// Each case runs RadiosityIntegrator::prepare once (meshing, direct light, form factors or links,
// solve to the default tolerance 1e-4) on 2 worker threads. The full matrix at 100k patches
// would need 40 GB and is reported as skipped.
//
// Counters: patches; s = prepare seconds; solve_s; MB = the matrix or the links and element
// state; peak_MB = the process's peak resident memory during the case (VmHWM after resetting it
// through /proc/self/clear_refs); links (matrix: its nonzero entries); FF/s = form factors (pairs
// for the matrix, link candidates for hierarchical radiosity) per second of their computation;
// iterations; residual.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>

#include <fmt/format.h>

#include "candela/core/log.h"
#include "candela/core/parallel.h"
#include "candela/integrators/radiosity.h"
#include "candela/job/settings_check.h"
#include "candela/radiosity/full_matrix.h"
#include "candela/radiosity/hemicube.h"
#include "candela/radiosity/polygon_form_factor.h"
#include "candela/radiosity/raycast_form_factor.h"
#include "candela/scene/scene_json.h"

namespace candela::bench {

namespace {

Scene cornell() {
  return load_scene(std::string(CANDELA_SOURCE_DIR) + "/scenes/cornell_box.json");
}

// Linux: reset the peak resident set (clear_refs "5"), read it back in MB (VmHWM).
void reset_peak_rss() {
  std::ofstream("/proc/self/clear_refs") << "5";
}
double peak_rss_mb() {
  std::ifstream in("/proc/self/status");
  std::string key;
  while (in >> key) {
    if (key == "VmHWM:") {
      double kb = 0.0;
      in >> kb;
      return kb / 1024.0;
    }
    std::getline(in, key);
  }
  return 0.0;
}

void BM_RadiosityCornell(benchmark::State& state, const char* method) {
  const int patches = static_cast<int>(state.range(0));
  const ThreadLimit limit(2);
  set_log_level(LogLevel::kWarning);
  if (std::string(method) == "full" && full_matrix_bytes(patches) > 12.0 * (1ull << 30)) {
    state.SkipWithError(fmt::format("the full matrix of {} patches needs {:.0f} GB", patches,
                                    full_matrix_bytes(patches) / 1e9)
                            .c_str());
    for (auto _ : state) {
    }
    return;
  }
  for (auto _ : state) {
    Scene scene = cornell();
    scene.render.integrator = "radiosity";
    apply_setting_override(scene, fmt::format("radiosity.method={}", method));
    apply_setting_override(scene, fmt::format("radiosity.patches={}", patches));
    // The solve alone, as before the two_pass display (whose indirect field is 2 x 4 x 256 rays
    // per patch, measured by the render, not here).
    apply_setting_override(scene, "radiosity.display=smooth");
    reset_peak_rss();
    const double rss_before = peak_rss_mb();
    check_integrator_settings(scene);
    RadiosityIntegrator integrator;
    const auto t0 = std::chrono::steady_clock::now();
    integrator.prepare(scene);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    state.SetIterationTime(seconds);
    const RadiosityStats& s = integrator.stats();
    const double ff_seconds = s.method == "full" ? s.form_factor_s : s.solve_s;
    state.counters["patches"] = s.patches;
    state.counters["s"] = seconds;
    state.counters["solve_s"] = s.solve_s;
    state.counters["MB"] = s.bytes / 1e6;
    state.counters["peak_MB"] = peak_rss_mb() - rss_before;
    state.counters["links"] = static_cast<double>(s.links);
    state.counters["FF/s"] = static_cast<double>(s.form_factors) / ff_seconds;
    state.counters["iterations"] = s.iterations;
    state.counters["residual"] = s.residual;
    std::fputs(fmt::format("candela_bench: radiosity cornell {} {} patches: {:.2f} s (form factors "
                           "{:.2f} s, solve {:.2f} s), {:.1f} MB ({:.0f} MB peak above the "
                           "start), {} links, {:.3g} form factors/s, {} iterations, residual "
                           "{:.2g}, energy {}\n",
                           s.method, s.patches, seconds, s.form_factor_s, s.solve_s, s.bytes / 1e6,
                           peak_rss_mb() - rss_before, s.links,
                           static_cast<double>(s.form_factors) / ff_seconds, s.iterations,
                           s.residual, s.energy.describe())
                   .c_str(),
               stdout);
  }
}

BENCHMARK_CAPTURE(BM_RadiosityCornell, full, "full")
    ->ArgName("patches")
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->UseManualTime()
    ->Iterations(1)
    ->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(BM_RadiosityCornell, hierarchical, "hierarchical")
    ->ArgName("patches")
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->UseManualTime()
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

// Form factors per second of each method on the Cornell box at about 1000 patches: whole
// matrices (hemicube rows of 64 x 64 + 4 x 64 x 32 cells; ray-cast pairs with one point and one
// visibility ray; analytic pairs with a 4 x 4 Gauss rule).
void BM_RadiosityFormFactors(benchmark::State& state, FormFactorMethod method) {
  const ThreadLimit limit(2);
  set_log_level(LogLevel::kWarning);
  Scene scene = cornell();
  MeshingOptions mo;
  mo.patches = 1000;
  const PatchMesh mesh(scene, mo);
  const Accel accel(mesh.patch_scene());
  FormFactorOptions o;
  o.method = method;
  for (auto _ : state) {
    const FormFactorMatrix f = compute_form_factor_matrix(mesh, accel, o);
    state.SetIterationTime(f.seconds);
    state.counters["patches"] = f.n;
    state.counters["FF/s"] = static_cast<double>(f.evaluations) / f.seconds;
    state.counters["rays/s"] = static_cast<double>(f.rays) / f.seconds;
    std::fputs(fmt::format("candela_bench: form factors, {} patches: {:.3g} per second, {:.3g} "
                           "rays/s\n",
                           f.n, static_cast<double>(f.evaluations) / f.seconds,
                           static_cast<double>(f.rays) / f.seconds)
                   .c_str(),
               stdout);
  }
}

BENCHMARK_CAPTURE(BM_RadiosityFormFactors, hemicube, FormFactorMethod::kHemicube)
    ->UseManualTime()
    ->Iterations(1)
    ->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(BM_RadiosityFormFactors, raycast, FormFactorMethod::kRaycast)
    ->UseManualTime()
    ->Iterations(1)
    ->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(BM_RadiosityFormFactors, analytic, FormFactorMethod::kAnalytic)
    ->UseManualTime()
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

}  // namespace

}  // namespace candela::bench
