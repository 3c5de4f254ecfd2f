// `candela compare SCENE -i A,B,...`: renders one scene with several integrators (same camera,
// seed and budget) and reports how their images agree (render/compare.h).
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "candela/core/error.h"
#include "candela/core/log.h"
#include "candela/core/parallel.h"
#include "candela/film/film_stats.h"
#include "candela/film/image_io.h"
#include "candela/render/compare.h"
#include "candela/render/render_job.h"
#include "candela/scene/scene_json.h"
#include "commands.h"

namespace candela::cli {

void add_compare_command(CLI::App& app, CompareOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "compare", "render a scene with several integrators and compare the images");
  cmd->add_option("scene", o.scene, "scene file")->required();
  cmd->add_option("-i,--integrators", o.integrators, "integrators, comma-separated (at least 2)")
      ->delimiter(',')
      ->required();
  cmd->add_option("--spp", o.spp, "samples per pixel for every integrator")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--time", o.time_s, "time budget per integrator in seconds")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--set", o.set, "integrator setting NAME.KEY=VALUE");
  cmd->add_option("--threads", o.threads, "worker threads (0 = all cores)");
  cmd->add_option("-o,--output-dir", o.output_dir,
                  "folder for the difference images (default: the current folder)");
}

int run_compare(const CompareOptions& o) {
  if (o.integrators.size() < 2)
    throw InputError("compare: -i needs at least two integrators, e.g. -i path,radiosity");
  set_log_level(LogLevel::kWarning);
  Scene scene = load_scene(o.scene);
  if (o.spp) scene.render.spp = *o.spp;
  if (o.time_s) scene.render.time_budget_s = *o.time_s;
  for (const std::string& s : o.set) apply_setting_override(scene, s);
  std::vector<Scene> scenes;
  std::vector<std::string> labels;  // the integrator, with #k if it is named more than once
  for (size_t i = 0; i < o.integrators.size(); ++i) {
    const std::string& name = o.integrators[i];
    const auto count = std::count(o.integrators.begin(), o.integrators.end(), name);
    labels.push_back(count > 1 ? fmt::format("{}#{}", name, i + 1) : name);
    Scene s = scene;
    s.render.integrator = name;
    s.render.integrator_pointer.clear();
    resolve_integrator(s);  // an unknown name fails before any work
    scenes.push_back(std::move(s));
  }
  const std::filesystem::path dir = o.output_dir.empty() ? "." : o.output_dir;
  std::filesystem::create_directories(dir);

  ThreadLimit limit(o.threads);
  std::vector<RenderResult> results;
  std::printf("%-10s %8s %12s  %-38s %s\n", "integrator", "spp", "render s", "image mean (R, G, B)",
              "standard error");
  for (const Scene& s : scenes) {
    RenderControl control;
    results.push_back(render_scene(s, control));
    const RegionStats st =
        region_stats(*results.back().film, 0, 0, s.camera.width, s.camera.height);
    std::printf(
        "%s\n",
        fmt::format("{:<10} {:>8} {:>12.3f}  ({:.6g}, {:.6g}, {:.6g}){:<8} ({:.2g}, {:.2g}, "
                    "{:.2g})",
                    labels[results.size() - 1], results.back().spp, results.back().render_s,
                    st.mean.r, st.mean.g, st.mean.b, "", st.standard_error.r, st.standard_error.g,
                    st.standard_error.b)
            .c_str());
  }
  for (size_t i = 0; i < results.size(); ++i)
    if (results[i].spp < 2)
      std::printf(
          "note: %s has %d sample per pixel, so its standard error cannot be estimated "
          "(shown as 0); give --spp 2 or more for Monte Carlo integrators\n",
          labels[i].c_str(), results[i].spp);
  bool all_agree = true;
  std::printf(
      "\npair                     relative difference of means (R, G, B)  blocks outside "
      "(of 64)  worst block  verdict\n");
  for (size_t i = 0; i < results.size(); ++i)
    for (size_t j = i + 1; j < results.size(); ++j) {
      const FilmComparison c = compare_films(*results[i].film, *results[j].film);
      all_agree = all_agree && c.agree();
      const std::string pair = labels[i] + " vs " + labels[j];
      std::string file = fmt::format("diff_{}_vs_{}.png", labels[i], labels[j]);
      std::replace(file.begin(), file.end(), '#', '_');
      const std::string image = (dir / file).string();
      WriteOptions wo;
      wo.srgb = false;
      write_image(image, difference_image(*results[i].film, *results[j].film), wo);
      std::printf(
          "%s\n",
          fmt::format("{:<24} ({:+.3f}%, {:+.3f}%, {:+.3f}%){:>10} {:>14}  ({}, {}) x{:.2f}  "
                      "{}",
                      pair, 100.0 * c.relative_difference.r, 100.0 * c.relative_difference.g,
                      100.0 * c.relative_difference.b, "", c.blocks_outside, c.worst_block_x,
                      c.worst_block_y, c.worst_block_ratio,
                      c.agree() ? "AGREE" : (c.mean_agrees ? "DIFFER (blocks)" : "DIFFER (mean)"))
              .c_str());
      std::printf("  difference image: %s\n", image.c_str());
    }
  std::printf(
      "\nAgreement: |a - b| <= 1 %% of b + 5 standard errors for the image mean, and 3 %% + 5 "
      "standard errors for each of 8x8 blocks; 'worst block' is the largest difference over its "
      "bound.\n");
  return all_agree ? 0 : 2;
}

}  // namespace candela::cli
