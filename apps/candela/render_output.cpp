// What `candela render` writes after the render (README "Use"): the image, or when that fails a
// rescue copy in the working directory; the checkpoint of an unfinished render with the exact
// command that continues it; the failures of side outputs, reported after the image is safe.
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "candela/core/error.h"
#include "candela/core/log.h"
#include "candela/film/traversal_heatmap.h"
#include "candela/image/image_format.h"
#include "candela/image/image_io.h"
#include "candela/job/registry.h"
#include "candela/render/checkpoint.h"
#include "commands.h"

namespace candela::cli {

CLI::Validator time_budget_validator() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        double t = 0.0;
        try {
          size_t used = 0;
          t = std::stod(value, &used);
          if (used != value.size()) t = std::numeric_limits<double>::quiet_NaN();
        } catch (const std::exception&) {
          t = std::numeric_limits<double>::quiet_NaN();
        }
        if (std::isfinite(t) && t > 0.0) return "";
        return fmt::format("expected a positive finite number of seconds, found '{}'",
                           value.substr(0, 100));
      },
      "SECONDS > 0");
}

std::string shell_quote(const std::string& arg) {
  if (!arg.empty() &&
      arg.find_first_not_of(
          "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_./=,:+@%-") ==
          std::string::npos)
    return arg;
  std::string quoted = "'";
  for (const char c : arg) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::string resume_command(const RenderOptions& o, const std::string& output,
                           const std::string& checkpoint) {
  // Every option that enters the checkpoint's fingerprint or the image file, as given.
  std::string c = fmt::format("{} render {} -o {}", shell_quote(o.program), shell_quote(o.scene),
                              shell_quote(output));
  auto add = [&c](const std::string& flag, const std::string& value) {
    c += fmt::format(" {} {}", flag, shell_quote(value));
  };
  if (o.integrator) add("-i", *o.integrator);
  if (o.spp) add("--spp", std::to_string(*o.spp));
  if (o.time_s) add("--time", fmt::format("{}", *o.time_s));
  if (o.max_depth) add("--max-depth", std::to_string(*o.max_depth));
  if (o.seed) add("--seed", std::to_string(*o.seed));
  if (o.accel) add("--accel", *o.accel);
  for (const std::string& s : o.set) add("--set", s);
  if (!o.resolution.empty())
    add("--resolution", fmt::format("{},{}", o.resolution[0], o.resolution[1]));
  if (!o.paths.empty()) add("--paths", o.paths);
  for (const std::string& l : o.lpe) add("--lpe", l);
  if (!o.radiosity_export.empty()) add("--radiosity-export", o.radiosity_export);
  if (o.gl_per_pixel) c += " --gl-per-pixel";
  if (o.exposure != 0.0) add("--exposure", fmt::format("{}", o.exposure));
  add("--resume", checkpoint);
  return c;
}

void check_not_an_input(const std::string& flag, const std::string& output, const Scene& scene,
                        const RenderOptions& o) {
  namespace fs = std::filesystem;
  std::vector<std::pair<std::string, std::string>> inputs = {{o.scene, "the scene file"}};
  if (!o.resume.empty()) inputs.emplace_back(o.resume, "the checkpoint to resume");
  for (const Texture& t : scene.textures)
    if (!t.file.empty()) inputs.emplace_back(t.file, "a texture of the scene");
  for (const Light& l : scene.lights)
    if (const auto* env = std::get_if<EnvironmentLight>(&l); env && !env->file.empty())
      inputs.emplace_back(env->file, "the scene's environment image");
  for (const Medium& m : scene.media)
    if (!m.file.empty()) inputs.emplace_back(m.file, "a medium's grid file");
  for (const auto& [path, what] : inputs) {
    std::error_code ec;
    if (fs::equivalent(fs::path(output), fs::path(path), ec))
      throw InputError(
          fmt::format("{} '{}' is {} ('{}'): writing it would overwrite that file; "
                      "choose another output",
                      flag, output.substr(0, 100), what, path.substr(0, 100)));
  }
}

namespace {

std::string rescue_path(const std::string& output, const std::string& extension) {
  return fmt::format("candela-rescue-{}{}", std::filesystem::path(output).stem().string(),
                     extension);
}

std::string absolute(const std::string& path) {
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::absolute(path, ec);
  return ec ? path : p.string();
}

}  // namespace

WriteOptions image_write_options(const RenderResult& result, double exposure) {
  WriteOptions wo;
  wo.exposure = exposure;
  wo.srgb = !result.display_referred;
  return wo;
}

int write_render_outputs(const RenderOptions& o, const Scene& scene, const std::string& output,
                         RenderResult& result) {
  std::vector<std::string> failures = std::move(result.output_failures);
  auto report_failures = [&failures] {
    for (const std::string& f : failures) std::fprintf(stderr, "candela: error: %s\n", f.c_str());
  };
  const uint64_t done = result.film->total_samples();
  const uint64_t pixels = static_cast<uint64_t>(scene.camera.width) * scene.camera.height;
  // Stopped before any pass was finished: there is no image (README "Use": exit 130 or 1).
  if (done == 0 && (result.interrupted || result.out_of_time)) {
    const std::string when =
        result.stopped_in_prepare
            ? fmt::format("while preparing '{}' ({:.1f} s)", result.integrator, result.prepare_s)
            : fmt::format("during the first pass of '{}'", result.integrator);
    report_failures();
    if (result.interrupted) {
      log_warning("interrupted {}, before any pass was finished: nothing to write", when);
      return 130;
    }
    throw InputError(fmt::format(
        "the time budget ({} s) ended {}, before any pass was finished: nothing written; give "
        "more time or make the preparation shorter (e.g. fewer photons)",
        *scene.render.time_budget_s, when));
  }

  // The image; when it cannot be written, a rescue copy (EXR: linear, every layer) in the
  // working directory.
  const Image image = result.film->resolve();
  const WriteOptions wo = image_write_options(result, o.exposure);
  std::string written = output;
  try {
    write_image(output, image, wo,
                image_format_for_writing(output) == ImageFormat::kExr ? result.film->aov_layers()
                                                                      : std::vector<ImageLayer>{});
  } catch (const InputError& e) {
    const std::string rescue = rescue_path(output, ".exr");
    try {
      write_image(rescue, image, wo, result.film->aov_layers());
      written = rescue;
      failures.push_back(
          fmt::format("{}; the image is in '{}' instead", e.what(), absolute(rescue)));
    } catch (const InputError& e2) {
      written.clear();
      failures.push_back(fmt::format("{}; the rescue copy failed too: {}", e.what(), e2.what()));
    }
  }

  // The traversal counts of candela's own structures, and their heat map (--accel-heatmap,
  // display-referred).
  if (result.film->has_traversal()) {
    double nodes = 0.0, primitives = 0.0;
    for (int y = 0; y < result.film->height(); ++y)
      for (int x = 0; x < result.film->width(); ++x) {
        nodes += result.film->traversal_nodes(x, y);
        primitives += result.film->traversal_primitives(x, y);
      }
    const double n = static_cast<double>(pixels);
    log_info(
        "accel {}: {:.1f} nodes visited and {:.1f} primitives tested per camera sample (all "
        "its rays; per pixel in the EXR layer 'traversal')",
        scene.render.accel, nodes / n, primitives / n);
  }
  if (!o.accel_heatmap.empty() && result.film->has_traversal()) {
    const TraversalHeatmap map = traversal_heatmap(*result.film);
    WriteOptions hw;
    hw.srgb = false;
    try {
      write_image(o.accel_heatmap, map.image, hw);
      log_info(
          "wrote '{}': work per camera sample (nodes visited + primitives tested), black 0 "
          "to white {:.0f} (the 99th percentile); mean {:.1f}, max {:.0f}",
          o.accel_heatmap, map.scale, map.mean, map.max);
    } catch (const InputError& e) {
      failures.push_back(e.what());
    }
  }

  // The checkpoint: for an unfinished render, or to keep a render whose image was lost.
  const bool resumable = find_integrator(result.integrator).resumable;
  std::string checkpoint;
  if (!result.complete && !resumable) {
    log_info("no checkpoint: '{}' cannot resume; the image so far is in '{}'", result.integrator,
             written.empty() ? "(nowhere)" : written);
  } else if (!result.complete || written.empty()) {
    checkpoint = output + ".ckpt";
    try {
      write_checkpoint(checkpoint, scene, result.spp, *result.film);
    } catch (const InputError& e) {
      checkpoint = rescue_path(output, ".ckpt");
      try {
        write_checkpoint(checkpoint, scene, result.spp, *result.film);
        failures.push_back(
            fmt::format("{}; it is in '{}' instead", e.what(), absolute(checkpoint)));
      } catch (const InputError& e2) {
        failures.push_back(fmt::format("{}; the rescue copy failed too: {}", e.what(), e2.what()));
        checkpoint.clear();
      }
    }
    if (!checkpoint.empty())
      log_info("wrote checkpoint '{}'; continue with: {}", checkpoint,
               resume_command(o, output, checkpoint));
  }
  if (written.empty())
    failures.push_back(checkpoint.empty()
                           ? "the image was not written anywhere and no checkpoint could be kept: "
                             "the render is lost"
                           : fmt::format("the image was not written; the checkpoint '{}' keeps the "
                                         "render: continue with: {}",
                                         checkpoint, resume_command(o, output, checkpoint)));

  if (!failures.empty()) {
    report_failures();
    return 1;
  }
  const uint64_t total = pixels * static_cast<uint64_t>(result.spp);
  if (result.interrupted) {
    log_warning("interrupted: wrote '{}' with {} of {} samples ({:.1f}%)", output, done, total,
                100.0 * done / std::max<uint64_t>(total, 1));
    return 130;
  }
  if (o.quiet) return 0;
  const double spp = static_cast<double>(done) / static_cast<double>(pixels);
  if (!result.complete)
    log_info("wrote '{}' ({}, {:.1f} spp in the time budget, render {:.3f} s)", output,
             result.integrator, spp, result.render_s);
  else
    log_info("wrote '{}' ({}, {:g} spp, prepare {:.3f} s, render {:.3f} s)", output,
             result.integrator, spp, result.prepare_s, result.render_s);
  return 0;
}

}  // namespace candela::cli
