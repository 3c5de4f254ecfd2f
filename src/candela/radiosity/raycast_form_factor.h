// Ray-cast area-to-area form factors with occlusion (Wallace, Elmquist & Haines 1989, "A Ray
// Tracing Algorithm for Progressive Radiosity"; Cohen & Wallace 1993 section 4.10):
//   F_jk = (1/A_j) integral_j integral_k cos(theta_j) cos(theta_k) V / (pi r^2) dA_k dA_j,
// estimated with n_j x n_j stratified points x on j and k split into n_k x n_k strata. Each
// stratum contributes its unoccluded form factor from x times the visibility of one jittered
// point in it (one ray). Wallace et al. took a stratum's form factor as that of a facing disk
// of its area, dF = A cos cos / (pi r^2 + A); here it is the exact polygon formula
// (polygon_form_factor.h), which stays bounded where patches touch, so the estimator has finite
// variance even for patches that share an edge, and without occluders it is exact for each x
// (only the integral over j is sampled).
#pragma once

#include <cstdint>

#include "candela/geometry/accel.h"
#include "candela/radiosity/patch_mesh.h"

namespace candela {

struct FormFactorEstimate {
  double value = 0.0;
  // Of the stratified mean, by the collapsed-strata estimator (Cochran 1977 section 5A.12):
  // neighbouring strata in pairs, V = sum over pairs (g_1 - g_2)^2 / n^2 -- conservative.
  double standard_error = 0.0;
  uint64_t rays = 0;
};

// Sub-element `index` (in [0, n^2)) of the n x n split of e: sub-parallelograms, or for a
// triangle its n^2 sub-triangles (n(n+1)/2 upright, then n(n-1)/2 inverted).
Element sub_element(const Element& e, int n, int index);

// `accel` must be built on the patch scene. The points on j come from `seed_j` alone, so that
// a row of the matrix (all k for one j) uses the same points: in a convex enclosure the strata
// of all k then tile the view of each point, and the row sums to 1 exactly. The points on k
// come from `seed_pair`.
FormFactorEstimate raycast_form_factor(const Accel& accel, const Element& j, const Element& k,
                                       int samples_j, int samples_k, uint64_t seed_j,
                                       uint64_t seed_pair);

// Fraction of `rays` rays between stratified points of a and b that are unoccluded (the
// visibility term of hierarchical links, Hanrahan, Salzman & Aupperle 1991 section 4.1).
double visibility_fraction(const Accel& accel, const Element& a, const Element& b, int rays,
                           uint64_t seed);

}  // namespace candela
