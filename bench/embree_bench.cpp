// Embree closest-hit throughput on one thread (docs/PERFORMANCE.md, table 1): coherent camera
// rays of a 1024x1024 image and 1M incoherent random rays, single rays and packets of 16, on the
// Cornell box and the 2M-triangle terrain. The Intersect* cases add candela's double-precision
// hit refinement (Accel::make_hit) to the same queries, so their gap to Raw* is its cost.
// rays/s is per CPU second of the benchmark thread (Google Benchmark's default for kIsRate), which
// a busy shared machine disturbs less than wall time.
#include <benchmark/benchmark.h>

#include <optional>
#include <vector>

#include "bench_scenes.h"
#include "raw_trace.h"

namespace candela::bench {

namespace {

void report(benchmark::State& state, const BenchScene& s, size_t rays_per_iteration,
            uint64_t hits_per_iteration) {
  state.counters["rays/s"] = benchmark::Counter(
      static_cast<double>(rays_per_iteration) * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate);
  state.counters["hit%"] =
      100.0 * static_cast<double>(hits_per_iteration) / static_cast<double>(rays_per_iteration);
  state.SetLabel(s.name);
}

void BM_RawPrimarySingle(benchmark::State& state, SceneId id) {
  const BenchScene& s = bench_scene(id);
  uint64_t hits = 0;
  for (auto _ : state) benchmark::DoNotOptimize(hits = raw_trace_single(*s.accel, s.primary.rays));
  report(state, s, s.primary.rays.size(), hits);
}

void BM_RawPrimary16(benchmark::State& state, SceneId id) {
  const BenchScene& s = bench_scene(id);
  uint64_t hits = 0;
  for (auto _ : state) benchmark::DoNotOptimize(hits = raw_trace_packets(*s.accel, s.primary.rays));
  report(state, s, s.primary.rays.size(), hits);
}

void BM_RawRandomSingle(benchmark::State& state, SceneId id) {
  const BenchScene& s = bench_scene(id);
  uint64_t hits = 0;
  for (auto _ : state) benchmark::DoNotOptimize(hits = raw_trace_single(*s.accel, s.random));
  report(state, s, s.random.size(), hits);
}

void BM_RawRandom16(benchmark::State& state, SceneId id) {
  const BenchScene& s = bench_scene(id);
  uint64_t hits = 0;
  for (auto _ : state) benchmark::DoNotOptimize(hits = raw_trace_packets(*s.accel, s.random));
  report(state, s, s.random.size(), hits);
}

// Accel::intersect_coherent: Embree packets plus make_hit, tile by tile as local.cpp calls it.
void BM_IntersectCoherentPrimary(benchmark::State& state, SceneId id) {
  const BenchScene& s = bench_scene(id);
  std::vector<std::optional<Hit>> hits(s.primary.rays.size());
  uint64_t hit_count = 0;
  for (auto _ : state) {
    for (int t = 0; t < s.primary.tile_count(); ++t) {
      const size_t b = s.primary.tile_begin[t], e = s.primary.tile_begin[t + 1];
      s.accel->intersect_coherent(std::span(s.primary.rays.data() + b, e - b),
                                  std::span(hits.data() + b, e - b));
    }
    hit_count = 0;
    for (const auto& h : hits) hit_count += h ? 1 : 0;
    benchmark::DoNotOptimize(hits.data());
  }
  report(state, s, s.primary.rays.size(), hit_count);
}

// Accel::intersect: one Embree ray plus make_hit, on the random rays.
void BM_IntersectRandom(benchmark::State& state, SceneId id) {
  const BenchScene& s = bench_scene(id);
  uint64_t hits = 0;
  for (auto _ : state) {
    hits = 0;
    for (const Ray& r : s.random) {
      const std::optional<Hit> h = s.accel->intersect(r);
      benchmark::DoNotOptimize(h);
      hits += h ? 1 : 0;
    }
  }
  report(state, s, s.random.size(), hits);
}

#define CANDELA_RAY_BENCH(fn)                                                       \
  BENCHMARK_CAPTURE(fn, cornell, SceneId::kCornell)->Unit(benchmark::kMillisecond); \
  BENCHMARK_CAPTURE(fn, terrain, SceneId::kTerrain)->Unit(benchmark::kMillisecond)

CANDELA_RAY_BENCH(BM_RawPrimarySingle);
CANDELA_RAY_BENCH(BM_RawPrimary16);
CANDELA_RAY_BENCH(BM_RawRandomSingle);
CANDELA_RAY_BENCH(BM_RawRandom16);
CANDELA_RAY_BENCH(BM_IntersectCoherentPrimary);
CANDELA_RAY_BENCH(BM_IntersectRandom);

}  // namespace

}  // namespace candela::bench
