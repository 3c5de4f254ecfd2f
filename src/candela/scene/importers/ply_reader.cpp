// PLY through assimp, after a check of the header and of the body's size (ply_reader.h).
#include "candela/scene/importers/ply_reader.h"

#include <assimp/scene.h>
#include <fmt/format.h>
#include <assimp/Importer.hpp>

#include <cctype>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string_view>

#include "candela/core/error.h"
#include "candela/scene/triangulate.h"

namespace candela {

namespace {

// The header of a PLY file (Turk 1994): elements with their counts and properties.
struct PlyProperty {
  std::string name;
  int size = 0;        // bytes of a scalar, or of each list item
  int count_size = 0;  // lists: bytes of the item count; 0 for a scalar
};
struct PlyElement {
  std::string name;
  uint64_t count = 0;
  std::vector<PlyProperty> properties;
  bool has(std::string_view property) const {
    for (const PlyProperty& p : properties)
      if (p.name == property) return true;
    return false;
  }
};
enum class PlyFormat { kAscii, kBinaryLittle, kBinaryBig };
struct PlyHeader {
  PlyFormat format = PlyFormat::kAscii;
  std::vector<PlyElement> elements;
  std::size_t body = 0;  // offset of the first byte after "end_header\n"
};

// Sizes of the PLY scalar types, under both of the names the format allows.
int type_size(std::string_view type) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "int32" || type == "uint32" || type == "float" ||
      type == "float32")
    return 4;
  if (type == "double" || type == "float64") return 8;
  return 0;
}

std::vector<std::string_view> words_of(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw InputError(fmt::format("{}: {}", path, what));
}

