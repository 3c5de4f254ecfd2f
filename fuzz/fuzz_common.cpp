#include "fuzz_common.h"

#include <stdlib.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>

#include "candela/core/log.h"
#include "candela/core/parallel.h"
#include "candela/core/render_control.h"
#include "candela/integrators/settings_schema.h"
#include "candela/job/render_job.h"

namespace candela::fuzz {

void init() {
  set_log_level(LogLevel::kQuiet);
  // candela's own memory checks (core/memory_budget.h) below libFuzzer's -rss_limit_mb=2048 of
  // scripts/fuzz.sh: an input asking for more is refused cleanly, as on a machine with 1 GB free,
  // instead of counting as an out-of-memory crash.
  setenv("CANDELA_MEMORY_LIMIT_BYTES", "1e9", 0);
  static ThreadLimit one_thread(1);
}

const std::string& temp_dir() {
  static const std::string dir = [] {
    const std::string d = "/tmp/candela_fuzz_" + std::to_string(::getpid());
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

std::string write_temp(const std::string& name, const uint8_t* data, size_t size) {
  const std::string path = temp_dir() + "/" + name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

std::string write_temp(const std::string& name, const std::string& text) {
  return write_temp(name, reinterpret_cast<const uint8_t*>(text.data()), text.size());
}

std::string small_scene(const std::string& extra_shape, const std::string& albedo) {
  return R"({"camera": {"type": "perspective", "position": [0, 1, 5], "look_at": [0, 0, 0],
               "up": [0, 1, 0], "fov": 40, "resolution": [8, 8]},
  "render": {"integrator": "path", "spp": 1, "max_depth": 3},
  "materials": {"floor": {"type": "diffuse", "albedo": )" +
         albedo + R"(}},
  "lights": [{"type": "point", "position": [0, 4, 2], "intensity": [20, 20, 20]}],
  "shapes": [{"type": "sphere", "center": [0, -101, 0], "radius": 100, "material": "floor"})" +
         (extra_shape.empty() ? "" : ", " + extra_shape) + "]}";
}

void render_tiny(Scene& scene, const std::string& integrator, const std::string& resume) {
  scene.camera.width = 8;
  scene.camera.height = 8;
  scene.render.integrator = integrator;
  scene.render.integrator_pointer.clear();
  scene.render.spp = 1;
  scene.render.time_budget_s.reset();
  scene.render.max_depth = 3;
  // The subsurface dipole at its coarsest (one irradiance sample per shape, no single-scattering
  // term): its default 20 000 to 400 000 samples per material take seconds under ASan, and
  // libFuzzer then spends its time on mutants of scenes/jade.json. Its code still runs.
  apply_setting_override(scene, "path.dipole_spacing=1e30");
  apply_setting_override(scene, "path.dipole_single=false");
  RenderControl control;
  control.threads = 1;
  control.time_budget_s = 5.0;
  render_scene(scene, control, resume);
}

}  // namespace candela::fuzz
