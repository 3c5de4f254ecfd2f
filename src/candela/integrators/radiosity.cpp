#include "candela/integrators/radiosity.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <chrono>

#include "candela/core/error.h"
#include "candela/core/log.h"
#include "candela/core/memory_budget.h"
#include "candela/core/rng.h"
#include "candela/core/sampling.h"
#include "candela/integrators/opengl_fog.h"
#include "candela/media/subsurface_support.h"
#include "candela/radiosity/full_matrix.h"
#include "candela/radiosity/hierarchical.h"
#include "candela/radiosity/ply_export.h"
#include "candela/radiosity/reciprocity.h"
#include "candela/render/pixel_driver.h"
#include "candela/scene/instances.h"

namespace candela {

namespace {

// `method: auto` uses the full matrix up to this many patches (36 MB of form factors).
constexpr int kAutoFullMaxPatches = 3000;
// The full matrix is refused beyond this (4 N^2 bytes; 12 GiB is about 56 000 patches).
constexpr double kFullMatrixMaxBytes = 12.0 * (1ull << 30);

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// The solver's figures (full-matrix SolveResult or HierarchicalResult) in the stats.
template <class Result>
void record_solve(const Result& r, RadiosityStats* stats) {
  stats->solve_s = r.seconds;
  stats->iterations = r.iterations;
  stats->residual = r.residual;
  stats->converged = r.converged;
}

}  // namespace

std::vector<SettingSpec> radiosity_settings_schema() {
  return {
      choice_setting("method", "auto", {"auto", "full", "hierarchical"},
                     "full: the N x N form-factor matrix (4 N^2 bytes); hierarchical: Hanrahan, "
                     "Salzman & Aupperle 1991 links; auto: full up to 3000 patches"),
      choice_setting("form_factors", "auto", {"auto", "hemicube", "raycast", "analytic"},
                     "hemicube (Cohen & Greenberg 1985), raycast (Wallace et al. 1989, with "
                     "occlusion) or analytic (point-to-polygon, no occlusion); auto: hemicube "
                     "for full, raycast for hierarchical"),
      choice_setting("solver", "gauss_seidel", {"gauss_seidel", "jacobi", "shooting"},
                     "full: Gauss-Seidel, Jacobi or progressive shooting (Cohen et al. 1988); "
                     "hierarchical: jacobi or gauss_seidel gather/push-pull sweeps"),
      number_setting("patches", 2000, 1, 1e8,
                     "about this many patches in total (when patch_area is 0)", true),
      number_setting("patch_area", 0, 0, kInfinity,
                     "largest patch area in scene units^2 (0: from `patches`)"),
      number_setting("hemicube_res", 64, 4, 4096,
                     "hemicube top face N x N cells, sides N x N/2 (N rounded up to even)", true),
      number_setting("hemicube_points", 1, 1, 32,
                     "hemicubes per patch: 1 at its centre, n: an n x n Gauss rule over it", true),
      number_setting("raycast_samples", 1, 1, 32,
                     "raycast: n x n points on the source patch and n x n strata of the "
                     "receiving one",
                     true),
      bool_setting("reciprocal", true,
                   "full: make the form-factor matrix reciprocal, A_i F_ij = A_j F_ji, keeping "
                   "its row sums (radiosity/reciprocity.h), so that energy balances"),
      number_setting("quadrature_order", 4, 1, 64,
                     "analytic: an n x n Gauss rule over the source patch", true),
      number_setting("visibility_rays", 4, 0, 1024,
                     "hierarchical: rays per link for its visibility fraction", true),
      number_setting("bf_epsilon", 0.02, 1e-9, 1e3,
                     "hierarchical: refine a link while rho B F exceeds this times the mean "
                     "radiosity (emitted power / area)"),
      number_setting("tolerance", 1e-4, 1e-12, 1,
                     "stop when the relative residual max|E + rho F B - B| / max B is below"),
      number_setting("max_iterations", 1000, 1, 1e7,
                     "sweeps (shooting: times the patch count in shots)", true),
      number_setting("direct_samples", 4, 1, 4096,
                     "points per patch for point, spot, directional and environment light", true),
      choice_setting("display", "two_pass", {"flat", "smooth", "final_gather", "two_pass"},
                     "flat: one shade per patch; smooth: interpolated from vertices; "
                     "final_gather: one bounce from the solution (giving `final_gather` alone "
                     "selects it); two_pass: direct light per pixel, indirect interpolated"),
      number_setting("cover_rays", 16, 0, 4096,
                     "rays per point (2 x 2 per patch) that tell covered parts of patches (a "
                     "floor under a box) from visible ones; the solution samples only the "
                     "visible part (0: off)",
                     true),
      number_setting("indirect_rays", 256, 1, 65536,
                     "two_pass: rays near each corner of each patch that gather its indirect "
                     "irradiance",
                     true),
      number_setting("final_gather", 32, 1, 65536, "final gather rays per pixel sample", true),
      choice_setting("export", "", {},
                     "write the patches with their radiosity as a PLY file (vertex colours)"),
  };
}

RadiosityIntegrator::RadiosityIntegrator() = default;
RadiosityIntegrator::~RadiosityIntegrator() = default;

void RadiosityIntegrator::prepare(const Scene& scene) {
  scene_ = &scene;
  stats_ = RadiosityStats{};
  const auto num = [&](const char* key) { return setting_number(scene, "radiosity", key); };
  const auto str = [&](const char* key) { return setting_string(scene, "radiosity", key); };
  const auto inum = [&](const char* key) { return static_cast<int>(num(key)); };
  const uint64_t seed = scene.render.seed;
  if (!is_black(scene.ambient) && scene.ambient != Color(0.2))
    log_info("radiosity: the OpenGL ambient term is ignored (interreflection is computed instead)");
  note_fog_ignored(scene, "radiosity");
  note_subsurface_as_diffuse(scene, "radiosity");
  if (!scene.media.empty())
    log_warning(
        "radiosity: participating media (`media`, `medium`) are ignored: radiosity exchanges "
        "light between surfaces through vacuum (use `path` or `photon` for media)");

  // The display mode and the light path expressions first: an expression that this method
  // cannot render exactly is refused before the solve.
  std::string display = str("display");
  if (!setting_given(scene, "radiosity", "display") &&
      setting_given(scene, "radiosity", "final_gather"))
    display = "final_gather";
  mode_ = display == "flat"           ? DisplayMode::kFlat
          : display == "smooth"       ? DisplayMode::kSmooth
          : display == "final_gather" ? DisplayMode::kFinalGather
                                      : DisplayMode::kTwoPass;
  gather_rays_ = inum("final_gather");
  lpe_ = compile_render_expressions(scene, lpe::Automaton::Direction::kEyeToLight);
  bounce_sets_ = lpe_.automaton ? bounce_sets(*lpe_.automaton) : std::vector<BounceSet>{};
  // In final_gather and two_pass mode the gathered patch values stand for one more reflection
  // (display.h).
  const int shift = gathers() ? 1 : 0;
  bool needs_terms = false;
  for (size_t i = 0; i < bounce_sets_.size(); ++i) {
    const BounceSet& set = bounce_sets_[i];
    needs_terms = needs_terms || set.needs_terms(shift);
    if (set.empty())
      log_warning(
          "radiosity: light path expression '{}' matches none of the paths radiosity computes "
          "(L D* E); its {} is black",
          lpe_.expressions[i].source(), i < lpe_.layer_count ? "layer" : "image");
    else
      log_info("radiosity: light path expression '{}' selects L D^k E with {}",
               lpe_.expressions[i].source(), set.describe());
  }

  auto t = std::chrono::steady_clock::now();
  MeshingOptions mo;
  mo.patch_area = num("patch_area");
  mo.patches = inum("patches");
  mo.where = setting_location(scene, "radiosity", mo.patch_area > 0.0 ? "patch_area" : "patches");
  // Patches need world-space geometry: instances are flattened into copies for them.
  const Scene* world = &scene;
  if (!scene.instances.empty()) {
    flat_ = std::make_unique<Scene>(flatten_instances(scene));
    world = flat_.get();
    log_info("radiosity: {} instances flattened into {} world-space shapes for the patches",
             scene.instances.size(), flat_->shapes.size() - scene.shapes.size());
  }
  mesh_ = std::make_unique<PatchMesh>(*world, mo);
  accel_ = std::make_unique<Accel>(mesh_->patch_scene());
  camera_ = std::make_unique<Camera>(scene.camera);
  const int n = mesh_->leaf_count();
  stats_.patches = n;
  stats_.elements = static_cast<int>(mesh_->elements().size());
  stats_.mesh_s = seconds_since(t);
  log_info("radiosity: {} patches ({} elements, {} surfaces), target patch area {:.4g}", n,
           stats_.elements, mesh_->surfaces().size(), mesh_->target_patch_area());

  t = std::chrono::steady_clock::now();
  lights_ = std::make_unique<DirectLights>(*world);
  emitters_ = std::make_unique<EmitterSampler>(*mesh_);
  const std::vector<Color> direct =
      leaf_direct_irradiance(*mesh_, *accel_, *lights_, inum("direct_samples"), seed, &stats_.rays);
  stats_.direct_s = seconds_since(t);
  if (lights_->empty() && emitters_->empty())
    log_warning("radiosity: the scene has no lights; the image will be black");

  std::string method = str("method");
  if (method == "auto") method = n <= kAutoFullMaxPatches ? "full" : "hierarchical";
  if (needs_terms && method != "full")
    throw InputError(fmt::format(
        "radiosity: the light path expressions select some numbers of diffuse reflections and "
        "not others ({}), which needs the solution's Neumann terms: use method full (the "
        "hierarchical solver has only the total; with it an expression may select L E, "
        "L D E in final_gather display, or all the rest)",
        [&] {
          std::vector<std::string> parts;
          for (size_t i = 0; i < bounce_sets_.size(); ++i)
            if (bounce_sets_[i].needs_terms(shift))
              parts.push_back(fmt::format("'{}': {}", lpe_.expressions[i].source(),
                                          bounce_sets_[i].describe()));
          return fmt::format("{}", fmt::join(parts, "; "));
        }()));
  std::string ff = str("form_factors");
  if (ff == "auto") ff = method == "full" ? "hemicube" : "raycast";
  const std::string solver = str("solver");
  stats_.method = method;
  const double tolerance = num("tolerance");
  const int max_iterations = inum("max_iterations");

  std::vector<Color> rho(static_cast<size_t>(n)), emission(static_cast<size_t>(n));
  std::vector<double> area(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    const int e = mesh_->leaves()[static_cast<size_t>(i)];
    rho[static_cast<size_t>(i)] = mesh_->reflectance()[static_cast<size_t>(e)];
    emission[static_cast<size_t>(i)] = mesh_->exitance()[static_cast<size_t>(e)];
    area[static_cast<size_t>(i)] = mesh_->element(e).area;
  }
  // The covered parts of patches (radiosity/indirect_field.h): a patch exchanges light with
  // the area of it that is not inside a closed object, sampled at that part's centre.
  Coverage coverage;
  if (const int cover_rays = inum("cover_rays"); cover_rays > 0) {
    t = std::chrono::steady_clock::now();
    coverage = leaf_coverage(*mesh_, *accel_, 2, cover_rays, seed);
    stats_.rays += coverage.rays;
    std::vector<double> visible(area);
    int partly = 0;
    for (size_t i = 0; i < visible.size(); ++i) {
      visible[i] *= coverage.uncovered[i];
      partly += coverage.uncovered[i] > 0.0 && coverage.uncovered[i] < 1.0;
    }
    area.swap(visible);
    log_info("radiosity: {} patches covered (inside closed objects), {} partly, in {:.2f} s",
             coverage.covered_leaves, partly, seconds_since(t));
  }

  std::vector<Color> first_bounce;  // b1 = rho (D + F E) per leaf, for the two_pass display
  if (method == "full") {
    if (full_matrix_bytes(n) > kFullMatrixMaxBytes)
      throw InputError(fmt::format(
          "radiosity: method full needs {:.1f} GiB of form factors for {} patches (limit {:.0f} "
          "GiB); use method hierarchical or fewer patches",
          full_matrix_bytes(n) / (1ull << 30), n, kFullMatrixMaxBytes / (1ull << 30)));
    // The float matrix, and the solvers' per-patch vectors (in the mesh's estimate).
    require_memory(
        full_matrix_bytes(n), mo.where,
        fmt::format("the {:.3g} form factors of the full matrix of {} patches", double(n) * n, n),
        "use method hierarchical or fewer patches");
    FormFactorOptions fo;
    fo.method = ff == "hemicube"  ? FormFactorMethod::kHemicube
                : ff == "raycast" ? FormFactorMethod::kRaycast
                                  : FormFactorMethod::kAnalytic;
    fo.hemicube_res = inum("hemicube_res");
    fo.hemicube_points = inum("hemicube_points");
    fo.raycast_samples = inum("raycast_samples");
    fo.analytic_order = inum("quadrature_order");
    fo.seed = seed;
    fo.hemicube_at = coverage.centre;
    FormFactorMatrix F = compute_form_factor_matrix(*mesh_, *accel_, fo);
    if (current_stop_flag()->load()) return;  // Ctrl-C or --time: the render won't run
    stats_.form_factor_s = F.seconds;
    stats_.form_factors = F.evaluations;
    stats_.rays += F.rays;
    stats_.bytes = F.bytes();
    if (setting_bool(scene, "radiosity", "reciprocal")) {
      const ReciprocityResult rr = enforce_reciprocity(F, area);
      log_info(
          "radiosity: reciprocity enforced in {:.2f} s ({} scaling iterations): asymmetry "
          "max|A_i F_ij - A_j F_ji| / max A_i F_ij was {:.3g}, row sums kept to {:.2g}",
          rr.seconds, rr.iterations, rr.asymmetry_before, rr.row_error);
      stats_.form_factor_s += rr.seconds;
    }
    if (const RowNormalisation rn = normalise_row_sums(F); rn.rows > 0)
      log_warning(
          "radiosity: {} form-factor rows summed above 1 (largest {:.4g}, form_factors {}; "
          "analytic ones ignore occlusion) and were scaled to 1",
          rn.rows, rn.largest, ff);
    for (float f : F.f) stats_.links += f != 0.0f;
    log_info("radiosity: {} form factors ({}) in {:.2f} s ({:.3g} per second, {} rays), {:.1f} MB",
             F.evaluations, ff, F.seconds, F.evaluations / std::max(F.seconds, 1e-9), F.rays,
             F.bytes() / 1e6);
    std::vector<Color> e_total(static_cast<size_t>(n));
    for (size_t i = 0; i < e_total.size(); ++i) e_total[i] = emission[i] + rho[i] * direct[i];
    SolveOptions so;
    so.kind = solver == "jacobi"     ? SolverKind::kJacobi
              : solver == "shooting" ? SolverKind::kShooting
                                     : SolverKind::kGaussSeidel;
    so.tolerance = tolerance;
    so.max_iterations = max_iterations;
    const SolveResult r = solve_radiosity(F, e_total, rho, area, so, leaf_radiosity_);
    record_solve(r, &stats_);
    stats_.energy = energy_balance(F, emission, direct, rho, area, leaf_radiosity_);
    first_bounce.resize(static_cast<size_t>(n));
    for (size_t i = 0; i < first_bounce.size(); ++i)
      first_bounce[i] = rho[i] * (direct[i] + gather_row(F, i, emission));
    if (needs_terms) {
      // b_1 = rho D + rho F E (radiosity/bounce_terms.h), from the same matrix.
      std::vector<Color> first(static_cast<size_t>(n));
      for (size_t i = 0; i < first.size(); ++i)
        first[i] = rho[i] * direct[i] + rho[i] * gather_row(F, i, emission);
      BounceTerms terms(F, rho, std::move(first));
      select_lpe_radiosity(emission, &terms, shift, tolerance, max_iterations);
    }
    if (so.kind == SolverKind::kShooting)
      for (size_t i = 0; i < leaf_radiosity_.size(); ++i)
        leaf_radiosity_[i] += rho[i] * r.ambient;  // Cohen et al. 1988 section 4
    log_info("radiosity: {} {} {} in {:.2f} s, residual {:.3g}{}", solver,
             so.kind == SolverKind::kShooting ? "shots" : "iterations", r.iterations, r.seconds,
             r.residual, r.converged ? "" : " (not converged: max_iterations)");
  } else {
    if (ff == "hemicube")
      throw InputError(
          "radiosity: form_factors hemicube needs method full (a hemicube gives a whole row of "
          "the matrix; hierarchical links are estimated pair by pair: raycast or analytic)");
    if (solver == "shooting")
      throw InputError(
          "radiosity: solver shooting needs method full (hierarchical radiosity gathers along "
          "links: jacobi or gauss_seidel)");
    HierarchicalOptions ho;
    ho.bf_epsilon = num("bf_epsilon");
    ho.visibility_rays = ff == "analytic" ? 0 : inum("visibility_rays");
    ho.tolerance = tolerance;
    ho.max_iterations = max_iterations;
    ho.gauss_seidel = solver == "gauss_seidel";
    ho.seed = seed;
    // The initial links before refinement: one per ordered pair of roots on different surfaces
    // that face each other and see each other (Hanrahan, Salzman and Aupperle 1991, section 4);
    // a quarter of the pairs for surfaces of every orientation. Refinement adds to them.
    const double roots = static_cast<double>(mesh_->roots().size());
    require_memory(0.25 * roots * roots * sizeof(HierarchicalLink), mo.where,
                   fmt::format("about {:.3g} initial links between the {} input patches of the "
                               "hierarchy",
                               0.25 * roots * roots, mesh_->roots().size()),
                   "use fewer, larger input shapes: each triangle of a mesh is an input patch");
    HierarchicalRadiosity hr(*mesh_, *accel_, direct, ho);
    const HierarchicalResult r = hr.solve();
    if (current_stop_flag()->load()) return;  // Ctrl-C or --time: the render won't run
    leaf_radiosity_ = hr.leaf_radiosity();
    record_solve(r, &stats_);
    stats_.links = r.links;
    stats_.form_factors = r.form_factors;
    stats_.rays += r.rays;
    stats_.bytes = r.bytes;
    stats_.energy = hr.energy_balance();
    first_bounce = hr.leaf_irradiance_from_emission();
    for (size_t i = 0; i < first_bounce.size(); ++i)
      first_bounce[i] = rho[i] * (direct[i] + first_bounce[i]);
    log_info(
        "radiosity: hierarchical: {} links, {} form factors, {} refinement passes, {} sweeps in "
        "{:.2f} s, residual {:.3g}, {:.1f} MB",
        r.links, r.form_factors, r.refinements, r.iterations, r.seconds, r.residual, r.bytes / 1e6);
  }
  log_info("radiosity: energy {}", stats_.energy.describe());

  const std::string path = str("export");
  if (!path.empty()) {
    try {
      write_patches_ply(path, *mesh_, leaf_radiosity_);
      log_info("radiosity: wrote {} patches to '{}'", n, path);
    } catch (const InputError& e) {
      record_output_failure(e.what());  // the render goes on; reported after the image
    }
  }

  display_ =
      std::make_unique<RadiosityDisplay>(*mesh_, *accel_, leaf_radiosity_, *lights_, *emitters_);
  if (lpe_.automaton && !needs_terms)
    select_lpe_radiosity(emission, nullptr, shift, tolerance, max_iterations);
  lpe_displays_.clear();
  for (const std::vector<Color>& b : lpe_leaf_radiosity_)
    lpe_displays_.push_back(
        std::make_unique<RadiosityDisplay>(*mesh_, *accel_, b, *lights_, *emitters_));
  if (mode_ == DisplayMode::kTwoPass) {
    t = std::chrono::steady_clock::now();
    const int rays = inum("indirect_rays");
    uint64_t traced = display_->prepare_two_pass(rays, seed, first_bounce);
    // An expression's leaf values hold b1 iff it selects L D D E (j = 1 at the gather hit).
    for (size_t i = 0; i < lpe_displays_.size(); ++i)
      traced += lpe_displays_[i]->prepare_two_pass(rays, seed,
                                                   bounce_sets_[i].contains(2)
                                                       ? std::span<const Color>(first_bounce)
                                                       : std::span<const Color>());
    stats_.rays += traced;
    log_info(
        "radiosity: two_pass indirect field: {} rays in {:.2f} s, {} of {} patches covered "
        "(inside closed objects)",
        traced, seconds_since(t), display_->indirect_field().covered_leaves, n);
  }
}

void RadiosityIntegrator::select_lpe_radiosity(std::span<const Color> emission, BounceTerms* terms,
                                               int shift, double tolerance, int max_terms) {
  std::vector<Color> reflected(leaf_radiosity_.size());
  for (size_t i = 0; i < reflected.size(); ++i) reflected[i] = leaf_radiosity_[i] - emission[i];
  lpe_leaf_radiosity_.clear();
  for (const BounceSet& set : bounce_sets_) {
    std::vector<Color> b = select_reflected(set, shift, reflected, terms, tolerance, max_terms);
    for (size_t i = 0; i < b.size(); ++i) b[i] += emission[i];
    lpe_leaf_radiosity_.push_back(std::move(b));
  }
}

void RadiosityIntegrator::render(Film& film, RenderControl& control) {
  const bool final_gather = gathers();
  PixelDriverOptions o("radiosity", *camera_, scene_->render.seed);
  o.expressions = &lpe_;
  render_pixels(film, control, o, [&](const Ray& ray, PixelSample& s) {
    if (!s.lpe) return display_->radiance(ray, mode_, gather_rays_, s.rng, s.rays);
    // Each expression's display sees the same camera ray and the same gather rays (the
    // generator restarts from here), so that disjoint expressions sum to the image.
    const Pcg32 start = s.rng;
    Color image(0.0);
    if (!lpe_.filter_paths) image = display_->radiance(ray, mode_, gather_rays_, s.rng, s.rays);
    for (size_t i = 0; i < lpe_displays_.size(); ++i) {
      Pcg32 r = start;
      RadiosityDisplay::Parts p;
      lpe_displays_[i]->radiance(ray, mode_, gather_rays_, r, s.rays, &p);
      const BounceSet& set = bounce_sets_[i];
      s.lpe[i] = (set.contains(0) ? p.emitted : Color(0.0)) +
                 (final_gather && set.contains(1) ? p.direct : Color(0.0)) + p.reflected;
    }
    return image;
  });
}

}  // namespace candela
