// Reciprocity of the form-factor matrix, A_i F_ij = A_j F_ji (Cohen & Wallace 1993 chapter 4),
// enforced after any method computed it. Every estimate breaks it: the hemicube samples one
// point of patch i (its centre) and sees j at the resolution of its cells, ray casting is noisy
// and the analytic rule integrates F(x -> j) over i with a finite quadrature. Energy then does
// not balance: with reciprocity, sum_i A_i B_i sum_j F_ij = sum_j A_j (F B)_j, so the power the
// patches send equals the power they receive and input = absorbed + escaped holds for the exact
// solution of B = E + rho F B (solvers.h, EnergyBalance); without it the books are off by the
// non-reciprocal part (1.5 % with the hemicube on the Cornell box).
//
// The repair keeps what each method measures best, the row sums s_i = sum_j F_ij (the fraction
// of patch i's hemisphere that hits any patch: a hemicube's cells sum it exactly, up to the
// items its cells miss), and makes the matrix reciprocal:
//   1. G_ij = (A_i F_ij + A_j F_ji) / 2        symmetric "area form factors", the mean of the
//                                              two estimates of the same exchange;
//   2. G <- D G D, D = diag(d) with d_i found by the symmetric Sinkhorn iteration
//      d_i <- d_i sqrt(t_i / r_i), r_i = d_i (G d)_i  (Knight 2008, "The Sinkhorn-Knopp
//      algorithm: convergence and applications", SIAM J. Matrix Anal. Appl. 30: the symmetric
//      case), so the rows of D G D sum to A_i t_i with t_i = min(s_i, 1) (a patch sends at most all
//      its power; the unoccluded analytic rows of an enclosure with occluders may exceed 1);
//   3. F_ij = (D G D)_ij / A_i,  reciprocal by construction, rows summing to t_i.
// Closed enclosures keep rows of 1, open scenes their measured escape fractions.
#pragma once

#include <span>

#include "candela/radiosity/full_matrix.h"

namespace candela {

struct ReciprocityResult {
  double asymmetry_before = 0.0;  // max_ij |A_i F_ij - A_j F_ji| / max_ij A_i F_ij
  // After: float rounding by construction (reciprocity_error measures it; the tests do).
  double row_error = 0.0;  // max_i |sum_j F_ij - t_i| after the scaling
  int iterations = 0;
  double seconds = 0.0;
};

// Makes F reciprocal in place as above. `area`: A_i per patch.
ReciprocityResult enforce_reciprocity(FormFactorMatrix& F, std::span<const double> area,
                                      int max_iterations = 200, double tolerance = 1e-7);

// max_ij |A_i F_ij - A_j F_ji| / max_ij A_i F_ij.
double reciprocity_error(const FormFactorMatrix& F, std::span<const double> area);

}  // namespace candela

namespace candela {

// Rows whose sum exceeds 1: sum_j F_ij <= 1 holds for every patch (the fractions of its power
// that reach the others; 1 in a closed environment, Cohen & Wallace 1993 section 4.2), but
// analytic form factors ignore occlusion (chapter 4.9: the unoccluded polygon-to-polygon
// formula), so a row behind an occluder can sum well above 1, and with reflectance near 1 the
// system B = E + rho F B has no bounded solution (the solvers diverge). Each row with a sum above
// 1 + tolerance is scaled to sum 1; tolerance leaves the float rounding of a row that sums to 1.
struct RowNormalisation {
  int rows = 0;          // rows scaled
  double largest = 0.0;  // the largest row sum before
};
RowNormalisation normalise_row_sums(FormFactorMatrix& F, double tolerance = 1e-3);

}  // namespace candela
