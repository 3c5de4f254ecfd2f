// Hierarchical radiosity (Hanrahan, Salzman & Aupperle 1991, "A Rapid Hierarchical Radiosity
// Algorithm"): energy moves along links between elements at whatever level of the patch
// quadtrees represents the exchange accurately enough, so a scene of n patches needs O(n)
// links instead of n^2 form factors.
//
//   Refine   every pair of roots that face each other starts as one link. A link r <- s (r
//            gathers from s) is split while its brightness-weighted form factor estimate, the
//            "BF" oracle of the paper (section 4.3), rho_r B_s max(F_rs, F_sr) exceeds
//            bf_epsilon times the mean radiosity (emitted power / area; F_sr = F_rs A_r / A_s,
//            the larger of the two is HSA section 3's test): the larger element is subdivided,
//            down to the leaves (the patch size). F_rs is the unoccluded
//            point-to-polygon form factor (polygon_form_factor.h) averaged over a 2 x 2 Gauss
//            rule on r -- HSA used one point, whose error for neighbouring elements (F varies
//            from 0.5 at a shared edge to ~0.1 across) shows as a few per cent in B -- times the
//            visibility fraction of `visibility_rays` rays between the two (HSA section 4.1).
//            Pairs that straddle each other's planes are split regardless, so no exchange is
//            lost to a centre that happens to lie behind.
//   Gather   each element r collects the irradiance H_r = sum over its links F_rs B_s.
//   PushPull irradiance is pushed down to the leaves, B_leaf = E + rho (H_direct + sum of H over
//            the leaf and its ancestors), and radiosity pulled up as area averages (HSA
//            section 4.2).
// Gather + push-pull repeat until the leaves change by less than `tolerance` (relative); then
// links are re-refined with the new B, and the solve repeats, until no link splits.
#pragma once

#include <atomic>
#include <cstdint>
#include <span>
#include <vector>

#include "candela/geometry/accel.h"
#include "candela/radiosity/patch_mesh.h"
#include "candela/radiosity/solvers.h"

namespace candela {

struct GaussRule;

struct HierarchicalOptions {
  double bf_epsilon = 0.02;  // relative to the mean initial radiosity (power / area)
  int visibility_rays = 4;   // 0: no occlusion (the analytic oracle)
  int quadrature_order = 2;  // Gauss points per side on the receiver for a link's F
  double tolerance = 1e-4;
  int max_iterations = 1000;  // gather/push-pull sweeps per solve
  int max_refinements = 6;    // re-refinement passes after the first solve
  bool gauss_seidel = false;  // push-pull each root right after gathering it
  uint64_t seed = 0;
};

struct HierarchicalLink {
  int receiver = -1, source = -1;
  float form_factor = 0.0f;  // F_rs with visibility
  float unoccluded = 0.0f;   // F_rs without, for the oracle
};

struct HierarchicalResult {
  int iterations = 0;   // sweeps over all passes
  int refinements = 0;  // passes that split links
  double residual = 0.0;
  bool converged = false;
  uint64_t links = 0;
  uint64_t form_factors = 0;  // oracle evaluations (link candidates)
  uint64_t rays = 0;
  double seconds = 0.0;
  size_t bytes = 0;  // links and per-element state
};

class HierarchicalRadiosity {
 public:
  // direct_irradiance: per leaf (radiosity/direct_light.h). `accel` on mesh.patch_scene().
  HierarchicalRadiosity(const PatchMesh& mesh, const Accel& accel,
                        std::span<const Color> direct_irradiance,
                        const HierarchicalOptions& options);

  HierarchicalResult solve(const std::atomic<bool>* cancel = nullptr);

  // Radiosity per element (inner nodes: area averages) and per leaf.
  const std::vector<Color>& radiosity() const { return B_; }
  std::vector<Color> leaf_radiosity() const;
  const std::vector<HierarchicalLink>& links() const { return links_; }
  // input (emission + direct light), absorbed (1 - rho) x the leaves' irradiance, escaped (what
  // leaves the patches minus what the links deliver).
  EnergyBalance energy_balance() const;
  // Per leaf: the irradiance its links (and its ancestors') deliver from emission E alone, the
  // direct light of emitters in the solution (for the two_pass display, display.h).
  std::vector<Color> leaf_irradiance_from_emission() const;

 private:
  void refine(int r, int s, double eps, std::vector<HierarchicalLink>& out, uint64_t& evals,
              uint64_t& rays) const;
  // One gather + push-pull over everything; returns the largest change of a leaf channel.
  double sweep(bool gauss_seidel);
  Color gather(int e) const;
  Color push_pull(int e, const Color& h_down, double& max_change);
  void index_links();

  const PatchMesh& mesh_;
  const Accel& accel_;
  HierarchicalOptions options_;
  const GaussRule* rule_;  // the receiver's quadrature for link form factors
  std::vector<Color> B_, H_gather_, H_direct_, H_leaf_;
  std::vector<HierarchicalLink> links_;
  std::vector<size_t> link_begin_;
  std::vector<double> leaf_scale_;  // per element: 1 / max(1, sum of F over a leaf's links)  // CSR
                                    // by receiver: links of e are [begin[e], begin[e+1])
};

}  // namespace candela
