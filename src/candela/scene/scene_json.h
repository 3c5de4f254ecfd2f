// Loads and validates a scene file in the format of DESIGN.md section 2.
// Every error is an InputError whose message names the file, the JSON pointer, what was expected
// and what was found (with a did-you-mean for unknown keys and names).
#pragma once

#include <string>

#include "candela/scene/scene.h"

namespace candela {

Scene load_scene(const std::string& path);

// Same, from text; `path` is used in messages and to resolve relative file names.
Scene load_scene_from_string(const std::string& json_text, const std::string& path);

}  // namespace candela
