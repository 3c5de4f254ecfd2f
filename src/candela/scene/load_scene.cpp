// The one entry point for scene files of every format (DESIGN.md section 6).
#include "candela/scene/load_scene.h"

#include <filesystem>

#include "candela/scene/importers/mitsuba_importer.h"
#include "candela/scene/importers/pbrt_importer.h"
#include "candela/scene/importers/tungsten_importer.h"
#include "candela/scene/scene_json.h"

namespace candela {

namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// Every "file" string of a candela document made absolute against `folder`, so that the document
// can be written anywhere (candela convert).
void absolute_file_paths(scene_json::Json& value, const std::filesystem::path& folder) {
  if (value.is_object()) {
    for (auto it = value.begin(); it != value.end(); ++it) {
      if (it.key() == "file" && it.value().is_string()) {
        const std::filesystem::path p(it.value().get<std::string>());
        if (!p.is_absolute()) it.value() = (folder / p).lexically_normal().string();
      } else {
        absolute_file_paths(it.value(), folder);
      }
    }
  } else if (value.is_array()) {
    for (auto& element : value) absolute_file_paths(element, folder);
  }
}

}  // namespace

const char* scene_format_name(SceneFormat format) {
  switch (format) {
    case SceneFormat::kCandela: return "candela";
    case SceneFormat::kPbrt: return "pbrt-v4";
    case SceneFormat::kMitsuba: return "mitsuba3";
    case SceneFormat::kTungsten: return "tungsten";
  }
  return "candela";
}

SceneFormat detect_scene_format(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".pbrt") return SceneFormat::kPbrt;
  if (ext == ".xml") return SceneFormat::kMitsuba;
  const scene_json::Json document = scene_json::parse_json(read_scene_text(path), path);
  return is_tungsten_document(document) ? SceneFormat::kTungsten : SceneFormat::kCandela;
}

ImportedScene import_scene(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".pbrt") return import_pbrt(path);
  if (ext == ".xml") return import_mitsuba(path);
  scene_json::Json document = scene_json::parse_json(read_scene_text(path), path);
  if (is_tungsten_document(document)) return import_tungsten(document, path);
  ImportedScene imported;
  imported.format = scene_format_name(SceneFormat::kCandela);
  absolute_file_paths(document,
                      std::filesystem::absolute(std::filesystem::path(path)).parent_path());
  imported.document = std::move(document);
  return imported;
}

Scene load_scene(const std::string& path) {
  const std::string ext = lower_extension(path);
  ImportedScene imported;
  if (ext == ".pbrt") {
    imported = import_pbrt(path);
  } else if (ext == ".xml") {
    imported = import_mitsuba(path);
  } else {
    const scene_json::Json document = scene_json::parse_json(read_scene_text(path), path);
    if (!is_tungsten_document(document)) return load_scene_document(document, path, nullptr);
    imported = import_tungsten(document, path);
  }
  Scene scene = load_scene_document(imported.document, path, &imported.meshes);
  scene.format = imported.format;
  scene.import_notes = imported.notes;
  return scene;
}

}  // namespace candela
