// Brute force: every primitive tested against every ray (the reference the other structures are
// tested against, and the O(N) baseline of docs/ACCELERATION.md).
#include "candela/geometry/accel/structure.h"

namespace candela::accel {

namespace {

class BruteForce final : public Structure {
 public:
  explicit BruteForce(const Primitives& prims) : prims_(prims) {
    report_.nodes = 1;
    report_.leaves = 1;
    report_.references = prims.size();
    report_.sah_cost = static_cast<double>(prims.size());
    report_.detail = "one leaf";
  }
  bool intersect(const TraversalRay& ray, PrimHit& hit, TraversalStats* stats) const override {
    bool found = false;
    const auto n = static_cast<uint32_t>(prims_.size());
    for (uint32_t i = 0; i < n; ++i) found |= prims_.intersect(i, ray, hit);
    if (stats) {
      stats->nodes += 1;
      stats->primitives += n;
    }
    return found;
  }
  bool occluded(const TraversalRay& ray, double t_max, TraversalStats* stats) const override {
    const auto n = static_cast<uint32_t>(prims_.size());
    for (uint32_t i = 0; i < n; ++i) {
      PrimHit hit;
      hit.t = t_max;
      if (prims_.intersect(i, ray, hit)) {
        if (stats) {
          stats->nodes += 1;
          stats->primitives += i + 1;
        }
        return true;
      }
    }
    if (stats) {
      stats->nodes += 1;
      stats->primitives += n;
    }
    return false;
  }

 private:
  const Primitives& prims_;
};

}  // namespace

std::unique_ptr<Structure> build_brute_force(const Primitives& prims) {
  return std::make_unique<BruteForce>(prims);
}

}  // namespace candela::accel
