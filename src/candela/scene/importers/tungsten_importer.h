// Tungsten JSON scene files (Benedikt Bitterli's native layout) -> candela's format.
// docs/IMPORT.md lists what is supported, mapped approximately (with a note) or refused.
// Errors: InputError "file: <JSON pointer>: <what>".
#pragma once

#include <string>

#include "candela/scene/importers/imported_scene.h"

namespace candela {

// `document` is the parsed file (load_scene.cpp reads it once to detect the format).
ImportedScene import_tungsten(const scene_json::Json& document, const std::string& path);

// True if a parsed .json has Tungsten's top-level keys rather than candela's.
bool is_tungsten_document(const scene_json::Json& document);

}  // namespace candela
