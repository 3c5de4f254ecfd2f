// Loads and validates a scene file in the format of DESIGN.md section 2.
// Every error is an InputError whose message names the file, the JSON pointer, what was expected
// and what was found (with a did-you-mean for unknown keys and names). The integrators' own
// settings (render.NAME objects) are kept as given, unchecked: the loader does not know which
// integrators exist; the render job checks them before prepare() (job/settings_check.h).
#pragma once

#include <string>
#include <vector>

#include "candela/scene/json_reader.h"
#include "candela/scene/scene.h"

namespace candela {

// Any scene file: candela's JSON, or pbrt-v4 (.pbrt), Mitsuba 3 (.xml) or Tungsten (.json with
// Tungsten's keys) through scene/importers/ (scene/load_scene.cpp).
Scene load_scene(const std::string& path);

// A scene document in candela's format (parsed, or made by an importer); `path` is used in
// messages and to resolve relative file names; `meshes` (may be null) holds an importer's
// in-memory meshes.
Scene load_scene_document(const scene_json::Json& document, const std::string& path,
                          const MeshTable* meshes);

// Same, from text; `path` is used in messages and to resolve relative file names.
Scene load_scene_from_string(const std::string& json_text, const std::string& path);

// The whole file as text; InputError "path: cannot open scene file: <reason>" otherwise.
std::string read_scene_text(const std::string& path);

// The keys of "render" that are not an integrator's settings object, in the order that messages
// list them: integrator, spp, time, max_depth, seed, accel.
const std::vector<std::string>& common_render_keys();
// The values of render.accel (RenderSettings::accel), the default first.
const std::vector<std::string>& accel_names();

}  // namespace candela
