// Mitsuba's .serialized triangle meshes, read as Mitsuba 3's src/shapes/serialized.cpp reads
// them: a little-endian header (uint16 0x041C, uint16 version), then a zlib stream per mesh;
// several meshes are concatenated and the file ends with a table of their offsets.
//   version 3/4: uint32 flags (0x1 normals, 0x2 uvs, 0x8 colours, 0x2000 double precision),
//     (v4) a NUL-terminated name, uint64 vertex count V, uint64 face count F, positions [3V],
//     normals [3V], uvs [2V], colours [3V], then uint32 indices [3F]. Table: uint64 offsets
//     (v4) or uint32 offsets (v3), then a uint32 count.
//   version 5: uint32 flags (layout 0x7: 0x1 normals, 0x2 tangents, 0x4 uvs; 0x1000 single
//     precision), a uint32-length name, uint64 V, F, P, N, 8V floats of vertex records (position,
//     normal, uv), 4F uint32 face records (3 indices + bsdf index).
#include <fmt/format.h>
#include <zlib.h>

#include <cstdint>
#include <cstring>
#include <fstream>

#include "candela/core/error.h"
#include "candela/scene/importers/mitsuba/mitsuba_parts.h"

namespace candela::mitsuba {

namespace {

class Inflater {
 public:
  Inflater(const std::string& data, std::size_t offset, std::string where)
      : where_(std::move(where)) {
    std::memset(&z_, 0, sizeof(z_));
    if (inflateInit(&z_) != Z_OK) fail("zlib initialisation failed");
    z_.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data() + offset));
    z_.avail_in = static_cast<uInt>(data.size() - offset);
  }
  ~Inflater() { inflateEnd(&z_); }
  Inflater(const Inflater&) = delete;
  Inflater& operator=(const Inflater&) = delete;

  [[noreturn]] void fail(const std::string& what) const { throw InputError(where_ + what); }

  void read(void* out, std::size_t size) {
    if (size == 0) return;
    z_.next_out = static_cast<Bytef*>(out);
    z_.avail_out = static_cast<uInt>(size);
    while (z_.avail_out > 0) {
      const int r = inflate(&z_, Z_NO_FLUSH);
      if (r == Z_STREAM_END && z_.avail_out > 0) fail("the compressed mesh data ends early");
      if (r != Z_OK && r != Z_STREAM_END)
        fail(fmt::format("corrupt compressed mesh data (zlib: {})", z_.msg ? z_.msg : "error"));
    }
  }
  template <class T>
  T value() {
    T v{};
    read(&v, sizeof(T));  // little-endian files on little-endian hosts (x86-64, arm64)
    return v;
  }
  std::vector<double> reals(std::size_t count, bool doubles) {
    std::vector<double> out(count);
    if (doubles) {
      read(out.data(), count * sizeof(double));
    } else {
      std::vector<float> f(count);
      read(f.data(), count * sizeof(float));
      for (std::size_t i = 0; i < count; ++i) out[i] = f[i];
    }
    return out;
  }

 private:
  std::string where_;
  z_stream z_;
};

constexpr std::uint16_t kMagic = 0x041C;
constexpr std::uint64_t kMaxCount = 1ull << 31;

void check_counts(Inflater& in, std::uint64_t v, std::uint64_t f) {
  if (v == 0 || f == 0 || v > kMaxCount || f > kMaxCount)
    in.fail(fmt::format("implausible mesh size: {} vertices, {} triangles", v, f));
}

