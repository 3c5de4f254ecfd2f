// Radiosity's light paths by their number of diffuse reflections, for light path expressions
// (docs/LPE.md, "radiosity"). The solution B = E + rho F B + rho D (E: emission, D: the direct
// irradiance of point, spot, directional and environment lights) is the Neumann series
// B = sum_j (rho F)^j (E + rho D) (Cohen & Wallace 1993 section 5.3), whose terms sort its paths
// by length: emission is L E (k = 0 reflections), and the reflected radiosity B - E is
// sum_{j>=1} b_j with
//   b_1 = rho D + rho F E,   b_{j+1} = rho F b_j,
// b_j holding the paths L D^j that end at the patch (seen by the eye: L D^j E).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "candela/core/spectrum.h"
#include "candela/lpe/lpe.h"
#include "candela/radiosity/full_matrix.h"

namespace candela {

// The k for which an expression matches L D^k E: k < head.size() as listed, then `cycle`
// repeating (k = head.size() + i, membership cycle[i % cycle.size()]). The automaton reading
// E D^k L has finitely many states, so the sequence is eventually periodic.
struct BounceSet {
  std::vector<bool> head, cycle;
  bool contains(int64_t k) const;
  bool empty() const;  // matches no L D^k E at all
  // First j >= 1 from which "j + shift is in the set" is periodic, and whether the periodic
  // part is one value (all in, or all out).
  int64_t periodic_from(int shift) const;
  bool constant_tail() const;
  // The selection of reflected values for a display whose value with j reflections stands for
  // paths with j + shift of them needs individual terms b_j (not just B - E, or nothing).
  bool needs_terms(int shift) const;
  std::string describe() const;  // "k = 0, 2, 4, ..." for notes
};

// One per expression of the automaton (which must read eye to light).
std::vector<BounceSet> bounce_sets(const lpe::Automaton& automaton);

// The terms b_j of the full matrix, computed on demand.
class BounceTerms {
 public:
  // first = b_1 per leaf. The references must outlive this object.
  BounceTerms(const FormFactorMatrix& F, std::span<const Color> rho, std::vector<Color> first);
  const std::vector<Color>& term(int j);  // j >= 1

 private:
  const FormFactorMatrix& F_;
  std::span<const Color> rho_;
  std::vector<std::vector<Color>> terms_;
};

// Per leaf: sum over j >= 1 with j + shift in `set` of b_j. `reflected` is B - E (all j); terms
// may be null where !set.needs_terms(shift). A periodic set that is neither cofinite nor finite
// sums terms until they fall below `tolerance` times max(B - E), at most max_terms of them.
std::vector<Color> select_reflected(const BounceSet& set, int shift,
                                    std::span<const Color> reflected, BounceTerms* terms,
                                    double tolerance, int max_terms);

}  // namespace candela
