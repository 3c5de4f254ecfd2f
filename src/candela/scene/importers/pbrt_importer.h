// pbrt-v4 scene files (.pbrt) -> candela's format. docs/IMPORT.md lists what is supported, mapped
// approximately (with a note) or refused. Errors: InputError "file:line: <what>".
#pragma once

#include <string>

#include "candela/scene/importers/imported_scene.h"

namespace candela {

ImportedScene import_pbrt(const std::string& path);

}  // namespace candela
