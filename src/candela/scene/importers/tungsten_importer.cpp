// Not built yet: replaced by the importer's implementation (issue 14).
#include "candela/scene/importers/tungsten_importer.h"

#include "candela/core/error.h"

namespace candela {

bool is_tungsten_document(const scene_json::Json& document) {
  return document.is_object() && document.contains("primitives") && !document.contains("shapes");
}

ImportedScene import_tungsten(const scene_json::Json&, const std::string& path) {
  throw InputError(path + ": this scene format is not supported yet");
}

}  // namespace candela
