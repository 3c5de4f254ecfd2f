// The one entry point for scene files of every format (DESIGN.md section 6).
#include "candela/scene/load_scene.h"

#include <filesystem>
#include <optional>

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

// The format of `path` (DESIGN.md section 6); for a .json, its parsed document in `document`.
SceneFormat format_of(const std::string& path, std::optional<scene_json::Json>& document) {
  const std::string ext = lower_extension(path);
  if (ext == ".pbrt") return SceneFormat::kPbrt;
  if (ext == ".xml") return SceneFormat::kMitsuba;
  document = scene_json::parse_json(read_scene_text(path), path);
  return is_tungsten_document(*document) ? SceneFormat::kTungsten : SceneFormat::kCandela;
}

// A file in another renderer's format through its importer.
ImportedScene import_foreign(SceneFormat format, const std::string& path,
                             const std::optional<scene_json::Json>& document) {
  if (format == SceneFormat::kPbrt) return import_pbrt(path);
  if (format == SceneFormat::kMitsuba) return import_mitsuba(path);
  return import_tungsten(*document, path);
}

}  // namespace

const char* scene_format_name(SceneFormat format) {
  switch (format) {
    case SceneFormat::kCandela:
      return "candela";
    case SceneFormat::kPbrt:
      return "pbrt-v4";
    case SceneFormat::kMitsuba:
      return "mitsuba3";
    case SceneFormat::kTungsten:
      return "tungsten";
  }
  return "candela";
}

SceneFormat detect_scene_format(const std::string& path) {
  std::optional<scene_json::Json> document;
  return format_of(path, document);
}

ImportedScene import_scene(const std::string& path) {
  std::optional<scene_json::Json> document;
  const SceneFormat format = format_of(path, document);
  if (format != SceneFormat::kCandela) return import_foreign(format, path, document);
  ImportedScene imported;
  imported.format = scene_format_name(SceneFormat::kCandela);
  absolute_file_paths(*document,
                      std::filesystem::absolute(std::filesystem::path(path)).parent_path());
  imported.document = std::move(*document);
  return imported;
}

Scene load_scene(const std::string& path) {
  std::optional<scene_json::Json> document;
  const SceneFormat format = format_of(path, document);
  if (format == SceneFormat::kCandela) return load_scene_document(*document, path, nullptr);
  const ImportedScene imported = import_foreign(format, path, document);
  Scene scene = load_scene_document(imported.document, path, &imported.meshes);
  scene.format = imported.format;
  scene.import_notes = imported.notes;
  return scene;
}

}  // namespace candela
