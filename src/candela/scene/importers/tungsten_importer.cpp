// Tungsten JSON scenes (Benedikt Bitterli's renderer, https://github.com/tunabrain/tungsten, and
// the layout of his rendering resources) -> a candela document (DESIGN.md sections 2 and 6).
//
// The top level (src/core/io/Scene.cpp, Scene::fromJson): "media", "bsdfs" (named, referred to
// by name from primitives, or given inline), "primitives", "camera", "integrator", "renderer".
// The parts live in importers/tungsten/: transforms, BSDFs and textures, primitives, .wo3
// meshes, camera and settings. docs/IMPORT.md lists what is supported, mapped
// approximately (each such construct is an import note) or refused (an InputError
// "file: /json/pointer: ...").
#include "candela/scene/importers/tungsten_importer.h"

#include <filesystem>

#include "candela/scene/importers/tungsten/tungsten_bsdfs.h"
#include "candela/scene/importers/tungsten/tungsten_camera.h"
#include "candela/scene/importers/tungsten/tungsten_context.h"
#include "candela/scene/importers/tungsten/tungsten_primitives.h"

namespace candela {

bool is_tungsten_document(const scene_json::Json& document) {
  return document.is_object() && document.contains("primitives") && !document.contains("shapes");
}

ImportedScene import_tungsten(const scene_json::Json& document, const std::string& path) {
  using namespace tungsten;
  ImportedScene imported;
  imported.format = "tungsten";
  scene_json::FileContext file;
  file.file = path;
  file.folder = std::filesystem::absolute(std::filesystem::path(path)).parent_path();
  Context context(imported, file);
  const Node root(document, "", context.file);
  root.expect_object();
  context.note_unknown_keys(root,
                            {"media", "bsdfs", "primitives", "camera", "integrator", "renderer"});
  Json& out = imported.document;
  out = Json::object();
  out["camera"] = Json::object();
  out["render"] = Json::object();
  out["materials"] = Json::object();
  out["lights"] = Json::array();
  out["shapes"] = Json::array();

  if (const auto media = root.optional("media"))
    if (media->expect_array("an array of media") > 0)
      context.note(media->pointer(), "participating media are not supported yet; the " +
                                         std::to_string(media->json().size()) +
                                         " media are ignored");
  if (const auto bsdfs = root.optional("bsdfs")) {
    const size_t n = bsdfs->expect_array("an array of bsdfs");
    for (size_t i = 0; i < n; ++i) {
      const Node b = bsdfs->at(i);
      b.expect_object();
      const std::string name = b.has("name") ? b.child("name").string() : "";
      if (name.empty()) continue;  // unreachable by name (Tungsten's findObject)
      context.bsdf_names.push_back(name);
      context.named_bsdfs.emplace(name, b);  // the first of equal names wins
    }
  }
  const Node primitives = root.required("primitives");
  const size_t n = primitives.expect_array("an array of primitives");
  context.world = world_rotation_for_environment(primitives, context);
  for (size_t i = 0; i < n; ++i) convert_primitive(primitives.at(i), context);

  out["camera"] = convert_camera(root.optional("camera"), context);
  out["render"] =
      convert_render_settings(root.optional("integrator"), root.optional("renderer"), context);
  if (out["lights"].empty()) out.erase("lights");
  return imported;
}

}  // namespace candela