PlyHeader read_header(const std::string& path, std::string_view bytes) {
  if (bytes.substr(0, 4) != "ply\n" && bytes.substr(0, 5) != "ply\r\n")
    fail(path, "not a PLY file (it does not start with the line 'ply')");
  PlyHeader header;
  std::size_t pos = 0;
  int line_number = 0;
  bool has_format = false;
  while (true) {
    const std::size_t end = bytes.find('\n', pos);
    if (end == std::string_view::npos) fail(path, "truncated PLY header: no 'end_header' line");
    const std::string_view line = bytes.substr(pos, end - pos);
    const std::vector<std::string_view> w = words_of(line);
    pos = end + 1;
    ++line_number;
    if (line_number == 1 || w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
    const auto bad = [&](const char* expected) {
      fail(path, fmt::format("PLY header line {}: expected {}, found '{}'", line_number, expected,
                             line.substr(0, line.find('\r'))));
    };
    if (w[0] == "end_header") break;
    if (w[0] == "format") {
      if (w.size() != 3) bad("format ascii|binary_little_endian|binary_big_endian 1.0");
      if (w[1] == "ascii")
        header.format = PlyFormat::kAscii;
      else if (w[1] == "binary_little_endian")
        header.format = PlyFormat::kBinaryLittle;
      else if (w[1] == "binary_big_endian")
        header.format = PlyFormat::kBinaryBig;
      else
        bad("format ascii|binary_little_endian|binary_big_endian 1.0");
      has_format = true;
    } else if (w[0] == "element") {
      uint64_t count = 0;
      if (w.size() != 3 ||
          std::from_chars(w[2].data(), w[2].data() + w[2].size(), count).ec != std::errc())
        bad("element NAME COUNT");
      header.elements.push_back({std::string(w[1]), count, {}});
    } else if (w[0] == "property") {
      if (header.elements.empty()) bad("an 'element' line before the first 'property'");
      PlyProperty p;
      if (w.size() == 5 && w[1] == "list") {
        p.count_size = type_size(w[2]);
        p.size = type_size(w[3]);
        if (p.count_size == 0 || p.count_size == 8 || p.size == 0)
          bad("property list COUNT_TYPE ITEM_TYPE NAME with integer COUNT_TYPE");
        p.name = w[4];
      } else if (w.size() == 3 && type_size(w[1]) > 0) {
        p.size = type_size(w[1]);
        p.name = w[2];
      } else {
        bad("property TYPE NAME or property list COUNT_TYPE ITEM_TYPE NAME");
      }
      header.elements.back().properties.push_back(p);
    } else {
      bad("format, element, property, comment, obj_info or end_header");
    }
  }
  if (!has_format) fail(path, "PLY header has no 'format' line");
  header.body = pos;
  return header;
}

uint64_t read_count(const char* p, int size, bool big_endian) {
  unsigned char b[4] = {0, 0, 0, 0};
  std::memcpy(b, p, static_cast<std::size_t>(size));
  uint64_t v = 0;
  for (int i = 0; i < size; ++i) v |= uint64_t{b[big_endian ? size - 1 - i : i]} << (8 * i);
  return v;  // counts are never negative in practice; a signed one read as unsigned is huge
}

std::string truncated(const PlyElement& e, uint64_t row) {
  return fmt::format(
      "truncated PLY file: it ends inside {} {} (counting from 0) of the {} that "
      "the header declares",
      e.name, row, e.count);
}

// Walks the body as the header describes it; throws when the file ends early.
void check_binary_body(const std::string& path, std::string_view bytes, const PlyHeader& h) {
  const bool big = h.format == PlyFormat::kBinaryBig;
  std::size_t pos = h.body;
  for (const PlyElement& e : h.elements) {
    bool fixed = true;
    uint64_t row_size = 0;
    for (const PlyProperty& p : e.properties) {
      fixed = fixed && p.count_size == 0;
      row_size += static_cast<uint64_t>(p.size);
    }
    if (fixed) {  // the common vertex element: one division (a product could overflow)
      if (row_size == 0) continue;
      const uint64_t rows_left = (bytes.size() - pos) / row_size;
      if (e.count > rows_left) fail(path, truncated(e, rows_left));
      pos += static_cast<std::size_t>(row_size * e.count);
      continue;
    }
    for (uint64_t row = 0; row < e.count; ++row) {
      for (const PlyProperty& p : e.properties) {
        uint64_t size = static_cast<uint64_t>(p.size);
        if (p.count_size > 0) {
          if (static_cast<uint64_t>(p.count_size) > bytes.size() - pos)
            fail(path, truncated(e, row));
          size = read_count(bytes.data() + pos, p.count_size, big) * size;
          pos += static_cast<std::size_t>(p.count_size);
        }
        if (size > bytes.size() - pos) fail(path, truncated(e, row));
        pos += size;
      }
    }
  }
}

void check_ascii_body(const std::string& path, std::string_view bytes, const PlyHeader& h) {
  std::size_t pos = h.body;
  const auto next_token = [&]() -> std::string_view {
    while (pos < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[pos]))) ++pos;
    const std::size_t start = pos;
    while (pos < bytes.size() && !std::isspace(static_cast<unsigned char>(bytes[pos]))) ++pos;
    return bytes.substr(start, pos - start);
  };
  for (const PlyElement& e : h.elements) {
    for (uint64_t row = 0; row < e.count; ++row) {
      for (const PlyProperty& p : e.properties) {
        const std::string_view token = next_token();
        if (token.empty()) fail(path, truncated(e, row));
        if (p.count_size == 0) continue;
        uint64_t n = 0;
        if (std::from_chars(token.data(), token.data() + token.size(), n).ec != std::errc())
          fail(path, fmt::format("PLY {} {}: expected the length of list '{}', found '{}'", e.name,
                                 row, p.name, token));
        for (uint64_t i = 0; i < n; ++i)
          if (next_token().empty()) fail(path, truncated(e, row));
      }
    }
  }
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, fmt::format("cannot open PLY file: {}", std::strerror(errno)));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) fail(path, "cannot read PLY file");
  return text.str();
}

// Appends the triangles of one face (ply_reader.h: a fan when valid, else ear clipping).
bool triangulate_face(const aiFace& face, const std::vector<Vec3>& positions,
                      std::vector<glm::ivec3>& triangles) {
  const unsigned n = face.mNumIndices;
  const auto id = [&](unsigned i) { return static_cast<int>(face.mIndices[i]); };
  if (n == 3) {
    triangles.emplace_back(id(0), id(1), id(2));
    return true;
  }
  std::vector<Vec3> points(n);
  for (unsigned i = 0; i < n; ++i) points[i] = positions[face.mIndices[i]];
  const Vec3 normal = newell_normal(points);
  bool fan = true;
  for (unsigned i = 1; i + 1 < n && fan; ++i)
    fan = glm::dot(glm::cross(points[i] - points[0], points[i + 1] - points[0]), normal) > 0.0;
  if (fan) {
    for (unsigned i = 1; i + 1 < n; ++i) triangles.emplace_back(id(0), id(i), id(i + 1));
    return true;
  }
  TriangulateOptions options;
  options.require_planar = false;
  const Triangulation t = triangulate_polygon(points, options);
  if (!t.ok()) return false;
  for (const glm::ivec3& tri : t.triangles) triangles.emplace_back(id(tri.x), id(tri.y), id(tri.z));
  return true;
}

}  // namespace

