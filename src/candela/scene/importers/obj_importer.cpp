#include "candela/scene/importers/obj_importer.h"

#include <fmt/format.h>
#include <tiny_obj_loader.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <sstream>
#include <unordered_map>

#include "candela/core/error.h"
#include "candela/core/log.h"
#include "candela/scene/triangulate.h"

namespace candela {

namespace {

Color clamped_colour(const tinyobj::real_t c[3], const std::string& path, const std::string& what,
                     const std::string& material) {
  const Color v(c[0], c[1], c[2]);
  if (min_component(v) < 0.0)
    log_warning("{}: material '{}': negative {} clamped to 0", path, material, what);
  return glm::max(v, Color(0.0));
}

// The MTL -> candela mapping documented in obj_importer.h. Illumination models: the MTL file
// format specification (Wavefront Technologies), "illum illum_#".
Material map_mtl(const tinyobj::material_t& mtl, const std::string& stem, const std::string& path) {
  Material m;
  m.name = stem + "/" + mtl.name;
  m.emission = clamped_colour(mtl.emission, path, "Ke", mtl.name);
  const Color ks = clamped_colour(mtl.specular, path, "Ks", mtl.name);
  const bool refracts = mtl.illum == 4 || mtl.illum == 6 || mtl.illum == 7;
  // tinyobjloader leaves ior at 1 when the material has no Ni.
  if (refracts && mtl.ior > 0.0f && mtl.ior != 1.0f) {
    DielectricMaterial d;
    d.ior = mtl.ior;
    const Color tf(mtl.transmittance[0], mtl.transmittance[1], mtl.transmittance[2]);
    if (max_component(tf) > 0.0) d.tint = glm::max(tf, Color(0.0));
    m.model = d;
    return m;
  }
  PhongMaterial p;
  p.ambient = clamped_colour(mtl.ambient, path, "Ka", mtl.name);
  p.diffuse = clamped_colour(mtl.diffuse, path, "Kd", mtl.name);
  p.specular = ks;
  p.shininess = std::max(0.0, static_cast<double>(mtl.shininess));
  if (mtl.illum >= 3 && mtl.illum <= 7) p.reflect = ks;
  m.model = p;
  return m;
}

void log_lines(const std::string& path, const std::string& text) {
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);)
    if (!line.empty()) log_warning("{}: {}", path, line);
}

