// Not built yet: replaced by the importer's implementation (issue 14).
#include "candela/scene/importers/mitsuba_importer.h"

#include "candela/core/error.h"

namespace candela {

ImportedScene import_mitsuba(const std::string& path) {
  throw InputError(path + ": this scene format is not supported yet");
}

}  // namespace candela
