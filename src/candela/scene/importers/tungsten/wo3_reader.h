// Tungsten's binary mesh format .wo3 (src/core/io/MeshIO.cpp, loadWo3), little-endian:
//   uint64 vertex count V, then V vertices of 8 floats: position (3), normal (3), uv (2)
//   (src/core/primitives/Vertex.hpp), then uint64 triangle count T, then T triangles of
//   3 uint32 vertex indices and one int32 material index (src/core/primitives/Triangle.hpp).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "candela/core/math.h"

namespace candela::tungsten {

struct Wo3Mesh {
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;
  std::vector<Vec2> uvs;
  std::vector<glm::ivec3> triangles;
  std::vector<int32_t> materials;  // per triangle, as stored (Tungsten clamps it to its bsdfs)
};

// Throws InputError "<where>: ..." naming the file for a missing, short or corrupt file.
Wo3Mesh read_wo3(const std::string& file, const std::string& where);

// Writes the same layout (tests, and scenes written by hand).
void write_wo3(const std::string& file, const Wo3Mesh& mesh);

}  // namespace candela::tungsten
