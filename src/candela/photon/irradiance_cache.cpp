#include "candela/photon/irradiance_cache.h"

#include <algorithm>

#include "candela/core/parallel.h"
#include "candela/core/render_control.h"

namespace candela {

namespace {

constexpr size_t kChunk = 4096;  // entries per task

}  // namespace

IrradianceCache::IrradianceCache(const PhotonMap& global, const EstimateOptions& options,
                                 size_t stride) {
  stride = std::max<size_t>(stride, 1);
  const size_t n = (global.size() + stride - 1) / stride;
  entries_.resize(n);
  const std::atomic<bool>* stop = current_stop_flag();  // Ctrl-C or --time: the render won't run
  parallel_for(static_cast<int>((n + kChunk - 1) / kChunk), [&](int chunk) {
    if (stop->load()) return;
    std::vector<PhotonNeighbor> scratch;
    // The map is in kd-tree order, so consecutive entries are neighbours: each search starts
    // from the previous radius (EstimateOptions::radius_hint).
    EstimateOptions o = options;
    o.radius_hint = 0.0;
    const size_t end = std::min(n, (static_cast<size_t>(chunk) + 1) * kChunk);
    for (size_t i = static_cast<size_t>(chunk) * kChunk; i < end; ++i) {
      const Photon& p = global[stride * i];
      double r = 0.0;
      const Color e = irradiance_estimate(global, o, Vec3(p.p), Vec3(p.n), &scratch, &r);
      entries_[i] = Entry{p.p, p.n, glm::vec3(e), static_cast<float>(r)};
      o.radius_hint = r;
    }
  });
  std::vector<glm::vec3> positions(n);
  for (size_t i = 0; i < n; ++i) positions[i] = entries_[i].p;
  tree_ = PointKdTree(positions);
}

bool IrradianceCache::lookup(const Vec3& x, const Vec3& n_side, double max_radius,
                             double normal_cos, std::vector<KdNeighbor>* scratch,
                             Value* out) const {
  tree_.nearest(glm::vec3(x), 8, static_cast<float>(max_radius * max_radius), scratch);
  const glm::vec3 n(n_side);
  const KdNeighbor* nearest = nullptr;
  for (const KdNeighbor& nb : *scratch) {
    if (glm::dot(entries_[nb.index].n, n) < normal_cos) continue;
    // Ties broken by index, so that the answer does not depend on the search's order.
    if (!nearest || nb.d2 < nearest->d2 || (nb.d2 == nearest->d2 && nb.index < nearest->index))
      nearest = &nb;
  }
  if (!nearest) return false;
  const Entry& e = entries_[nearest->index];
  *out = Value{Color(e.e), e.radius};
  return true;
}

}  // namespace candela
