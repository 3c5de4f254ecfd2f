#include <fmt/format.h>
#include <fmt/ranges.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>

#include "candela/core/error.h"
#include "candela/core/log.h"
#include "candela/core/parallel.h"
#include "candela/core/progress.h"
#include "candela/image/image_format.h"
#include "candela/image/image_io.h"
#include "candela/job/render_job.h"
#include "candela/job/render_overrides.h"
#include "candela/job/settings_check.h"
#include "candela/render/checkpoint.h"
#include "candela/scene/scene_json.h"
#include "commands.h"

namespace candela::cli {

namespace {

// The render in progress, for the SIGINT handler: it only sets an atomic flag, so the render
// stops at the next tile, or a phase before the passes at its next chunk (within a second:
// core/render_control.h), and the image so far is written. A second Ctrl-C exits at once.
RenderControl* g_active_control = nullptr;

extern "C" void on_sigint(int) {
  if (g_active_control) g_active_control->cancel = true;
  std::signal(SIGINT, SIG_DFL);
}

// Ctrl-C while the scene loads (parsing, importers, mesh and texture files, checks): nothing is
// rendered yet, so there is nothing to save; candela says so and exits at once (130, as an
// interrupted render), even inside a third-party reader that polls nothing (tinyobjloader,
// pugixml, tinygltf, assimp). Only async-signal-safe calls (write, _exit: signal-safety(7)).
extern "C" void on_sigint_while_loading(int) {
  static const char message[] = "candela: interrupted while loading the scene; nothing rendered\n";
  const ssize_t ignored = ::write(STDERR_FILENO, message, sizeof message - 1);
  (void)ignored;
  ::_exit(130);
}

}  // namespace

void add_render_command(CLI::App& app, RenderOptions& o) {
  CLI::App* cmd = app.add_subcommand("render", "render a scene to an image");
  cmd->add_option("scene", o.scene, "scene file (JSON, DESIGN.md section 2)")->required();
  cmd->add_option("-o,--output", o.output, "output image: .exr, .pfm or .png (default: SCENE.png)");
  cmd->add_option("-i,--integrator", o.integrator, "integrator (overrides render.integrator)");
  cmd->add_option("--spp", o.spp, "samples per pixel")->check(CLI::PositiveNumber);
  cmd->add_option("--time", o.time_s,
                  "time budget in seconds, preparation (photons, form factors) included")
      ->check(time_budget_validator());
  cmd->add_option("--max-depth", o.max_depth, "maximum path depth")->check(CLI::Range(-1, 1 << 20));
  cmd->add_option("--seed", o.seed, "random seed");
  cmd->add_option("--accel", o.accel,
                  "ray-query structure: embree, bvh, kdtree, grid or brute (overrides "
                  "render.accel; docs/ACCELERATION.md)");
  cmd->add_option("--accel-heatmap", o.accel_heatmap,
                  "also write a heat map of the nodes visited and primitives tested per pixel "
                  "(needs --accel bvh, kdtree, grid or brute)");
  cmd->add_option("--set", o.set, "integrator setting NAME.KEY=VALUE, e.g. local.shadows=true");
  cmd->add_option("--threads", o.threads, "worker threads (0 = all cores)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--exposure", o.exposure, "exposure in stops for PNG output");
  cmd->add_flag("-q,--quiet", o.quiet, "no progress output");
  cmd->add_option("--ray-tree", o.ray_tree, "print the ray tree of pixel X,Y (whitted)")
      ->delimiter(',')
      ->expected(2);
  cmd->add_option("--ray-tree-json", o.ray_tree_json,
                  "also write the ray tree of --ray-tree as JSON to this file");
  cmd->add_option("--paths", o.paths,
                  "render only the light paths matching this expression, written light to eye "
                  "as in the seed chapter, e.g. \"L D? S* E\" (docs/LPE.md)");
  cmd->add_option("--lpe", o.lpe,
                  "NAME=EXPR: add an EXR layer NAME with the paths matching EXPR (repeatable)");
  cmd->add_option("--radiosity-export", o.radiosity_export,
                  "radiosity: also write the patches with their radiosity as vertex colours (PLY)");
  cmd->add_flag("--gl-per-pixel", o.gl_per_pixel,
                "gl: evaluate the OpenGL equation per fragment in GLSL (gl.per_pixel=true)");
  cmd->add_option("--resolution", o.resolution,
                  "image size WIDTH,HEIGHT (overrides the camera's resolution)")
      ->delimiter(',')
      ->expected(2);
  cmd->add_option("--resume", o.resume,
                  "continue the render saved in this checkpoint (written as OUTPUT.ckpt when a "
                  "render is interrupted or runs out of time)");
}

void apply_resolution(Scene& scene, const std::vector<int>& resolution) {
  if (!resolution.empty()) apply_resolution(scene, resolution[0], resolution[1], "--resolution");
}

int run_render(const RenderOptions& o) {
  if (o.quiet) set_log_level(LogLevel::kWarning);
  // Installed explicitly, so that a render started from a script in the background (SIGINT
  // ignored there until a handler is set) stops on SIGINT too.
  std::signal(SIGINT, on_sigint_while_loading);
  Scene scene = load_scene(o.scene);
  validate_integrator_settings(scene);
  apply_render_overrides(scene, {o.integrator, o.spp, o.time_s, o.max_depth, o.seed, o.accel},
                         "--accel");
  apply_resolution(scene, o.resolution);
  for (const std::string& s : o.set) apply_setting_override(scene, s);
  if (!o.radiosity_export.empty())
    apply_setting_override(scene, "radiosity.export=" + o.radiosity_export);
  if (o.gl_per_pixel) apply_setting_override(scene, "gl.per_pixel=true");
  scene.render.paths = o.paths;
  for (const std::string& assignment : o.lpe) {
    const size_t eq = assignment.find('=');
    const std::string what = fmt::format("--lpe '{}'", assignment);
    if (eq == std::string::npos)
      throw InputError(what + ": expected NAME=EXPRESSION with NAME made of letters, digits and _");
    add_lpe_layer(scene, assignment.substr(0, eq), assignment.substr(eq + 1), what);
  }
  // Parse every expression before any work, so a syntax error costs nothing.
  check_light_path_expressions(scene);
  const IntegratorInfo& info = resolve_integrator(scene);  // fail before any work
  if (!o.ray_tree_json.empty() && o.ray_tree.empty())
    throw InputError("--ray-tree-json needs --ray-tree X,Y");
  if (!o.ray_tree.empty()) {
    if (!info.has_ray_tree)
      throw InputError(
          fmt::format("--ray-tree: integrator '{}' builds no ray tree; use -i whitted", info.name));
    if (o.ray_tree[0] < 0 || o.ray_tree[0] >= scene.camera.width || o.ray_tree[1] < 0 ||
        o.ray_tree[1] >= scene.camera.height)
      throw InputError(fmt::format("--ray-tree {},{}: outside the {}x{} image", o.ray_tree[0],
                                   o.ray_tree[1], scene.camera.width, scene.camera.height));
  }

  const std::string output =
      o.output.empty() ? std::filesystem::path(o.scene).stem().string() + ".png" : o.output;
  check_output_path(output);
  check_not_an_input("-o", output, scene, o);
  if (!o.radiosity_export.empty())
    check_not_an_input("--radiosity-export", o.radiosity_export, scene, o);
  if (!o.ray_tree_json.empty()) check_not_an_input("--ray-tree-json", o.ray_tree_json, scene, o);
  if (!o.accel_heatmap.empty()) {
    if (scene.render.accel == "embree")
      throw InputError(
          "--accel-heatmap: Embree does not count its work; choose one of candela's own "
          "structures with --accel bvh, kdtree, grid or brute (or render.accel)");
    check_output_path(o.accel_heatmap);
    check_not_an_input("--accel-heatmap", o.accel_heatmap, scene, o);
  }

  ThreadLimit thread_limit(o.threads);
  RenderControl control;
  if (!o.resume.empty() && o.spp) control.spp = *o.spp;
  control.time_budget_s = scene.render.time_budget_s;  // before the progress thread reads it
  g_active_control = &control;
  std::signal(SIGINT, on_sigint);

  RenderResult result;
  {
    const bool terminal = ::isatty(STDERR_FILENO) != 0;
    std::unique_ptr<ProgressReporter> progress;
    if (!o.quiet)
      progress = std::make_unique<ProgressReporter>(
          control,
          fmt::format("{} {}x{}", scene.render.integrator, scene.camera.width, scene.camera.height),
          terminal);
    result = render_scene(scene, control, o.resume);
    if (progress) progress->finish();
  }
  g_active_control = nullptr;
  std::signal(SIGINT, SIG_DFL);

  if (!o.ray_tree.empty() && !result.stopped_in_prepare) {
    const auto tree = result.prepared->explain_pixel(o.ray_tree[0], o.ray_tree[1]);
    const Color film_value = result.film->pixel(o.ray_tree[0], o.ray_tree[1]);
    std::printf("%s", tree->text.c_str());
    std::printf("%s",
                fmt::format("pixel ({}, {}) in the image = {:.6g} {:.6g} {:.6g} (mean of {} "
                            "samples)\n",
                            o.ray_tree[0], o.ray_tree[1], film_value.r, film_value.g, film_value.b,
                            result.film->sample_count(o.ray_tree[0], o.ray_tree[1]))
                    .c_str());
    if (!o.ray_tree_json.empty()) {
      std::FILE* f = std::fopen(o.ray_tree_json.c_str(), "w");
      if (!f || std::fputs(tree->json.c_str(), f) < 0 || std::fclose(f) != 0)
        result.output_failures.push_back(
            fmt::format("cannot write '{}': {}", o.ray_tree_json, std::strerror(errno)));
    }
  }
  return write_render_outputs(o, scene, output, result);
}

}  // namespace candela::cli
