// Unoccluded form factors in closed form, the oracle the hemicube and the ray-cast estimates are
// tested against (../shared/verify/FORMULAS.md section 3).
#pragma once

#include <span>
#include <vector>

#include "candela/core/math.h"
#include "candela/radiosity/patch_mesh.h"

namespace candela {

// Form factor from a differential area at x with unit normal n to a planar polygon, by Lambert's
// contour integral (Cohen & Wallace 1993 eq. 4.17; Baum, Rushmeier & Winget 1989 eq. 6):
//   F = (1/2 pi) sum_i gamma_i n . unit(R_i x R_i+1),   R_i = v_i - x,
// gamma_i the angle between R_i and R_i+1. The polygon is first clipped to the half-space
// above x's tangent plane (Baum et al. 1989 section 3: the formula holds only there). Either
// vertex order; the polygon's own facing is not checked (see element_point_form_factor).
double point_polygon_form_factor(const Vec3& x, const Vec3& n, std::span<const Vec3> polygon);

// From x (normal n) to element k, 0 unless x is strictly in front of k (patches are one-sided).
double element_point_form_factor(const Vec3& x, const Vec3& n, const Element& k);

// Gauss-Legendre nodes and weights on [0, 1] (weights sum to 1), by Newton's iteration on the
// Legendre polynomial (Golub & Welsch give the same nodes; Numerical Recipes' gauleg).
struct GaussRule {
  std::vector<double> nodes, weights;
};
const GaussRule& gauss_legendre(int order);

// Quadrature points over an element with weights summing to 1 (so sum w f = the mean of f):
// the order x order tensor Gauss rule on a parallelogram, and on a triangle the same rule
// through the collapsed-square (Duffy 1982) map (s, t) -> (s, (1 - s) t), Jacobian 2 (1 - s).
struct WeightedPoint {
  Vec3 p;
  double w;
};
std::vector<WeightedPoint> element_quadrature(const Element& e, int order);

// Area-to-area form factor F_jk = (1/A_j) integral over j of F(x -> k) dA_x, without occlusion:
// element_point_form_factor integrated over j by element_quadrature(j, order).
double analytic_form_factor(const Element& j, const Element& k, int order);

}  // namespace candela
