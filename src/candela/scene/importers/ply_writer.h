// Binary little-endian PLY of floats (Turk 1994), the mesh files `candela convert` writes beside
// a converted scene: `property float x y z`, `nx ny nz` when the mesh has normals, `u v` when it
// has uvs, and `element face` with `property list uchar int vertex_indices` (triangles).
//
// Values are written as floats: a mesh whose values are floats (round_to_float,
// scene/importers/imported_scene.h) reads back bit for bit through read_ply (ply_reader.h), so a
// converted scene renders exactly as the original. Per-face materials are not written: the
// caller writes one file per material or refuses.
#pragma once

#include <string>

#include "candela/scene/scene.h"

namespace candela {

// The file's bytes (header and body).
std::string encode_ply(const TriangleMeshShape& mesh);

// Writes encode_ply(mesh) to `path`; throws InputError("<path>: cannot write PLY file: <why>").
void write_ply(const std::string& path, const TriangleMeshShape& mesh);

}  // namespace candela
