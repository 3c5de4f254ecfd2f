// The mesh-file targets (OBJ/MTL, PLY, glTF): the input becomes a file that a candela scene
// names as a shape {"type": TYPE, "file": ...}; the scene is loaded and rendered 8x8.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "candela/scene/scene_json.h"
#include "fuzz_common.h"

namespace candela::fuzz {

inline int fuzz_mesh_file(const std::string& type, const std::string& path) {
  return guarded([&] {
    const std::string shape = R"({"type": ")" + type + R"(", "file": ")" + path + R"("})";
    Scene scene = load_scene_from_string(small_scene(shape), temp_dir() + "/scene.json");
    render_tiny(scene);
  });
}

}  // namespace candela::fuzz