void read_legacy(Inflater& in, int version, TriangleMeshShape& mesh) {
  const auto flags = in.value<std::uint32_t>();
  if (version == 4)
    while (in.value<char>() != '\0') {
    }
  const auto v = in.value<std::uint64_t>(), f = in.value<std::uint64_t>();
  check_counts(in, v, f);
  const bool doubles = (flags & 0x2000) != 0;
  const std::vector<double> p = in.reals(3 * v, doubles);
  for (std::size_t i = 0; i < v; ++i)
    mesh.positions.emplace_back(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
  if (flags & 0x1) {
    const std::vector<double> n = in.reals(3 * v, doubles);
    for (std::size_t i = 0; i < v; ++i)
      mesh.normals.emplace_back(n[3 * i], n[3 * i + 1], n[3 * i + 2]);
  }
  if (flags & 0x2) {
    const std::vector<double> t = in.reals(2 * v, doubles);
    for (std::size_t i = 0; i < v; ++i) mesh.uvs.emplace_back(t[2 * i], 1.0 - t[2 * i + 1]);
  }
  if (flags & 0x8) in.reals(3 * v, doubles);  // vertex colours: not used (as in Mitsuba 3)
  if (flags & 0x10) mesh.normals.clear();     // face normals
  std::vector<std::uint32_t> idx(3 * f);
  in.read(idx.data(), idx.size() * sizeof(std::uint32_t));
  for (std::size_t i = 0; i < f; ++i)
    mesh.triangles.emplace_back(idx[3 * i], idx[3 * i + 1], idx[3 * i + 2]);
}

void read_v5(Inflater& in, TriangleMeshShape& mesh) {
  const auto flags = in.value<std::uint32_t>();
  std::string name(in.value<std::uint32_t>(), '\0');
  in.read(name.data(), name.size());
  if (!(flags & 0x1000)) in.fail("version 5 meshes must be single precision");
  if (flags & 0x2) in.fail("stored shading tangents (version 5 layout 0x2) are not supported");
  const auto v = in.value<std::uint64_t>(), f = in.value<std::uint64_t>();
  in.value<std::uint64_t>();  // surface points and normal groups: topology only
  in.value<std::uint64_t>();
  check_counts(in, v, f);
  const std::vector<double> r = in.reals(8 * v, false);
  for (std::size_t i = 0; i < v; ++i) {
    const double* q = &r[8 * i];
    mesh.positions.emplace_back(q[0], q[1], q[2]);
    if (flags & 0x1) mesh.normals.emplace_back(q[3], q[4], q[5]);
    if (flags & 0x4) mesh.uvs.emplace_back(q[6], 1.0 - q[7]);
  }
  if (flags & 0x10) mesh.normals.clear();
  std::vector<std::uint32_t> rec(4 * f);
  in.read(rec.data(), rec.size() * sizeof(std::uint32_t));
  for (std::size_t i = 0; i < f; ++i)
    mesh.triangles.emplace_back(rec[4 * i], rec[4 * i + 1], rec[4 * i + 2]);
}

}  // namespace

TriangleMeshShape read_serialized(const std::string& path, int shape_index,
                                  const std::string& where) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError(where + fmt::format("serialized mesh '{}' not found", path));
  const std::string data((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  const std::string context = where + path + ": ";
  auto fail = [&](const std::string& what) -> void { throw InputError(context + what); };
  std::uint16_t header[2] = {0, 0};
  if (data.size() < 8) fail("not a Mitsuba .serialized file (too short)");
  std::memcpy(header, data.data(), 4);
  if (header[0] != kMagic) fail("not a Mitsuba .serialized file (bad format identifier)");
  const int version = header[1];
  if (version != 3 && version != 4 && version != 5)
    fail(fmt::format("unsupported .serialized version {} (3, 4 and 5 are read)", version));
  std::size_t offset = 4;
  if (shape_index < 0) fail("shape_index must be >= 0");
  if (shape_index > 0) {
    std::uint32_t count = 0;
    std::memcpy(&count, data.data() + data.size() - 4, 4);
    if (static_cast<std::uint32_t>(shape_index) >= count)
      fail(fmt::format("shape_index {} is out of range: the file holds {} meshes", shape_index,
                       count));
    std::uint64_t start = 0;
    const std::size_t width = version == 3 ? 4 : 8;
    const std::size_t table = data.size() - 4 - width * (count - shape_index);
    if (table > data.size()) fail("corrupt table of mesh offsets");
    std::memcpy(&start, data.data() + table, width);
    if (start + 4 > data.size()) fail("corrupt table of mesh offsets");
    offset = static_cast<std::size_t>(start) + 4;  // skip that mesh's own header
  }
  Inflater in(data, offset, context);
  TriangleMeshShape mesh;
  if (version == 5)
    read_v5(in, mesh);
  else
    read_legacy(in, version, mesh);
  for (const glm::ivec3& t : mesh.triangles)
    for (int k = 0; k < 3; ++k)
      if (t[k] < 0 || static_cast<std::size_t>(t[k]) >= mesh.positions.size())
        fail(fmt::format("vertex index {} is out of range ({} vertices)",
                         static_cast<std::uint32_t>(t[k]), mesh.positions.size()));
  round_to_float(mesh);
  return mesh;
}

}  // namespace candela::mitsuba
