// Issue 18's bound for "right at default settings": a scene rendered with only its integrator
// chosen (the scene's own settings and the integrator's defaults: spp, photon counts, patches,
// display) has its image mean within 1 % and every 4 x 4 and 8 x 8 block within 2 % of a
// reference, each + 5 standard errors (of the render and, when the reference EXR has a variance
// layer, of the reference). Only the image size is made small.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <string>

#include "candela/film/reference_comparison.h"
#include "candela/job/render_job.h"
#include "candela/scene/scene_json.h"

namespace candela::test {

inline const std::string kBitterliFolder =
    std::string(CANDELA_SHARED_DIR) + "/verify/cornell/bitterli_cc0";
inline const std::string kTungstenReference = kBitterliFolder + "/cornell-box_TungstenRender.exr";

// Renders `scene_path` with `integrator` at size x size and default settings, compares it with
// `reference` (box-downsampled) and returns the comparison (printed).
inline ReferenceComparison render_at_defaults(const std::string& scene_path,
                                              const std::string& integrator, int size,
                                              const std::string& reference) {
  auto scene = std::make_unique<Scene>(load_scene(scene_path));
  scene->camera.width = scene->camera.height = size;
  scene->render.integrator = integrator;
  scene->render.integrator_pointer.clear();
  RenderControl control;  // spp 0: the scene's, else the integrator's default
  const RenderResult result = render_scene(*scene, control);
  const ReferenceImage ref = load_reference_with_variance(reference, size, size);
  const ReferenceComparison c =
      compare_to_reference(*result.film, ref.image, {0.01, 5.0}, {{4, 0.02, 5.0}, {8, 0.02, 5.0}},
                           ref.variance ? &*ref.variance : nullptr);
  std::printf("%s", describe_comparison(c, std::filesystem::path(scene_path).filename().string() +
                                               " " + integrator + " at defaults (" +
                                               std::to_string(result.spp) + " spp) vs " +
                                               std::filesystem::path(reference).filename().string())
                        .c_str());
  return c;
}

// EXPECTs the bound, listing every block outside it.
inline void expect_within_default_bound(const ReferenceComparison& c) {
  EXPECT_TRUE(c.mean_ok) << "image mean outside 1 % + 5 SE";
  for (const BlockResult& b : c.blocks)
    for (const RegionError& e : b.failed)
      ADD_FAILURE() << b.tolerance.size << "x" << b.tolerance.size << " block (" << e.x0 << ", "
                    << e.y0 << ") channel " << e.channel << ": " << e.render << " vs "
                    << e.reference << " (SE " << e.standard_error << ")";
}

}  // namespace candela::test
