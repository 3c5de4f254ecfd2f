// Issue 18: the radiosity energy books balance (< 0.2 %) with every form-factor method, and the
// matrix is reciprocal. On Bitterli's Cornell box (the Tungsten file) and scenes/cornell_box.json,
// 300 patches (the balance does not depend on the patch count: it is exact for a reciprocal
// matrix up to the solver's residual, radiosity/reciprocity.h): input (emission + direct light)
// = absorbed + escaped, as RadiosityStats::energy computes it, for form_factors hemicube,
// raycast and analytic with the full matrix, and for hierarchical radiosity's links. And
// enforce_reciprocity on each method's matrix: A_i F_ij = A_j F_ji to float rounding, the row
// sums kept (min(s_i, 1)).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <memory>

#include "candela/core/log.h"
#include "candela/integrators/radiosity.h"
#include "candela/job/render_job.h"
#include "candela/radiosity/full_matrix.h"
#include "candela/radiosity/reciprocity.h"
#include "candela/scene/load_scene.h"
#include "candela/scene/scene_json.h"

namespace candela::test {
namespace {

const std::string kTungsten =
    std::string(CANDELA_SHARED_DIR) + "/verify/cornell/bitterli_cc0/tungsten_scene.json";
const std::string kCandela = std::string(CANDELA_SOURCE_DIR) + "/scenes/cornell_box.json";

std::unique_ptr<Scene> small(const std::string& path) {
  auto scene = std::make_unique<Scene>(load_scene(path));
  scene->camera.width = scene->camera.height = 4;
  scene->render.spp = 1;
  scene->render.integrator = "radiosity";
  return scene;
}

RadiosityStats prepare(const std::string& path, const std::vector<std::string>& sets) {
  auto scene = small(path);
  apply_setting_override(*scene, "radiosity.patches=300");
  apply_setting_override(*scene, "radiosity.display=flat");
  for (const std::string& s : sets) apply_setting_override(*scene, s);
  RenderControl control;
  const RenderResult r = render_scene(*scene, control);
  return dynamic_cast<const RadiosityIntegrator&>(*r.prepared).stats();
}

void check_books(const std::string& path) {
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is not on this machine";
  set_log_level(LogLevel::kWarning);
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {"full, hemicube", {"radiosity.method=full", "radiosity.form_factors=hemicube"}},
      {"full, raycast", {"radiosity.method=full", "radiosity.form_factors=raycast"}},
      {"full, analytic", {"radiosity.method=full", "radiosity.form_factors=analytic"}},
      {"hierarchical, raycast", {"radiosity.method=hierarchical"}},
      {"hierarchical, analytic",
       {"radiosity.method=hierarchical", "radiosity.form_factors=analytic"}},
  };
  for (const auto& [name, sets] : cases) {
    const RadiosityStats s = prepare(path, sets);
    std::printf("%s: %s: %s\n", std::filesystem::path(path).filename().c_str(), name.c_str(),
                s.energy.describe().c_str());
    EXPECT_LT(s.energy.imbalance(), 0.002) << name;
  }
  // Not vacuous: without reciprocity the hemicube's books are off by more.
  const RadiosityStats off = prepare(path, {"radiosity.method=full", "radiosity.reciprocal=false"});
  std::printf("hemicube, reciprocal=false: imbalance %.4f\n", off.energy.imbalance());
  EXPECT_GT(off.energy.imbalance(), 0.004);
  set_log_level(LogLevel::kInfo);
}

TEST(RadiosityEnergy, BalancesWithEveryMethodOnTheTungstenCornellBox) {
  check_books(kTungsten);
}
TEST(RadiosityEnergy, BalancesWithEveryMethodOnTheCandelaCornellBox) {
  check_books(kCandela);
}

TEST(RadiosityEnergy, EnforcedReciprocityKeepsRowSums) {
  set_log_level(LogLevel::kWarning);
  auto scene = small(kCandela);
  MeshingOptions mo;
  mo.patches = 300;
  const PatchMesh mesh(*scene, mo);
  const Accel accel(mesh.patch_scene());
  std::vector<double> area;
  for (int leaf : mesh.leaves()) area.push_back(mesh.element(leaf).area);
  for (FormFactorMethod m :
       {FormFactorMethod::kHemicube, FormFactorMethod::kRaycast, FormFactorMethod::kAnalytic}) {
    FormFactorOptions fo;
    fo.method = m;
    FormFactorMatrix F = compute_form_factor_matrix(mesh, accel, fo);
    std::vector<double> target;
    for (int i = 0; i < F.n; ++i) target.push_back(std::min(1.0, F.row_sum(i)));
    const double before = reciprocity_error(F, area);
    const ReciprocityResult r = enforce_reciprocity(F, area);
    const double after = reciprocity_error(F, area);
    std::printf("method %d: asymmetry %.3g -> %.3g, %d iterations\n", static_cast<int>(m), before,
                after, r.iterations);
    EXPECT_LT(after, 1e-6);  // float storage
    EXPECT_DOUBLE_EQ(r.asymmetry_before, before);
    for (int i = 0; i < F.n; ++i) EXPECT_NEAR(F.row_sum(i), target[static_cast<size_t>(i)], 1e-5);
  }
  set_log_level(LogLevel::kInfo);
}

}  // namespace
}  // namespace candela::test
