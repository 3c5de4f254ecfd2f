// Helpers of the pbrt-v4 importer tests: writing small .pbrt files, importing them, and loading
// the imported document into a Scene.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "candela/core/error.h"
#include "candela/scene/importers/pbrt_importer.h"
#include "candela/scene/scene_json.h"

namespace candela::test {

inline std::string pbrt_data(const std::string& name) {
  return std::string(CANDELA_SOURCE_DIR) + "/tests/data/import/pbrt/" + name;
}

// Writes `text` to a fresh file in the test's temporary folder and returns its path.
inline std::string write_pbrt(const std::string& name, const std::string& text) {
  const std::filesystem::path dir = std::filesystem::path(testing::TempDir()) / "candela_pbrt";
  std::filesystem::create_directories(dir);
  const std::filesystem::path p = dir / name;
  std::ofstream(p) << text;
  return p.string();
}

// The import as load_scene() makes it: the document with its in-memory meshes.
inline Scene load_imported(const ImportedScene& imported, const std::string& path) {
  return load_scene_document(imported.document, path, &imported.meshes);
}

inline Scene load_pbrt(const std::string& path) {
  return load_imported(import_pbrt(path), path);
}

// The message of the InputError that importing `path` throws ("" if none).
inline std::string import_error(const std::string& path) {
  try {
    import_pbrt(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace candela::test
