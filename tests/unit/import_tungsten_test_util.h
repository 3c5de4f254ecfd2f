// Helpers for the Tungsten importer tests: write a Tungsten file into a temporary folder and
// import or load it; capture the InputError of a bad one.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "candela/core/error.h"
#include "candela/scene/importers/tungsten_importer.h"
#include "candela/scene/load_scene.h"
#include "candela/scene/scene_json.h"

namespace candela::test {

inline std::filesystem::path tungsten_temp_dir() {
  const auto dir =
      std::filesystem::temp_directory_path() / ("candela_tungsten_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

// Writes `text` as `name` in the temporary folder; returns its path.
inline std::string write_tungsten_file(const std::string& name, const std::string& text) {
  const std::string path = (tungsten_temp_dir() / name).string();
  std::ofstream(path) << text;
  return path;
}

inline ImportedScene import_tungsten_text(const std::string& text,
                                          const std::string& name = "scene.json") {
  return import_scene(write_tungsten_file(name, text));
}

// The one-line message of importing and loading `text`; a test failure if it loads.
inline std::string tungsten_error(const std::string& text, const std::string& name = "bad.json") {
  const std::string path = write_tungsten_file(name, text);
  try {
    (void)load_scene(path);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "loaded without error: " << text;
  return "";
}

// A minimal Tungsten scene around the given primitives and bsdfs (JSON array texts).
inline std::string tungsten_scene(const std::string& primitives, const std::string& bsdfs = "[]",
                                  const std::string& camera_extra = "") {
  return R"({"bsdfs": )" + bsdfs + R"(, "primitives": )" + primitives +
         R"(, "camera": {"type": "pinhole", "fov": 60, "resolution": [16, 16], )" +
         R"("transform": {"position": [0, 0, 5], "look_at": [0, 0, 0], "up": [0, 1, 0]})" +
         camera_extra + R"(}, "integrator": {"type": "path_tracer", "max_bounces": 8},
            "renderer": {"spp": 4}})";
}

}  // namespace candela::test
