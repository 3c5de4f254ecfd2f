// Rendering a scene through render_scene() in tests, and the agreement check of two films used
// by the algorithm-agreement tests: image mean within 1 % and every 8 x 8 block within 3 %, each
// plus 5 standard errors of the difference (the films' per-pixel variances).
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "candela/render/render_job.h"
#include "candela/scene/scene_json.h"
#include "film_stats.h"

namespace candela::test {

struct Rendered {
  std::unique_ptr<Scene> scene;
  RenderResult result;
  const Film& film() const { return *result.film; }
};

inline Rendered render(std::unique_ptr<Scene> scene, const std::string& integrator, int spp,
                       const std::vector<std::string>& sets = {}) {
  scene->render.integrator = integrator;
  for (const std::string& s : sets) apply_setting_override(*scene, s);
  RenderControl control;
  control.spp = spp;
  RenderResult result = render_scene(*scene, control);
  return Rendered{std::move(scene), std::move(result)};
}

// A scene given as JSON text, with --set overrides and optionally another integrator.
inline Rendered render_json(const std::string& json, const std::vector<std::string>& sets = {},
                            std::optional<std::string> integrator = std::nullopt) {
  auto scene = std::make_unique<Scene>(load_scene_from_string(json, "test.json"));
  if (integrator) scene->render.integrator = *integrator;
  for (const std::string& s : sets) apply_setting_override(*scene, s);
  RenderControl control;
  RenderResult result = render_scene(*scene, control);
  return Rendered{std::move(scene), std::move(result)};
}

inline std::unique_ptr<Scene> scene_file(const std::string& name, int width, int height) {
  auto scene = std::make_unique<Scene>(load_scene(std::string(CANDELA_SOURCE_DIR) + "/" + name));
  scene->camera.width = width;
  scene->camera.height = height;
  return scene;
}

inline void expect_agreement(const Film& reference, const Film& film, const char* what) {
  const RegionEstimate a = image_estimate(reference), b = image_estimate(film);
  std::printf("%s: mean (%.6f, %.6f, %.6f) vs reference (%.6f, %.6f, %.6f)\n", what, b.mean.r,
              b.mean.g, b.mean.b, a.mean.r, a.mean.g, a.mean.b);
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(b.mean[c], a.mean[c],
                0.01 * a.mean[c] + 5.0 * std::hypot(a.standard_error[c], b.standard_error[c]))
        << what << " image mean, channel " << c;
  double worst = 0.0, worst_se = 0.0;
  for (int by = 0; by < film.height(); by += 8)
    for (int bx = 0; bx < film.width(); bx += 8) {
      const RegionEstimate p = region_estimate(reference, bx, by, bx + 8, by + 8);
      const RegionEstimate r = region_estimate(film, bx, by, bx + 8, by + 8);
      for (int c = 0; c < 3; ++c) {
        const double se = std::hypot(p.standard_error[c], r.standard_error[c]);
        EXPECT_NEAR(r.mean[c], p.mean[c], 0.03 * p.mean[c] + 5.0 * se)
            << what << " block " << bx << "," << by << " channel " << c;
        if (p.mean[c] > 0 && std::abs(r.mean[c] / p.mean[c] - 1) > worst) {
          worst = std::abs(r.mean[c] / p.mean[c] - 1);
          worst_se = se / p.mean[c];
        }
      }
    }
  std::printf("%s: largest block difference %.2f %% (standard error of the difference %.2f %%)\n",
              what, 100 * worst, 100 * worst_se);
}

}  // namespace candela::test
