// What the libFuzzer harnesses of fuzz/ share (docs/RELIABILITY.md): input bytes as a file in a
// per-process temporary folder (for readers that take a path), a candela scene around a mesh or
// texture file, and the 8x8, 1 spp render that every harness runs after a successful load.
// An InputError is a clean rejection; any other exception escapes and libFuzzer reports it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "candela/core/error.h"
#include "candela/scene/scene.h"

namespace candela::fuzz {

// Logging off and oneTBB limited to one thread (once, from LLVMFuzzerInitialize).
void init();

// temp_dir()/name holding the bytes; temp_dir() is /tmp/candela_fuzz_<pid>.
std::string write_temp(const std::string& name, const uint8_t* data, size_t size);
std::string write_temp(const std::string& name, const std::string& text);
const std::string& temp_dir();

// A small candela scene (camera, a point light, a floor) whose `extra_shape` (a JSON object, or
// empty) is added to "shapes"; `albedo` (a JSON value) is the floor's albedo.
std::string small_scene(const std::string& extra_shape,
                        const std::string& albedo = "[0.5,0.5,0.5]");

// Renders `scene` 8x8 at 1 spp with `integrator` (max_depth 3, one thread, the subsurface
// dipole with one irradiance sample per shape) through
// render_scene (job/render_job.h), the CLI's path; `resume` is a checkpoint to continue.
void render_tiny(Scene& scene, const std::string& integrator = "path",
                 const std::string& resume = "");

// Runs f(); returns 0. InputError is swallowed (a clean rejection); nothing else is.
template <class F>
int guarded(F&& f) {
  try {
    f();
  } catch (const InputError&) {
  }
  return 0;
}

}  // namespace candela::fuzz
