// pbrt-v4 scene files -> candela's format (DESIGN.md section 6; docs/IMPORT.md lists what is
// supported, mapped approximately or refused). The work is in importers/pbrt/: tokenizer.cpp
// (tokens), params.cpp (parameter lists), directives.cpp (the directive loop and the graphics
// state), camera.cpp, shapes.cpp, lights.cpp, materials.cpp, textures.cpp and spectra.cpp.
#include "candela/scene/importers/pbrt_importer.h"

#include <filesystem>

#include "candela/scene/importers/pbrt/context.h"

namespace candela {

ImportedScene import_pbrt(const std::string& path) {
  ImportedScene scene;
  scene.format = "pbrt-v4";
  scene.document = scene_json::Json::object();
  pbrt::Context ctx;
  ctx.out = &scene;
  const std::filesystem::path abs = std::filesystem::absolute(path).lexically_normal();
  ctx.main_file = path;
  ctx.main_dir = abs.parent_path().string();
  ctx.tokens.push(std::make_unique<pbrt::Tokenizer>(path, path + ": "));
  pbrt::parse_file(ctx);
  // candela's loader wants "materials" before the shapes that name them; keep a stable order.
  scene_json::Json ordered = scene_json::Json::object();
  for (const char* key : {"camera", "render", "materials", "lights", "objects", "shapes"})
    if (scene.document.contains(key)) ordered[key] = scene.document[key];
  scene.document = std::move(ordered);
  return scene;
}

}  // namespace candela