PlyMesh read_ply(const std::string& path) {
  PlyMesh out;
  using Clock = std::chrono::steady_clock;
  Clock::time_point start = Clock::now();
  const auto lap = [&start](double& seconds) {
    const Clock::time_point now = Clock::now();
    seconds = std::chrono::duration<double>(now - start).count();
    start = now;
  };
  const std::string bytes = read_bytes(path);
  lap(out.times.read_file);
  const PlyHeader header = read_header(path, bytes);
  const PlyElement* vertex = nullptr;
  const PlyElement* face = nullptr;
  for (const PlyElement& e : header.elements) {
    if (e.name == "vertex") vertex = &e;
    if (e.name == "face") face = &e;
  }
  if (!vertex || !vertex->has("x") || !vertex->has("y") || !vertex->has("z"))
    fail(path, "PLY file has no 'vertex' element with properties x, y and z");
  if (!face || face->count == 0 || !(face->has("vertex_indices") || face->has("vertex_index")))
    fail(path,
         "PLY file has no faces (expected an 'element face' with a 'vertex_indices' list; "
         "point clouds are not supported)");
  if (header.format == PlyFormat::kAscii)
    check_ascii_body(path, bytes, header);
  else
    check_binary_body(path, bytes, header);
  lap(out.times.check_body);

  // No post-processing: assimp's PLY loader keeps the file's vertex and face order (measured on
  // assimp 5.2.5: every position comes back bit for bit; tests/unit/ply_reader_test.cpp).
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFileFromMemory(bytes.data(), bytes.size(), 0, "ply");
  if (!scene) fail(path, fmt::format("invalid PLY file: {}", importer.GetErrorString()));
  if (scene->mNumMeshes != 1 || scene->mMeshes[0]->mNumVertices != vertex->count)
    fail(path, fmt::format("assimp read {} meshes from the PLY file; expected one of {} vertices",
                           scene->mNumMeshes, vertex->count));
  const aiMesh& in = *scene->mMeshes[0];
  lap(out.times.assimp);
  TriangleMeshShape& mesh = out.mesh;
  mesh.positions.resize(in.mNumVertices);
  for (unsigned i = 0; i < in.mNumVertices; ++i)
    mesh.positions[i] = Vec3(in.mVertices[i].x, in.mVertices[i].y, in.mVertices[i].z);
  if (in.HasNormals()) {
    mesh.normals.resize(in.mNumVertices);
    for (unsigned i = 0; i < in.mNumVertices; ++i)
      mesh.normals[i] = Vec3(in.mNormals[i].x, in.mNormals[i].y, in.mNormals[i].z);
  }
  if (in.HasTextureCoords(0)) {
    mesh.uvs.resize(in.mNumVertices);
    for (unsigned i = 0; i < in.mNumVertices; ++i)
      mesh.uvs[i] = Vec2(in.mTextureCoords[0][i].x, in.mTextureCoords[0][i].y);
  }
  mesh.triangles.reserve(in.mNumFaces);
  for (unsigned f = 0; f < in.mNumFaces; ++f) {
    const aiFace& face_in = in.mFaces[f];
    for (unsigned k = 0; k < face_in.mNumIndices; ++k)
      if (face_in.mIndices[k] >= in.mNumVertices)
        fail(path, fmt::format("PLY face {} names vertex {}, but the file has {} vertices", f,
                               static_cast<int32_t>(face_in.mIndices[k]), in.mNumVertices));
    if (face_in.mNumIndices > 3) ++out.polygon_faces;
    if (face_in.mNumIndices < 3 || !triangulate_face(face_in, mesh.positions, mesh.triangles))
      ++out.dropped_faces;
  }
  if (mesh.triangles.empty())
    fail(path, fmt::format("PLY file has no faces with 3 or more vertices (of {})", in.mNumFaces));
  lap(out.times.convert);
  return out;
}

}  // namespace candela
