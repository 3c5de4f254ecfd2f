// .wo3 meshes (Tungsten src/core/io/MeshIO.cpp, loadWo3 / saveWo3).
#include "candela/scene/importers/tungsten/wo3_reader.h"

#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include "candela/core/error.h"

namespace candela::tungsten {

static_assert(std::endian::native == std::endian::little,
              ".wo3 files are little-endian; this reader assumes a little-endian host");

namespace {

constexpr uint64_t kVertexBytes = 8 * sizeof(float);
constexpr uint64_t kTriangleBytes = 4 * sizeof(uint32_t);

template <class T>
T take(const std::vector<char>& data, size_t& at) {
  T v;
  std::memcpy(&v, data.data() + at, sizeof(T));
  at += sizeof(T);
  return v;
}

}  // namespace

Wo3Mesh read_wo3(const std::string& file, const std::string& where) {
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw InputError(fmt::format("{}: mesh file '{}' not found or not readable", where, file));
  const std::vector<char> data((std::istreambuf_iterator<char>(in)),
                               std::istreambuf_iterator<char>());
  const auto corrupt = [&](const std::string& what) {
    return InputError(fmt::format("{}: '{}' is not a valid .wo3 mesh: {} ({} bytes)", where, file,
                                  what, data.size()));
  };
  size_t at = 0;
  if (data.size() < 8) throw corrupt("no vertex count");
  const uint64_t nv = take<uint64_t>(data, at);
  if (nv > (data.size() - at) / kVertexBytes) throw corrupt(fmt::format("{} vertices", nv));
  Wo3Mesh mesh;
  mesh.positions.resize(nv);
  mesh.normals.resize(nv);
  mesh.uvs.resize(nv);
  for (uint64_t i = 0; i < nv; ++i) {
    float f[8];
    std::memcpy(f, data.data() + at, sizeof(f));
    at += sizeof(f);
    mesh.positions[i] = Vec3(f[0], f[1], f[2]);
    mesh.normals[i] = Vec3(f[3], f[4], f[5]);
    mesh.uvs[i] = Vec2(f[6], f[7]);
  }
  if (data.size() - at < 8) throw corrupt("no triangle count");
  const uint64_t nt = take<uint64_t>(data, at);
  if (nt != (data.size() - at) / kTriangleBytes || (data.size() - at) % kTriangleBytes != 0)
    throw corrupt(fmt::format("{} vertices and {} triangles do not match the size", nv, nt));
  mesh.triangles.resize(nt);
  mesh.materials.resize(nt);
  for (uint64_t i = 0; i < nt; ++i) {
    uint32_t v[3];
    for (uint32_t& k : v) {
      k = take<uint32_t>(data, at);
      if (k >= nv) throw corrupt(fmt::format("triangle {} has vertex index {} >= {}", i, k, nv));
    }
    mesh.triangles[i] = glm::ivec3(v[0], v[1], v[2]);
    mesh.materials[i] = take<int32_t>(data, at);
  }
  return mesh;
}

void write_wo3(const std::string& file, const Wo3Mesh& mesh) {
  std::ofstream out(file, std::ios::binary);
  const auto put = [&](const auto& v) { out.write(reinterpret_cast<const char*>(&v), sizeof(v)); };
  put(static_cast<uint64_t>(mesh.positions.size()));
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    const Vec3 n = i < mesh.normals.size() ? mesh.normals[i] : Vec3(0.0);
    const Vec2 uv = i < mesh.uvs.size() ? mesh.uvs[i] : Vec2(0.0);
    const float f[8] = {float(mesh.positions[i].x),
                        float(mesh.positions[i].y),
                        float(mesh.positions[i].z),
                        float(n.x),
                        float(n.y),
                        float(n.z),
                        float(uv.x),
                        float(uv.y)};
    put(f);
  }
  put(static_cast<uint64_t>(mesh.triangles.size()));
  for (size_t i = 0; i < mesh.triangles.size(); ++i) {
    const uint32_t v[3] = {uint32_t(mesh.triangles[i].x), uint32_t(mesh.triangles[i].y),
                           uint32_t(mesh.triangles[i].z)};
    put(v);
    put(static_cast<int32_t>(i < mesh.materials.size() ? mesh.materials[i] : 0));
  }
}

}  // namespace candela::tungsten
