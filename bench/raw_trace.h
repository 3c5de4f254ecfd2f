// Embree alone over prepared ray sets: the baselines the benchmarks compare the renderer with.
// The tiled variant is as parallel as the renderer (oneTBB, one 16x16 tile per task, the
// candela::parallel_for that run_tiled_passes uses), so a whole render and the raw rate run
// under the same schedule and thread limit.
#pragma once

#include <cstdint>
#include <span>

#include "bench_scenes.h"

namespace candela::bench {

// Closest hits of every ray, one ray at a time (Accel::raw_intersect). Returns the hit count.
uint64_t raw_trace_single(const Accel& accel, std::span<const Ray> rays);
// The same as packets of 16 consecutive rays (Accel::raw_intersect16).
uint64_t raw_trace_packets(const Accel& accel, std::span<const Ray> rays);
// Every tile of `primary` as packets of 16, tiles in parallel.
uint64_t raw_trace_tiles_parallel(const Accel& accel, const PrimaryRays& primary);
// The same, one ray at a time (rtcIntersect1), tiles in parallel.
uint64_t raw_trace_tiles_parallel_single(const Accel& accel, const PrimaryRays& primary);

}  // namespace candela::bench
