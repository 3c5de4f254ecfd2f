// Changes that a caller makes to a loaded Scene before rendering it: the CLI's options
// (`--resolution`, `--lpe`, `--paths`) and the Python module's arguments (docs/PYTHON.md). Each
// check throws InputError whose message starts with `what`, the option or argument as the caller
// names it, so both say the same thing in their own words.
#pragma once

#include <optional>
#include <string>

#include "candela/scene/scene.h"

namespace candela {

// The render settings a caller overrides (the CLI's -i, --spp, --time, --max-depth, --seed,
// --accel; the Python module's arguments of the same names).
struct RenderOverrides {
  std::optional<std::string> integrator;
  std::optional<int> spp;
  std::optional<double> time_s;  // a time budget alone renders as many passes as time allows
  std::optional<int> max_depth;
  std::optional<uint64_t> seed;
  std::optional<std::string> accel;
};

// Applies `o` to scene.render. Throws InputError for an unknown acceleration structure (naming
// `accel_what`, e.g. "--accel", and the valid choices). The integrator's name is checked later,
// by resolve_integrator (job/render_job.h).
void apply_render_overrides(Scene& scene, const RenderOverrides& o, const std::string& accel_what);

// Sets the camera's image size; each of width and height must be an integer from 1 to 65536.
void apply_resolution(Scene& scene, long long width, long long height, const std::string& what);

// Adds the EXR layer `name` holding the paths that match `expression` (docs/LPE.md). The name
// is letters, digits and _, not an AOV's name (albedo, normal, depth, samples, variance) and not
// given twice; the expression must parse.
void add_lpe_layer(Scene& scene, const std::string& name, const std::string& expression,
                   const std::string& what);

// Parses render.paths and every layer's expression, so that a syntax error costs no work.
void check_light_path_expressions(const Scene& scene);

}  // namespace candela
