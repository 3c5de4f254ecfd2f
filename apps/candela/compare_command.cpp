// `candela compare SCENE -i A,B,...`: renders one scene with several integrators (same camera,
// seed and budget) and reports how their images agree (job/compare.h). With `--lpe EXPR`
// (repeatable) there is one report per expression, in which every integrator that supports light
// path expressions renders only the paths EXPR matches (docs/LPE.md, "compare --lpe").
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <filesystem>

#include "candela/core/error.h"
#include "candela/core/log.h"
#include "candela/core/parallel.h"
#include "candela/film/film_stats.h"
#include "candela/image/contact_sheet.h"
#include "candela/image/image_io.h"
#include "candela/job/compare.h"
#include "candela/job/render_job.h"
#include "candela/job/settings_check.h"
#include "candela/lpe/lpe.h"
#include "candela/scene/scene_json.h"
#include "commands.h"

namespace candela::cli {

void add_compare_command(CLI::App& app, CompareOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "compare", "render a scene with several integrators and compare the images");
  cmd->add_option("scene", o.scene, "scene file")->required();
  // Split by run_compare (integrator_list), not by CLI11: an empty name is an error there.
  cmd->add_option("-i,--integrators", o.integrators,
                  "integrators, comma-separated (at least 2, or 1 with --against)")
      ->required();
  cmd->add_option("--spp", o.spp, "samples per pixel for every integrator")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--time", o.time_s, "time budget per integrator in seconds")
      ->check(time_budget_validator());
  cmd->add_option("--set", o.set, "integrator setting NAME.KEY=VALUE");
  cmd->add_option("--threads", o.threads, "worker threads (0 = all cores)");
  cmd->add_option("-o,--output-dir", o.output_dir,
                  "folder for the difference images (default: the current folder)");
  cmd->add_option("--against", o.against,
                  "a second scene file (any format, e.g. the same scene from another renderer): "
                  "each integrator renders both and the two images are compared");
  cmd->add_option("--reference", o.reference,
                  "a reference image (EXR, PFM or HDR of linear radiance, e.g. a long path render "
                  "or another renderer's): each integrator's render is compared with it, "
                  "box-downsampled to the render's size");
  cmd->add_option("--replicates", o.replicates,
                  "with --reference: render each integrator R times with different seeds and take "
                  "the standard errors from the replicates' spread (photon and sppm share photons "
                  "between pixels, which per-pixel variances do not see)")
      ->check(CLI::Range(1, 10000));
  cmd->add_option("--resolution", o.resolution,
                  "image size WIDTH,HEIGHT (overrides the camera's resolution)")
      ->delimiter(',')
      ->expected(2);
  cmd->add_option("--lpe", o.lpe,
                  "light path expression (repeatable): one report per expression, each "
                  "integrator that supports expressions rendering only the matching paths "
                  "(docs/LPE.md)");
}

