// State shared by the parts of the Tungsten importer (tungsten_importer.cpp): the document being
// built, the file for messages, the named BSDFs, and the "world" rotation that is applied to
// every position and direction (identity unless an environment map needs it, see
// tungsten_primitives.cpp).
//
// Messages follow DESIGN.md section 2: "file: /primitives/3/type: what was expected, found what".
// Reading goes through scene_json::Node, which already produces them.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "candela/core/math.h"
#include "candela/scene/importers/imported_scene.h"
#include "candela/scene/json_reader.h"

namespace candela::tungsten {

using scene_json::Json;
using scene_json::Node;

struct Context {
  Context(ImportedScene& scene, scene_json::FileContext file_context)
      : out(scene), file(std::move(file_context)) {}

  ImportedScene& out;
  scene_json::FileContext file;
  Mat4 world{1.0};  // applied after every Tungsten transform (identity in most scenes)
  // Top-level "bsdfs" by name (the first of equal names wins, as in Tungsten's findObject).
  std::map<std::string, Node> named_bsdfs;
  std::vector<std::string> bsdf_names;  // in file order, for "did you mean"
  // Candela materials already written, by the key material_for() builds.
  std::map<std::string, std::string> materials_made;
  std::set<std::string> material_names;

  // Records "file: pointer: message" as an import note (logged as a warning).
  void note(const std::string& pointer, const std::string& message) {
    add_import_note(out, scene_json::located(file, pointer, message));
  }
  // Notes every key of `node` (an object) that is not in `known`: Tungsten ignores unknown keys,
  // so they are not errors, but they are reported as the construct that was not mapped.
  void note_unknown_keys(const Node& node, const std::vector<std::string>& known) {
    for (const std::string& key : node.keys()) {
      bool found = false;
      for (const std::string& k : known) found = found || k == key;
      if (!found)
        note(scene_json::child_pointer(node.pointer(), key),
             "key not read by the Tungsten importer; ignored");
    }
  }
};

// A Tungsten colour: a number (grey) or [r, g, b] (JsonPtr::get(Vec3f) broadcasts a number).
Vec3 read_vec3_or_number(const Node& node);
// Each component must be >= 0 (albedo, emission).
Color read_colour(const Node& node);

// JSON array helpers for the candela document.
inline Json json_vec3(const Vec3& v) {
  return Json::array({v.x, v.y, v.z});
}
inline Json json_vec2(const Vec2& v) {
  return Json::array({v.x, v.y});
}
// 4 x 4 row-major rows of a glm (column-major) matrix: the "matrix" form of a candela transform.
Json json_matrix_rows(const Mat4& m);

}  // namespace candela::tungsten
