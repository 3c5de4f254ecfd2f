// PLY meshes (Turk, "The PLY Polygon File Format", 1994), read with assimp 5 (Debian's
// libassimp-dev) without post-processing: vertices and faces come back in the file's order,
// positions, normals and uvs exactly as stored (float properties bit for bit; double properties
// rounded to float, assimp's ai_real).
//
// Read: x y z; nx ny nz (all three, else no normals); the uv pair of assimp's PLY loader
// (u v, s t, texture_u texture_v or texture_s texture_t). Other vertex properties (colours,
// confidence, ...) and other elements are ignored. Faces: `vertex_indices` (or `vertex_index`)
// lists; one with more than 3 vertices becomes a fan from its first vertex when every fan
// triangle faces the polygon's side (convex polygons), else is ear-clipped in its best-fit plane
// (scene/triangulate.h); faces with fewer than 3 vertices, or that cannot be triangulated, are
// left out and counted.
//
// assimp 5.2 does not notice a truncated file (it reads past the end of a binary body and
// repeats the last ascii value), so the header and the size of the body are checked here first.
#pragma once

#include <string>

#include "candela/scene/scene.h"

namespace candela {

// Wall-clock seconds of each step of read_ply (bench/ply_load_bench.cpp reports them).
struct PlyTimes {
  double read_file = 0.0;   // the file into memory
  double check_body = 0.0;  // header and body size (candela)
  double assimp = 0.0;      // assimp's ReadFileFromMemory: the library's own time
  double convert = 0.0;     // aiMesh -> TriangleMeshShape, index checks, triangulation (candela)
};

struct PlyMesh {
  TriangleMeshShape mesh;  // material 0; normals and uvs per vertex when the file has them
  int dropped_faces = 0;   // faces with fewer than 3 vertices, or not triangulable
  int polygon_faces = 0;   // faces with more than 3 vertices (triangulated)
  PlyTimes times;
};

// Throws InputError("<path>: <what>") when the file cannot be read, is not a PLY file, is
// truncated or malformed, has no faces, or a face names a vertex that does not exist.
PlyMesh read_ply(const std::string& path);

}  // namespace candela