namespace {

// Renders every scene, prints the table of means and every pair (or only `pairs` when given);
// true if all pairs agree. `whole[i]`: scene i renders all its paths although the report is for
// an expression. Difference images are named diff_A_vs_B<suffix>.png; the contact sheet of the
// renders and the differences (image/contact_sheet.h), titled `title`, is sheet<suffix>.png.
bool report(const std::vector<Scene>& scenes, const std::vector<std::string>& labels,
            const std::vector<bool>& whole, const std::filesystem::path& dir,
            const std::string& title, const std::string& suffix,
            std::vector<std::pair<size_t, size_t>> pairs = {}) {
  if (pairs.empty())
    for (size_t i = 0; i < scenes.size(); ++i)
      for (size_t j = i + 1; j < scenes.size(); ++j) pairs.emplace_back(i, j);
  std::vector<RenderResult> results;
  ContactSheetInput sheet;
  sheet.title = title;
  size_t width = 10;  // the label column
  for (const std::string& l : labels) width = std::max(width, l.size() + 1);
  std::printf("%s", fmt::format("{:<{}} {:>8} {:>12}  {:<38} {}\n", "integrator", width, "spp",
                                "render s", "image mean (R, G, B)", "standard error")
                        .c_str());
  for (const Scene& s : scenes) {
    RenderControl control;
    results.push_back(render_scene(s, control));
    const RegionStats st =
        region_stats(*results.back().film, 0, 0, s.camera.width, s.camera.height);
    std::printf(
        "%s\n",
        fmt::format("{:<{}} {:>8.0f} {:>12.3f}  ({:.6g}, {:.6g}, {:.6g}){:<8} ({:.2g}, {:.2g}, "
                    "{:.2g})",
                    labels[results.size() - 1] + (whole[results.size() - 1] ? "*" : ""), width,
                    achieved_spp(results.back()), results.back().render_s, st.mean.r, st.mean.g,
                    st.mean.b, "", st.standard_error.r, st.standard_error.g, st.standard_error.b)
            .c_str());
    // The tile is the PNG `candela render` writes of this film (exposure 0).
    const RenderResult& r = results.back();
    sheet.images.push_back(
        {to_8bit(r.film->resolve(), image_write_options(r, 0.0)),
         {{labels[results.size() - 1] + (whole[results.size() - 1] ? "*" : "")},
          {fmt::format("render {:.3f} s, {:g} spp", r.render_s, achieved_spp(r))},
          {fmt::format("mean {:.3g} {:.3g} {:.3g}", st.mean.r, st.mean.g, st.mean.b)}}});
  }
  for (size_t i = 0; i < results.size(); ++i)
    if (achieved_spp(results[i]) < 2.0)
      std::printf(
          "note: %s has %.3g samples per pixel, so its standard error cannot be estimated "
          "(shown as 0); give --spp 2 or more for Monte Carlo integrators\n",
          labels[i].c_str(), achieved_spp(results[i]));
  bool all_agree = true;
  std::printf(
      "\npair                     relative difference of means (R, G, B)  blocks outside "
      "(of 64)  worst block  verdict\n");
  for (const auto& [i, j] : pairs) {
    const FilmComparison c = compare_films(*results[i].film, *results[j].film);
    all_agree = all_agree && c.agree();
    const std::string pair = labels[i] + " vs " + labels[j];
    std::string file = fmt::format("diff_{}_vs_{}{}.png", labels[i], labels[j], suffix);
    std::replace(file.begin(), file.end(), '#', '_');
    const std::string image = (dir / file).string();
    WriteOptions wo;
    wo.srgb = false;
    const double scale = difference_scale(*results[i].film, *results[j].film);
    const Image difference = difference_image(*results[i].film, *results[j].film, scale);
    write_image(image, difference, wo);
    const std::string verdict =
        c.agree() ? "AGREE" : (c.mean_agrees ? "DIFFER (blocks)" : "DIFFER (mean)");
    sheet.differences.push_back(
        {{to_8bit(difference, wo),
          {{pair},
           {fmt::format("means {:+.2f}% {:+.2f}% {:+.2f}%", 100.0 * c.relative_difference.r,
                        100.0 * c.relative_difference.g, 100.0 * c.relative_difference.b)},
           {verdict, c.agree() ? Rgb8{130, 220, 130} : Rgb8{250, 120, 100}}}},
         scale});
    std::printf("%s\n",
                fmt::format("{:<24} ({:+.3f}%, {:+.3f}%, {:+.3f}%){:>10} {:>14}  ({}, {}) x{:.2f}  "
                            "{}",
                            pair, 100.0 * c.relative_difference.r, 100.0 * c.relative_difference.g,
                            100.0 * c.relative_difference.b, "", c.blocks_outside, c.worst_block_x,
                            c.worst_block_y, c.worst_block_ratio, verdict)
                    .c_str());
    std::printf("  difference image: %s\n", image.c_str());
  }
  const std::string sheet_file = (dir / fmt::format("sheet{}.png", suffix)).string();
  write_image(sheet_file, make_contact_sheet(sheet).image);
  std::printf("  sheet: %s\n", sheet_file.c_str());
  if (std::find(whole.begin(), whole.end(), true) != whole.end())
    std::printf("* does not support light path expressions: its whole image is compared\n");
  return all_agree;
}

}  // namespace

