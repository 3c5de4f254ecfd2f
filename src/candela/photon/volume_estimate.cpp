#include "candela/photon/volume_estimate.h"

#include <cmath>

#include "candela/media/phase.h"

namespace candela {

Color volume_scattering_estimate(const PhotonMap& map, const VolumeEstimateOptions& o,
                                 const Vec3& x, const Vec3& wo, double g,
                                 std::vector<PhotonNeighbor>* scratch, double* radius) {
  if (radius) *radius = 0.0;
  Color sum(0.0);
  if (map.empty()) return sum;
  map.nearest_unsorted(x, o.k, o.max_radius, scratch);  // front(): the farthest
  if (scratch->empty()) return sum;
  size_t first = 0;
  double r = o.max_radius;
  if (scratch->size() == static_cast<size_t>(o.k) && o.k > 1) {
    r = std::sqrt(static_cast<double>(scratch->front().d2));
    first = 1;  // the k-th photon sets the radius and is left out (see the header)
  }
  if (!(r > 0.0)) return sum;
  const HGPhase phase{g};
  for (size_t i = first; i < scratch->size(); ++i) {
    const Photon& ph = map[(*scratch)[i].index];
    sum += Color(ph.power) * phase.eval(wo, Vec3(ph.wi));
  }
  if (radius) *radius = r;
  return sum / (4.0 / 3.0 * kPi * r * r * r);
}

}  // namespace candela
