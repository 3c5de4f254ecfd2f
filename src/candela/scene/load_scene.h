// Any scene file -> ImportedScene or Scene (DESIGN.md section 6). The format is told by the
// file: `.pbrt` is pbrt-v4, `.xml` Mitsuba 3, and a `.json` whose top level has Tungsten's keys
// ("primitives", "bsdfs") is Tungsten; every other file is candela's own JSON format.
#pragma once

#include <string>

#include "candela/scene/importers/imported_scene.h"

namespace candela {

enum class SceneFormat { kCandela, kPbrt, kMitsuba, kTungsten };

// Reads at most the start of the file for a .json (to tell Tungsten's layout from candela's).
SceneFormat detect_scene_format(const std::string& path);
const char* scene_format_name(SceneFormat format);

// The scene as a document in candela's format (for a candela file: the file itself, with its
// relative "file" paths made absolute), its in-memory meshes and the importer's notes.
ImportedScene import_scene(const std::string& path);

}  // namespace candela