Scene with_integrator(const Scene& base, const std::string& name) {
  Scene s = base;
  s.render.integrator = name;
  s.render.integrator_pointer.clear();
  resolve_integrator(s);  // an unknown name fails before any work
  return s;
}

Scene load_for_compare(const std::string& path, const CompareOptions& o) {
  Scene scene = load_scene(path);
  validate_integrator_settings(scene);
  if (o.spp) scene.render.spp = *o.spp;
  if (o.time_s) {
    scene.render.time_budget_s = *o.time_s;
    if (!o.spp) scene.render.spp.reset();  // --time alone: as many passes as the time allows
  }
  for (const std::string& s : o.set) apply_setting_override(scene, s);
  apply_resolution(scene, o.resolution);
  return scene;
}

namespace {

// -o: the folder for the difference images, created if missing. An existing file is refused
// (compare writes several images: -o names a folder, unlike render's -o).
std::filesystem::path output_folder(const std::string& given) {
  namespace fs = std::filesystem;
  const fs::path dir = given.empty() ? "." : given;
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw InputError(
        fmt::format("compare: -o '{}' is a file; -o names the folder for the difference images",
                    given.substr(0, 100)));
  fs::create_directories(dir, ec);
  if (ec)
    throw InputError(fmt::format("compare: cannot create the folder '{}': {}", given.substr(0, 100),
                                 ec.message()));
  return dir;
}

// --against: every integrator renders both scenes; the report compares each integrator's two
// images (labels INTEGRATOR.STEM).
int compare_two_scenes(const CompareOptions& o) {
  if (!o.lpe.empty()) throw InputError("compare: --against and --lpe cannot be combined");
  const Scene a = load_for_compare(o.scene, o), b = load_for_compare(o.against, o);
  if (a.camera.width != b.camera.width || a.camera.height != b.camera.height)
    throw InputError(fmt::format(
        "compare: {} renders {}x{} and {} renders {}x{}: the images must "
        "have the same size",
        o.scene, a.camera.width, a.camera.height, o.against, b.camera.width, b.camera.height));
  std::vector<Scene> scenes;
  std::vector<std::string> labels;
  std::vector<std::pair<size_t, size_t>> pairs;
  for (const std::string& name : o.integrators) {
    for (const Scene* base : {&a, &b}) {
      scenes.push_back(with_integrator(*base, name));
      labels.push_back(
          fmt::format("{}.{}", name, std::filesystem::path(base->path).stem().string()));
    }
    pairs.emplace_back(scenes.size() - 2, scenes.size() - 1);
  }
  const std::filesystem::path dir = output_folder(o.output_dir);
  ThreadLimit limit(o.threads);
  const std::string title = fmt::format(
      "{} against {}, {}x{}", std::filesystem::path(o.scene).filename().string(),
      std::filesystem::path(o.against).filename().string(), a.camera.width, a.camera.height);
  const bool all_agree =
      report(scenes, labels, std::vector<bool>(scenes.size(), false), dir, title, "", pairs);
  std::printf(
      "\nAgreement: |a - b| <= 1 %% of b + 5 standard errors for the image mean, and 3 %% + 5 "
      "standard errors for each of 8x8 blocks; 'worst block' is the largest difference over its "
      "bound.\n");
  return all_agree ? 0 : 2;
}

}  // namespace

