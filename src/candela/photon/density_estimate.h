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
  // A guess of the estimate's radius (a neighbouring estimate's) that speeds up the search
  // (PointKdTree::nearest); 0: none. The estimate does not depend on it.
  double radius_hint = 0.0;
};

// The kernel weight W(d) / A for squared distance d2 and radius r (see above).
double filter_weight(const EstimateOptions& options, double d2, double r);

// Gathers the photons of one estimate at x: calls fn(photon, weight) with weight = W(d) / A for
// each photon the estimate sums (see the header comment), so that the estimate of a quantity g
// is sum g(photon) weight. radiance_estimate is this with g = f_r(wo, wi_p) Phi_p. Returns the
// estimate's radius r (0 when no photon was found).
template <class Fn>
double for_each_estimate_photon(const PhotonMap& map, const EstimateOptions& o, const Vec3& x,
                                const Vec3& n_side, std::vector<PhotonNeighbor>* scratch, Fn&& fn) {
  map.nearest_unsorted(x, o.k, o.max_radius, scratch, o.radius_hint);  // front(): the farthest
  if (scratch->empty()) return 0.0;
  size_t first = 0;
  double r = o.max_radius;
  if (scratch->size() == static_cast<size_t>(o.k) && o.k > 1) {
    r = std::sqrt(static_cast<double>(scratch->front().d2));
    first = 1;  // the k-th photon sets the radius and is left out (see above)
  }
  if (!(r > 0.0)) return 0.0;
  const glm::vec3 n(n_side);
  for (size_t i = first; i < scratch->size(); ++i) {
    const Photon& ph = map[(*scratch)[i].index];
    if (glm::dot(ph.n, n) < o.normal_cos || glm::dot(ph.wi, n) <= 0.0f) continue;
    fn(ph, filter_weight(o, (*scratch)[i].d2, r));
  }
  return r;
}

// Reflected radiance at x towards wo (unit): the BSDF evaluated for every photon. n_side is the
// unit geometric normal on the side of wo. `scratch` is reused between calls. *radius, if given,
// receives the estimate's radius.
Color radiance_estimate(const PhotonMap& map, const EstimateOptions& options, const Vec3& x,
                        const Vec3& n_side, const Vec3& wo, const Bsdf& bsdf,
                        std::vector<PhotonNeighbor>* scratch, double* radius = nullptr);

// Irradiance E at x (photons' power per area, no BSDF), with the same gathering; *radius, if
// given, receives the estimate's radius.
Color irradiance_estimate(const PhotonMap& map, const EstimateOptions& options, const Vec3& x,
                          const Vec3& n_side, std::vector<PhotonNeighbor>* scratch,
                          double* radius = nullptr);

}  // namespace candela
