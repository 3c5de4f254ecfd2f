// Mitsuba 3 XML scene files (.xml, read with pugixml) -> candela's format. docs/IMPORT.md lists
// what is supported, mapped approximately (with a note) or refused. Errors: InputError
// "file:line: <XML path>: <what>".
#pragma once

#include <string>

#include "candela/scene/importers/imported_scene.h"

namespace candela {

ImportedScene import_mitsuba(const std::string& path);

}  // namespace candela