std::vector<std::string> integrator_list(const std::vector<std::string>& given) {
  std::vector<std::string> names;
  for (const std::string& list : given) {
    size_t begin = 0;
    for (;;) {
      const size_t end = std::min(list.find(',', begin), list.size());
      if (end == begin)
        throw InputError(fmt::format(
            "compare: -i '{}': an empty integrator name (at character {}); expected names "
            "separated by commas, e.g. -i path,photon",
            list.substr(0, 100), begin + 1));
      names.push_back(list.substr(begin, end - begin));
      if (end == list.size()) break;
      begin = end + 1;
    }
  }
  return names;
}

int run_compare(const CompareOptions& given) {
  CompareOptions o = given;
  o.integrators = integrator_list(given.integrators);
  set_log_level(LogLevel::kWarning);
  if (!o.reference.empty() && !o.against.empty())
    throw InputError("compare: --reference and --against cannot be combined");
  if (o.replicates > 1 && o.reference.empty())
    throw InputError("compare: --replicates needs --reference");
  if (!o.reference.empty()) return compare_with_reference(o);
  if (!o.against.empty()) return compare_two_scenes(o);
  if (o.integrators.size() < 2)
    throw InputError(
        "compare: -i needs at least two integrators, e.g. -i path,radiosity (or --against "
        "OTHER_SCENE to compare two scenes with each integrator)");
  Scene scene = load_for_compare(o.scene, o);
  std::vector<Scene> scenes;
  std::vector<std::string> labels;  // the integrator, with #k if it is named more than once
  for (size_t i = 0; i < o.integrators.size(); ++i) {
    const std::string& name = o.integrators[i];
    const auto count = std::count(o.integrators.begin(), o.integrators.end(), name);
    labels.push_back(count > 1 ? fmt::format("{}#{}", name, i + 1) : name);
    scenes.push_back(with_integrator(scene, name));
  }
  // Light path expressions: every one parses, and some integrator renders it, before any work.
  if (!o.lpe.empty()) {
    for (const std::string& e : o.lpe) lpe::Expression::parse(e);
    std::vector<std::string> supporting;
    for (const IntegratorInfo& i : integrator_registry())
      if (i.supports_lpe) supporting.push_back(i.name);
    if (std::none_of(scenes.begin(), scenes.end(),
                     [](const Scene& s) { return resolve_integrator(s).supports_lpe; }))
      throw InputError(fmt::format(
          "compare: --lpe needs at least one integrator that supports light path expressions "
          "({}); -i gave {}",
          fmt::join(supporting, ", "), fmt::join(o.integrators, ", ")));
  }
  const std::filesystem::path dir = output_folder(o.output_dir);
  ThreadLimit limit(o.threads);
  bool all_agree = true;
  const std::string title =
      fmt::format("{}, {}x{}", std::filesystem::path(o.scene).filename().string(),
                  scene.camera.width, scene.camera.height);
  if (o.lpe.empty()) {
    all_agree = report(scenes, labels, std::vector<bool>(scenes.size(), false), dir, title, "");
  } else {
    for (size_t k = 0; k < o.lpe.size(); ++k) {
      std::vector<Scene> with_paths = scenes;
      std::vector<bool> whole;
      for (Scene& s : with_paths) {
        whole.push_back(!resolve_integrator(s).supports_lpe);
        if (!whole.back()) s.render.paths = o.lpe[k];
      }
      const std::string expression = lpe::Expression::parse(o.lpe[k]).to_string();
      std::printf("%sLight path expression %zu: %s\n", k ? "\n" : "", k + 1, expression.c_str());
      all_agree =
          report(with_paths, labels, whole, dir, fmt::format("{}, paths {}", title, expression),
                 fmt::format("_lpe{}", k + 1)) &&
          all_agree;
    }
  }
  std::printf(
      "\nAgreement: |a - b| <= 1 %% of b + 5 standard errors for the image mean, and 3 %% + 5 "
      "standard errors for each of 8x8 blocks; 'worst block' is the largest difference over its "
      "bound.\n");
  return all_agree ? 0 : 2;
}

}  // namespace candela::cli
