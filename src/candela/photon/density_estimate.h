// The photon map's radiance estimate (Jensen 2001, section 7.2, eq. 7.6):
//   L_r(x, w) ~ sum_p f_r(x, w_p, w) DeltaPhi_p W(d_p) / A,
// over the k photons nearest x within a maximum radius. With k found, r is the distance of the
// k-th and the sum runs over the k - 1 nearer ones: for photons of a Poisson process of density
// lambda, E[(k - 1) / (pi r_k^2)] = lambda exactly, where k / (pi r_k^2) overestimates by
// k / (k - 1). With fewer than k within max_radius, r = max_radius and all found count (a
// fixed-radius estimate, ../shared/verify/FORMULAS.md section 8). Filters W and their
// normalisations A (FORMULAS.md section 8; Jensen 2001 section 7.2.2):
//   box           W = 1,                A = pi r^2
//   cone          W = 1 - d / (k_c r),  A = (1 - 2 / (3 k_c)) pi r^2, k_c >= 1
//   epanechnikov  W = 1 - d^2 / r^2,    A = pi r^2 / 2 (Silverman 1986, the 2-D kernel)
// Photons on other surfaces are rejected by their normal (Jensen section 7.2: the cosine between
// the photon's and the query's side normals below `normal_cos`), and photons that arrived from
// below the query's side.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "candela/materials/bsdf.h"
#include "candela/photon/photon_map.h"

namespace candela {

enum class PhotonFilter { kBox, kCone, kEpanechnikov };

PhotonFilter parse_photon_filter(const std::string& name);  // box | cone | epanechnikov

struct EstimateOptions {
  int k = 100;
  double max_radius = 0.1;
  PhotonFilter filter = PhotonFilter::kCone;
  double cone_k = 1.1;
  double normal_cos = 0.9;
};

// The kernel weight W(d) / A for squared distance d2 and radius r (see above).
double filter_weight(const EstimateOptions& options, double d2, double r);

// Gathers the photons of one estimate at x: calls fn(photon, weight) with weight = W(d) / A for
// each photon the estimate sums (see the header comment), so that the estimate of a quantity g
// is sum g(photon) weight. radiance_estimate is this with g = f_r(wo, wi_p) Phi_p.
template <class Fn>
void for_each_estimate_photon(const PhotonMap& map, const EstimateOptions& o, const Vec3& x,
                              const Vec3& n_side, std::vector<PhotonNeighbor>* scratch, Fn&& fn) {
  map.nearest(x, o.k, o.max_radius, scratch);
  if (scratch->empty()) return;
  size_t count = scratch->size();
  double r = o.max_radius;
  if (count == static_cast<size_t>(o.k) && o.k > 1) {
    r = std::sqrt(static_cast<double>(scratch->back().d2));
    --count;  // the k-th photon sets the radius and is left out (see above)
  }
  if (!(r > 0.0)) return;
  const glm::vec3 n(n_side);
  for (size_t i = 0; i < count; ++i) {
    const Photon& ph = map[(*scratch)[i].index];
    if (glm::dot(ph.n, n) < o.normal_cos || glm::dot(ph.wi, n) <= 0.0f) continue;
    fn(ph, filter_weight(o, (*scratch)[i].d2, r));
  }
}

// Reflected radiance at x towards wo (unit): the BSDF evaluated for every photon. n_side is the
// unit geometric normal on the side of wo. `scratch` is reused between calls.
Color radiance_estimate(const PhotonMap& map, const EstimateOptions& options, const Vec3& x,
                        const Vec3& n_side, const Vec3& wo, const Bsdf& bsdf,
                        std::vector<PhotonNeighbor>* scratch);

// Irradiance E at x (photons' power per area, no BSDF), with the same gathering.
Color irradiance_estimate(const PhotonMap& map, const EstimateOptions& options, const Vec3& x,
                          const Vec3& n_side, std::vector<PhotonNeighbor>* scratch);

}  // namespace candela