// One output vertex per distinct (position, normal, uv) triple of the OBJ.
struct CornerKey {
  int v, n, t;
  bool operator==(const CornerKey&) const = default;
};
struct CornerHash {
  std::size_t operator()(const CornerKey& k) const {
    const uint64_t h = (static_cast<uint64_t>(static_cast<uint32_t>(k.v)) * 0x9E3779B97F4A7C15ull) ^
                       (static_cast<uint64_t>(static_cast<uint32_t>(k.n)) * 0xC2B2AE3D27D4EB4Full) ^
                       static_cast<uint64_t>(static_cast<uint32_t>(k.t));
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

class MeshBuilder {
 public:
  MeshBuilder(const tinyobj::attrib_t& attrib, const std::string& path)
      : attrib_(attrib), path_(path) {}

  Vec3 position(int v) const {
    if (v < 0 || 3 * static_cast<std::size_t>(v) + 2 >= attrib_.vertices.size())
      throw InputError(
          fmt::format("{}: a face refers to vertex {}, which does not exist", path_, v + 1));
    return Vec3(attrib_.vertices[3 * v], attrib_.vertices[3 * v + 1], attrib_.vertices[3 * v + 2]);
  }

  int corner(const tinyobj::index_t& index) {
    const CornerKey key{index.vertex_index, index.normal_index, index.texcoord_index};
    const auto [it, inserted] = ids_.try_emplace(key, static_cast<int>(mesh.positions.size()));
    if (!inserted) return it->second;
    mesh.positions.push_back(position(key.v));
    const bool has_n =
        key.n >= 0 && 3 * static_cast<std::size_t>(key.n) + 2 < attrib_.normals.size();
    const bool has_t =
        key.t >= 0 && 2 * static_cast<std::size_t>(key.t) + 1 < attrib_.texcoords.size();
    Vec3 n(0.0);
    if (has_n)
      n = Vec3(attrib_.normals[3 * key.n], attrib_.normals[3 * key.n + 1],
               attrib_.normals[3 * key.n + 2]);
    normals_ok_ = normals_ok_ && has_n && glm::length(n) > 0.0;
    any_normals_ = any_normals_ || has_n;
    mesh.normals.push_back(glm::length(n) > 0.0 ? glm::normalize(n) : n);
    uvs_ok_ = uvs_ok_ && has_t;
    any_uvs_ = any_uvs_ || has_t;
    mesh.uvs.push_back(has_t ? Vec2(attrib_.texcoords[2 * key.t], attrib_.texcoords[2 * key.t + 1])
                             : Vec2(0.0));
    return it->second;
  }

  void finish() {
    if (!normals_ok_) {
      if (any_normals_)
        log_warning("{}: some face vertices have no (or a zero) normal; using flat shading", path_);
      mesh.normals.clear();
    }
    if (!uvs_ok_) {
      if (any_uvs_)
        log_warning("{}: some face vertices have no texture coordinates; ignoring all", path_);
      mesh.uvs.clear();
    }
  }

  TriangleMeshShape mesh;

 private:
  const tinyobj::attrib_t& attrib_;
  const std::string& path_;
  std::unordered_map<CornerKey, int, CornerHash> ids_;
  bool normals_ok_ = true, any_normals_ = false, uvs_ok_ = true, any_uvs_ = false;
};

}  // namespace

ObjMesh load_obj(const std::string& path) {
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warnings, errors;
  const std::filesystem::path file(path);
  const std::string folder = file.parent_path().string() + "/";
  // triangulate = false: tinyobjloader's own triangulation does not handle every concave face;
  // ours does and keeps the winding.
  const bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warnings, &errors, path.c_str(),
                                   folder.c_str(), /*triangulate=*/false);
  if (!ok) {
    std::string what = errors.empty() ? std::string("unknown error") : errors;
    while (!what.empty() && (what.back() == '\n' || what.back() == '\r')) what.pop_back();
    throw InputError(fmt::format("{}: cannot read OBJ file: {}", path, what));
  }
  log_lines(path, warnings);
  log_lines(path, errors);

  ObjMesh result;
  const std::string stem = file.stem().string();
  std::vector<std::string> textured;
  for (const tinyobj::material_t& mtl : materials) {
    result.materials.push_back(map_mtl(mtl, stem, path));
    if (!mtl.diffuse_texname.empty()) textured.push_back(mtl.name);
  }
  if (!textured.empty())
    log_warning("{}: MTL textures are not read yet; map_Kd of {} ignored", path,
                fmt::join(textured, ", "));

  MeshBuilder builder(attrib, path);
  std::vector<Vec3> face_points;
  for (const tinyobj::shape_t& shape : shapes) {
    std::size_t offset = 0;
    for (std::size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
      const std::size_t count = shape.mesh.num_face_vertices[f];
      const int material = f < shape.mesh.material_ids.size() ? shape.mesh.material_ids[f] : -1;
      face_points.clear();
      for (std::size_t k = 0; k < count; ++k)
        face_points.push_back(builder.position(shape.mesh.indices[offset + k].vertex_index));
      std::vector<glm::ivec3> triangles;
      if (count == 3) {
        if (!is_degenerate_triangle(face_points[0], face_points[1], face_points[2]))
          triangles.emplace_back(0, 1, 2);
      } else {
        Triangulation t = triangulate_polygon(face_points, {.require_planar = false});
        triangles = std::move(t.triangles);
      }
      if (triangles.empty()) ++result.dropped_faces;
      for (const glm::ivec3& tri : triangles) {
        glm::ivec3 ids;
        for (int c = 0; c < 3; ++c) ids[c] = builder.corner(shape.mesh.indices[offset + tri[c]]);
        builder.mesh.triangles.push_back(ids);
        builder.mesh.face_materials.push_back(
            material >= 0 && material < static_cast<int>(materials.size()) ? material : -1);
      }
      offset += count;
    }
  }
  builder.finish();
  result.mesh = std::move(builder.mesh);
  return result;
}

}  // namespace candela
