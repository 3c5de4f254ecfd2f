// The subcommands of the candela CLI.
#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

#include "candela/gl/viewer/viewer.h"
#include "candela/image/image_io.h"
#include "candela/job/render_job.h"
#include "candela/scene/scene.h"

namespace candela::cli {

struct RenderOptions {
  std::string program = "candela";  // argv[0], for the resume hint
  std::string scene;
  std::string output;
  std::optional<std::string> integrator;
  std::optional<int> spp;
  std::optional<double> time_s;
  std::string resume;
  std::string radiosity_export;
  bool gl_per_pixel = false;
  std::string paths;
  std::vector<std::string> lpe;  // NAME=EXPR
  std::optional<int> max_depth;
  std::optional<unsigned long long> seed;
  std::optional<std::string> accel;  // --accel: overrides render.accel
  std::string accel_heatmap;         // --accel-heatmap: the traversal heat map image
  std::vector<std::string> set;
  int threads = 0;
  double exposure = 0.0;
  bool quiet = false;
  std::vector<int> ray_tree;  // X, Y
  std::string ray_tree_json;
  std::vector<int> resolution;  // WIDTH, HEIGHT (overrides the camera's)
};

// --resolution W,H: sets the camera's image size (each 1 to 65536), else an InputError.
void apply_resolution(Scene& scene, const std::vector<int>& resolution);

// --time: a positive finite number of seconds (NaN, inf, 0 and negatives are refused).
CLI::Validator time_budget_validator();

// `candela render` after the render: writing the image (or a rescue copy), the checkpoint and
// the resume hint (render_output.cpp).
std::string resume_command(const RenderOptions& options, const std::string& output,
                           const std::string& checkpoint);
std::string shell_quote(const std::string& arg);
// Throws InputError if `output` (given by `flag`) is the same file as the scene, the checkpoint
// to resume or a file the scene reads (std::filesystem::equivalent: links and ./ included).
void check_not_an_input(const std::string& flag, const std::string& output, const Scene& scene,
                        const RenderOptions& o);
// How `candela render -o x.png` encodes a render: 2^exposure, and the sRGB curve unless the
// integrator's values are display-referred (the OpenGL model's). compare's sheet uses it too, so
// that its tiles are the PNGs render writes.
WriteOptions image_write_options(const RenderResult& result, double exposure);
// Writes the image (else a rescue copy ./candela-rescue-STEM.exr), the checkpoint of an
// unfinished render (else ./candela-rescue-STEM.ckpt) with the command that continues it, and
// reports the failures; returns the exit status (0, 1 on any failure, 130 interrupted).
int write_render_outputs(const RenderOptions& o, const Scene& scene, const std::string& output,
                         RenderResult& result);

void add_render_command(CLI::App& app, RenderOptions& options);
int run_render(const RenderOptions& options);

struct CompareOptions {
  std::string scene;
  std::vector<std::string> integrators;
  std::optional<int> spp;
  std::optional<double> time_s;
  std::vector<std::string> set;
  int threads = 0;
  std::string output_dir;
  std::vector<std::string> lpe;  // --lpe EXPR (repeatable): one report per expression
  std::string against;           // a second scene: each integrator compared across the two
  std::string reference;         // a reference image: each integrator compared with it
  std::vector<int> resolution;   // WIDTH, HEIGHT (overrides the camera's)
  int replicates = 1;            // --reference: renders per integrator (seeds seed + 1 ... + R)
};
// --reference: each integrator's render against the image (compare_reference.cpp).
int compare_with_reference(const CompareOptions& options);
// `base` rendered by integrator `name` (an unknown name is an error before any work).
Scene with_integrator(const Scene& base, const std::string& name);
// The scene of `compare`, with --spp, --time, --set and --resolution applied.
Scene load_for_compare(const std::string& path, const CompareOptions& options);
void add_compare_command(CLI::App& app, CompareOptions& options);
// -i values split at commas; an empty name (",,," or "path,") is an InputError.
std::vector<std::string> integrator_list(const std::vector<std::string>& given);
// Exit status 0 if every pair agrees, 2 if some pair differs.
int run_compare(const CompareOptions& options);

struct ViewOptions {
  ViewerOptions viewer;
  bool per_pixel = false;
  std::vector<int> size;  // WIDTH, HEIGHT
};
void add_view_command(CLI::App& app, ViewOptions& options);
int run_view(ViewOptions& options);

struct InfoOptions {
  std::string scene;
};
void add_info_command(CLI::App& app, InfoOptions& options);
int run_info(const InfoOptions& options);

struct ConvertOptions {
  std::string input;
  std::string output;
};
void add_convert_command(CLI::App& app, ConvertOptions& options);
int run_convert(const ConvertOptions& options);

}  // namespace candela::cli
