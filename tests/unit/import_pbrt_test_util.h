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

// Until the loader reads `ply` shapes (another part of issue 14), the in-memory meshes of the
// import are written inline as `mesh` shapes — the same Scene: the loader turns both into the
// same TriangleMeshShape with the same transform. Shapes inside "objects" too.
inline void inline_meshes(scene_json::Json& shapes, const MeshTable& meshes) {
  for (auto& s : shapes) {
    if (s.value("type", "") != "ply") continue;
    const auto it = meshes.find(s["file"].get<std::string>());
    if (it == meshes.end()) continue;
    const TriangleMeshShape& m = it->second;
    scene_json::Json mesh = {{"type", "mesh"}};
    for (const Vec3& p : m.positions) mesh["positions"].push_back({p.x, p.y, p.z});
    for (const glm::ivec3& t : m.triangles) mesh["indices"].push_back({t.x, t.y, t.z});
    for (const Vec3& n : m.normals) mesh["normals"].push_back({n.x, n.y, n.z});
    for (const Vec2& uv : m.uvs) mesh["uvs"].push_back({uv.x, uv.y});
    mesh["material"] = s["material"];
    if (s.contains("transform")) mesh["transform"] = s["transform"];
    s = mesh;
  }
}

inline Scene load_imported(ImportedScene imported, const std::string& path) {
  if (imported.document.contains("shapes"))
    inline_meshes(imported.document["shapes"], imported.meshes);
  if (imported.document.contains("objects"))
    for (auto& [name, shapes] : imported.document["objects"].items())
      inline_meshes(shapes, imported.meshes);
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
