#include "raw_trace.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "candela/core/parallel.h"

namespace candela::bench {

namespace {

uint64_t packets_hit_count(const Accel& accel, const Ray* rays, size_t count) {
  uint64_t hits = 0;
  float t[16];
  for (size_t base = 0; base < count; base += 16) {
    const int n = static_cast<int>(std::min<size_t>(16, count - base));
    accel.raw_intersect16(rays + base, t, n);
    for (int i = 0; i < n; ++i) hits += std::isfinite(t[i]) ? 1 : 0;
  }
  return hits;
}

}  // namespace

uint64_t raw_trace_single(const Accel& accel, std::span<const Ray> rays) {
  uint64_t hits = 0;
  for (const Ray& r : rays) hits += std::isfinite(accel.raw_intersect(r)) ? 1 : 0;
  return hits;
}

uint64_t raw_trace_packets(const Accel& accel, std::span<const Ray> rays) {
  return packets_hit_count(accel, rays.data(), rays.size());
}

uint64_t raw_trace_tiles_parallel(const Accel& accel, const PrimaryRays& primary) {
  std::atomic<uint64_t> hits{0};
  parallel_for(primary.tile_count(), [&](int i) {
    const int begin = primary.tile_begin[i], end = primary.tile_begin[i + 1];
    hits += packets_hit_count(accel, primary.rays.data() + begin, static_cast<size_t>(end - begin));
  });
  return hits;
}

uint64_t raw_trace_tiles_parallel_single(const Accel& accel, const PrimaryRays& primary) {
  std::atomic<uint64_t> hits{0};
  parallel_for(primary.tile_count(), [&](int i) {
    const int begin = primary.tile_begin[i], end = primary.tile_begin[i + 1];
    hits += raw_trace_single(
        accel, std::span(primary.rays.data() + begin, static_cast<size_t>(end - begin)));
  });
  return hits;
}

}  // namespace candela::bench
