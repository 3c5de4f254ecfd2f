// Binary little-endian float PLY (ply_writer.h).
#include "candela/scene/importers/ply_writer.h"

#include <fmt/format.h>

#include <bit>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>

#include "candela/core/error.h"

namespace candela {

namespace {

// PLY's binary_little_endian stores IEEE-754 floats and two's-complement ints byte by byte,
// least significant first (Turk 1994); written explicitly so that the file does not depend on
// the host's byte order.
void put_u32(std::string& out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xffu));
}
void put_float(std::string& out, double v) {
  put_u32(out, std::bit_cast<uint32_t>(static_cast<float>(v)));
}

}  // namespace

std::string encode_ply(const TriangleMeshShape& mesh) {
  const bool normals = !mesh.normals.empty();
  const bool uvs = !mesh.uvs.empty();
  std::string out = fmt::format(
      "ply\nformat binary_little_endian 1.0\ncomment written by candela\n"
      "element vertex {}\nproperty float x\nproperty float y\nproperty float z\n",
      mesh.positions.size());
  if (normals) out += "property float nx\nproperty float ny\nproperty float nz\n";
  if (uvs) out += "property float u\nproperty float v\n";
  out += fmt::format("element face {}\nproperty list uchar int vertex_indices\nend_header\n",
                     mesh.triangles.size());
  const std::size_t floats = 3 + (normals ? 3 : 0) + (uvs ? 2 : 0);
  out.reserve(out.size() + mesh.positions.size() * floats * 4 + mesh.triangles.size() * 13);
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    for (int c = 0; c < 3; ++c) put_float(out, mesh.positions[i][c]);
    if (normals)
      for (int c = 0; c < 3; ++c) put_float(out, mesh.normals[i][c]);
    if (uvs)
      for (int c = 0; c < 2; ++c) put_float(out, mesh.uvs[i][c]);
  }
  for (const glm::ivec3& t : mesh.triangles) {
    out.push_back(3);
    for (int c = 0; c < 3; ++c) put_u32(out, static_cast<uint32_t>(t[c]));
  }
  return out;
}

void write_ply(const std::string& path, const TriangleMeshShape& mesh) {
  const std::string bytes = encode_ply(mesh);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out)
    throw InputError(fmt::format("{}: cannot write PLY file: {}", path, std::strerror(errno)));
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) throw InputError(fmt::format("{}: cannot write PLY file", path));
}

}  // namespace candela
