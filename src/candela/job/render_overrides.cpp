#include "candela/job/render_overrides.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "candela/core/error.h"
#include "candela/lpe/lpe.h"
#include "candela/scene/scene_json.h"

namespace candela {

void apply_render_overrides(Scene& scene, const RenderOverrides& o, const std::string& accel_what) {
  if (o.integrator) {
    scene.render.integrator = *o.integrator;
    scene.render.integrator_pointer.clear();
  }
  if (o.spp) scene.render.spp = *o.spp;
  if (o.time_s) {
    scene.render.time_budget_s = *o.time_s;
    if (!o.spp) scene.render.spp.reset();  // a time alone: as many passes as the time allows
  }
  if (o.max_depth) scene.render.max_depth = *o.max_depth;
  if (o.seed) scene.render.seed = *o.seed;
  if (o.accel) {
    const std::vector<std::string>& names = accel_names();
    if (std::find(names.begin(), names.end(), *o.accel) == names.end())
      throw InputError(fmt::format("{} {}: unknown acceleration structure; valid choices: {}",
                                   accel_what, o.accel->substr(0, 100), fmt::join(names, ", ")));
    scene.render.accel = *o.accel;
  }
}

void apply_resolution(Scene& scene, long long width, long long height, const std::string& what) {
  for (const long long v : {width, height})
    if (v < 1 || v > 65536)
      throw InputError(fmt::format(
          "{} {},{}: expected WIDTH,HEIGHT, each an integer from 1 to 65536", what, width, height));
  scene.camera.width = static_cast<int>(width);
  scene.camera.height = static_cast<int>(height);
}

void add_lpe_layer(Scene& scene, const std::string& name, const std::string& expression,
                   const std::string& what) {
  const bool valid_name =
      !name.empty() &&
      name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_") ==
          std::string::npos;
  if (!valid_name)
    throw InputError(
        fmt::format("{}: expected NAME=EXPRESSION with NAME made of letters, digits and _", what));
  for (const char* reserved : {"albedo", "normal", "depth", "samples", "variance"})
    if (name == reserved)
      throw InputError(
          fmt::format("{}: the layer name '{}' is taken by an AOV; choose another", what, name));
  for (const auto& [other, e] : scene.render.lpe_layers)
    if (other == name) throw InputError(fmt::format("{}: layer '{}' is given twice", what, name));
  scene.render.lpe_layers.emplace_back(name, expression);
}

void check_light_path_expressions(const Scene& scene) {
  if (!scene.render.paths.empty()) lpe::Expression::parse(scene.render.paths);
  for (const auto& [name, expression] : scene.render.lpe_layers) lpe::Expression::parse(expression);
}

}  // namespace candela
