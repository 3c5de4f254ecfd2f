// `radiosity`: the seed chapter's section 6.5.3 (Goral et al. 1984; Cohen & Greenberg 1985;
// Cohen & Wallace 1993). Every shape becomes small flat patches (radiosity/patch_mesh.h), form
// factors between them are computed by the hemicube, by ray casting or in closed form, the
// system B_i = E_i + rho_i sum_k F_ik B_k is solved (Jacobi, Gauss-Seidel, progressive
// shooting), or hierarchically (Hanrahan, Salzman & Aupperle 1991) where a full matrix would not
// fit, and the image is rendered from the patch radiosities: flat, smooth, by a final gather, or
// (the default) two-pass: direct light per pixel, the indirect part interpolated (display.h).
// The matrix is made reciprocal (radiosity/reciprocity.h) so that energy balances.
// Light paths L D* E. Point, spot, directional and environment lights shoot their direct
// illumination onto the patches first; materials reflect with their diffuse coefficient k_d.
//
// Light path expressions (render.paths, render.lpe_layers; docs/LPE.md "radiosity"): the
// image of an expression is the part of L D* E it matches, sorted by the number of diffuse
// reflections with the Neumann terms of the solution (radiosity/bounce_terms.h).
//
// Settings (render.radiosity): method, form_factors, solver, patches, patch_area, hemicube_res,
// hemicube_points, raycast_samples, quadrature_order, visibility_rays, bf_epsilon, tolerance,
// max_iterations, direct_samples, display, final_gather, indirect_points, indirect_rays,
// reciprocal, export. docs/INTEGRATORS.md documents
// them.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "candela/camera/camera.h"
#include "candela/geometry/accel.h"
#include "candela/integrators/integrator.h"
#include "candela/lpe/render_expressions.h"
#include "candela/radiosity/bounce_terms.h"
#include "candela/radiosity/direct_light.h"
#include "candela/radiosity/display.h"
#include "candela/radiosity/patch_mesh.h"
#include "candela/radiosity/solvers.h"

namespace candela {

std::vector<SettingSpec> radiosity_settings_schema();

// What prepare() did, for logs, tests and benchmarks.
struct RadiosityStats {
  std::string method;  // "full" or "hierarchical"
  int patches = 0;     // leaves
  int elements = 0;    // quadtree nodes
  uint64_t links = 0;  // hierarchical links, or nonzero matrix entries
  uint64_t form_factors = 0;
  uint64_t rays = 0;
  double mesh_s = 0, direct_s = 0, form_factor_s = 0, solve_s = 0;
  int iterations = 0;
  double residual = 0.0;
  bool converged = false;
  size_t bytes = 0;  // the matrix, or the links and element state
  EnergyBalance energy;
};

class RadiosityIntegrator : public Integrator {
 public:
  RadiosityIntegrator();
  ~RadiosityIntegrator() override;
  void prepare(const Scene& scene) override;
  void render(Film& film, RenderControl& control) override;
  int default_spp() const override { return 16; }

  const RadiosityStats& stats() const { return stats_; }
  const PatchMesh& mesh() const { return *mesh_; }
  const Accel& patch_accel() const { return *accel_; }
  // Radiosity B per leaf (W/m^2) as displayed (shooting: with the ambient term).
  std::span<const Color> leaf_radiosity() const { return leaf_radiosity_; }
  const RadiosityDisplay& display() const { return *display_; }
  DisplayMode display_mode() const { return mode_; }
  // final_gather and two_pass: direct light per pixel, so a displayed patch value stands for
  // one more diffuse reflection (light path expressions).
  bool gathers() const {
    return mode_ == DisplayMode::kFinalGather || mode_ == DisplayMode::kTwoPass;
  }

 private:
  // Fills lpe_leaf_radiosity_ from leaf_radiosity_ (B) and the leaves' emission E.
  void select_lpe_radiosity(std::span<const Color> emission, BounceTerms* terms, int shift,
                            double tolerance, int max_terms);
  const Scene* scene_ = nullptr;
  std::unique_ptr<Scene> flat_;  // the scene with its instances flattened, if it has any
  std::unique_ptr<PatchMesh> mesh_;
  std::unique_ptr<Accel> accel_;
  std::unique_ptr<Camera> camera_;
  std::unique_ptr<DirectLights> lights_;
  std::unique_ptr<EmitterSampler> emitters_;
  std::unique_ptr<RadiosityDisplay> display_;
  std::vector<Color> leaf_radiosity_;
  DisplayMode mode_ = DisplayMode::kSmooth;
  int gather_rays_ = 32;
  RadiosityStats stats_;
  // Light path expressions: per expression, the k of L D^k E it matches, the leaf radiosity
  // E + (its part of B - E) and a display of that.
  RenderExpressions lpe_;
  std::vector<BounceSet> bounce_sets_;
  std::vector<std::vector<Color>> lpe_leaf_radiosity_;
  std::vector<std::unique_ptr<RadiosityDisplay>> lpe_displays_;
};

}  // namespace candela
