// The volume photon map's estimate of in-scattered radiance (Jensen & Christensen 1998, section
// 3.2, eq. 9; Jensen 2001 section 10.3):
//   L_s(x, w) = int p(w, w') L(x, w') dw'  ~  (1 / sigma_s(x)) sum_p p(w, w_p) DeltaPhi_p / V,
//   V = (4/3) pi r^3,
// over the k photons nearest x (3-D box kernel). Photons stored at scattering events carry the
// flux scattered there (photon/volume_photon_tracer.h), whose density per unit volume and solid
// angle is sigma_s L(x, w'); hence the 1 / sigma_s. The eye side's free-flight weight at its own
// scattering event holds a factor sigma_s too (media/medium.h), so the two cancel in the product
// and only sigma_s at x enters (as a ratio of the local sigma_s to itself for homogeneous media).
// As for surfaces (photon/density_estimate.h), with k found the k-th photon sets r and the k - 1
// nearer ones are summed: for a Poisson process of density lambda, E[(k - 1) / V(r_k)] = lambda
// exactly in any dimension; with fewer than k within max_radius, r = max_radius and all count.
#pragma once

#include <vector>

#include "candela/core/spectrum.h"
#include "candela/photon/photon_map.h"

namespace candela {

struct VolumeEstimateOptions {
  int k = 50;
  double max_radius = 0.1;
};

// sum_p p_HG(wo, wi_p; g) DeltaPhi_p / ((4/3) pi r^3) at x, wo: unit, towards the eye (the
// BSDF convention of media/phase.h); divide by sigma_s(x) for L_s. *radius, if given, receives
// r (0: no photon found).
Color volume_scattering_estimate(const PhotonMap& map, const VolumeEstimateOptions& options,
                                 const Vec3& x, const Vec3& wo, double g,
                                 std::vector<PhotonNeighbor>* scratch, double* radius = nullptr);

}  // namespace candela
