// What every importer produces (DESIGN.md section 6): a scene in candela's own JSON format
// (DESIGN.md sections 2 and 6, docs/SCENE_FORMAT.md) plus the meshes it names that exist only in
// memory (triangle meshes inline in a pbrt file, Tungsten .wo3 files, Mitsuba .serialized files),
// plus the list of what could not be mapped exactly.
//
// The native loader (scene_json.cpp) turns the document into a Scene, so an imported scene is
// validated by the same code as a native one, and `candela convert` writes the same document and
// meshes to disk: rendering the converted file equals rendering the original bit for bit
// (the meshes are written as binary PLY of floats, which is why in-memory meshes hold values that
// are exactly representable as floats; see round_to_float).
//
// Paths in the document ("file" keys) are absolute. A `ply` shape whose "file" is a key of
// `meshes` takes its data from there instead of from the disk.
#pragma once

#include <string>
#include <vector>

#include "candela/scene/json_reader.h"
#include "candela/scene/scene.h"

namespace candela {

struct ImportedScene {
  std::string format;               // "candela", "pbrt-v4", "mitsuba3", "tungsten"
  scene_json::Json document;        // DESIGN.md section 2 (+ section 6's ply/gltf/instances)
  MeshTable meshes;                 // absolute path -> mesh (local coordinates of its shape)
  std::vector<std::string> notes;   // "file:line: <construct>: <what changes>", each also logged
};

// Records one construct that could not be mapped exactly: logs it as a warning and keeps it in
// scene.notes for `candela convert` and `candela info`.
void add_import_note(ImportedScene& scene, const std::string& note);

// Rounds positions, normals and uvs to the nearest float (the precision of pbrt-v4, Mitsuba 3 and
// Tungsten, and of the binary PLY files `candela convert` writes).
void round_to_float(TriangleMeshShape& mesh);

}  // namespace candela
