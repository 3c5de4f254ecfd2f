#include "candela/scene/importers/obj_importer.h"

#include <fmt/format.h>
#include <tiny_obj_loader.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <unordered_map>

#include "candela/core/error.h"
#include "candela/core/log.h"
#include "candela/image/image_io.h"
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

std::string rgb_text(const Color& c) {
  return fmt::format("({:.4g}, {:.4g}, {:.4g})", c.r, c.g, c.b);
}

// map_Ke: candela's emission is one colour, so a texture becomes its mean texel times Ke (Ke
// black or absent counts as 1: the MTL specification multiplies Ke by map_Ke, and exporters that
// write map_Ke alone mean the texture). The image is read relative to the OBJ's folder.
Color emission_with_map(const tinyobj::material_t& mtl, const Color& ke, const std::string& path) {
  const std::filesystem::path file =
      (std::filesystem::path(path).parent_path() / mtl.emissive_texname).lexically_normal();
  Image image;
  try {
    image = read_image(file.string());
  } catch (const InputError& e) {
    log_warning("{}: material '{}': map_Ke {} cannot be read ({}); emission = Ke {}", path,
                mtl.name, file.string(), e.what(), rgb_text(ke));
    return ke;
  }
  Color mean(0.0);
  const size_t texels = image.rgb.size() / 3;
  for (size_t i = 0; i < texels; ++i)
    mean += Color(image.rgb[3 * i], image.rgb[3 * i + 1], image.rgb[3 * i + 2]);
  if (texels > 0) mean /= static_cast<double>(texels);
  mean = glm::max(mean, Color(0.0));
  const Color scale = is_black(ke) ? Color(1.0) : ke;
  const Color emission = scale * mean;
  log_warning(
      "{}: material '{}': map_Ke {}: candela's emission is one colour, not a texture; using the "
      "texture's mean {} x Ke {} = {}",
      path, mtl.name, mtl.emissive_texname, rgb_text(mean), rgb_text(scale), rgb_text(emission));
  return emission;
}

// A transmitting MTL material as a candela dielectric: ior Ni (1, no refraction, where Ni is
// absent or 1), tint Tf where Tf is given and not black (tinyobjloader leaves it black), else
// white.
DielectricMaterial transmitting(const tinyobj::material_t& mtl, bool use_ni) {
  DielectricMaterial d;
  d.ior = use_ni && mtl.ior > 0.0f ? mtl.ior : 1.0;
  const Color tf(mtl.transmittance[0], mtl.transmittance[1], mtl.transmittance[2]);
  d.tint = max_component(tf) > 0.0 ? glm::max(tf, Color(0.0)) : Color(1.0);
  return d;
}

// The MTL -> candela mapping documented in obj_importer.h. Illumination models: the MTL file
// format specification (Wavefront Technologies), "illum illum_#"; "d" (dissolve, 1 = opaque;
// tinyobjloader reads "Tr" as 1 - d) and "Tf" (transmission filter) from its "Material color and
// illumination statements".
Material map_mtl(const tinyobj::material_t& mtl, const std::string& stem, const std::string& path) {
  Material m;
  m.name = stem + "/" + mtl.name;
  m.emission = clamped_colour(mtl.emission, path, "Ke", mtl.name);
  if (!mtl.emissive_texname.empty()) m.emission = emission_with_map(mtl, m.emission, path);
  const Color ks = clamped_colour(mtl.specular, path, "Ks", mtl.name);
  const bool refracts = mtl.illum == 4 || mtl.illum == 6 || mtl.illum == 7;
  // tinyobjloader leaves ior at 1 when the material has no Ni.
  if (refracts && mtl.ior > 0.0f && mtl.ior != 1.0f) {
    m.model = transmitting(mtl, true);
    return m;
  }
  // Dissolve: candela has no partial transparency (no blend of opaque and see-through). A mostly
  // transparent material (d < 0.5) becomes the see-through part alone, a dielectric; a mostly
  // opaque one stays opaque. Either way a warning says which part is left out.
  const double d = std::clamp(static_cast<double>(mtl.dissolve), 0.0, 1.0);
  if (d < 0.5) {
    const DielectricMaterial t = transmitting(mtl, mtl.ior != 1.0f);
    log_warning(
        "{}: material '{}': d = {:.3g} (dissolve): candela has no partial transparency; mapped "
        "to a dielectric of ior {:.4g} and tint {} (the opaque {:.3g} % is left out)",
        path, mtl.name, d, t.ior, rgb_text(t.tint.value), 100.0 * d);
    m.model = t;
    return m;
  }
  if (d < 1.0)
    log_warning(
        "{}: material '{}': d = {:.3g} (dissolve): candela has no partial transparency; drawn "
        "opaque (the transparent {:.3g} % is left out)",
        path, mtl.name, d, 100.0 * (1.0 - d));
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

// One output vertex per distinct (position, normal, uv, smoothing) corner of the OBJ. `group`
// is 0 for a corner whose normal is the file's (or absent), the smoothing group s > 0 of a
// corner whose normal is computed from group s, and -1 - face for a flat corner of face `face`.
struct CornerKey {
  int v, n, t, group;
  bool operator==(const CornerKey&) const = default;
};
struct CornerHash {
  std::size_t operator()(const CornerKey& k) const {
    const uint64_t h =
        (static_cast<uint64_t>(static_cast<uint32_t>(k.v)) * 0x9E3779B97F4A7C15ull) ^
        (static_cast<uint64_t>(static_cast<uint32_t>(k.n)) * 0xC2B2AE3D27D4EB4Full) ^
        (static_cast<uint64_t>(static_cast<uint32_t>(k.group)) * 0x165667B19E3779F9ull) ^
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

  bool has_file_normal(const tinyobj::index_t& index) const {
    return index.normal_index >= 0 &&
           3 * static_cast<std::size_t>(index.normal_index) + 2 < attrib_.normals.size();
  }

  // `computed`: the corner's normal when the file gives none (smoothing groups), with its group.
  int corner(const tinyobj::index_t& index, const Vec3* computed = nullptr, int group = 0) {
    const CornerKey key{index.vertex_index, computed ? -1 : index.normal_index,
                        index.texcoord_index, computed ? group : 0};
    const auto [it, inserted] = ids_.try_emplace(key, static_cast<int>(mesh.positions.size()));
    if (!inserted) return it->second;
    mesh.positions.push_back(position(key.v));
    const bool has_n = computed || has_file_normal(index);
    const bool has_t =
        key.t >= 0 && 2 * static_cast<std::size_t>(key.t) + 1 < attrib_.texcoords.size();
    Vec3 n(0.0);
    if (computed)
      n = *computed;
    else if (has_n)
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

unsigned smoothing_group(const tinyobj::shape_t& shape, std::size_t face) {
  return face < shape.mesh.smoothing_group_ids.size() ? shape.mesh.smoothing_group_ids[face] : 0;
}

// Smoothing groups (OBJ specification, "s group_number"): a corner without a "vn" in a face of
// group s > 0 gets the normalised sum of the Newell normals (length twice the area: area
// weighted) of the faces of group s around its vertex; with "s off" (0) it keeps its face's own
// normal. Computed only when some face of a group s > 0 lacks normals: a file without smoothing
// groups loads as before (flat where it gives no normals).
class SmoothNormals {
 public:
  SmoothNormals(const std::vector<tinyobj::shape_t>& shapes, const MeshBuilder& builder) {
    for (const tinyobj::shape_t& shape : shapes) {
      std::size_t offset = 0;
      for (std::size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
        const std::size_t count = shape.mesh.num_face_vertices[f];
        const unsigned group = smoothing_group(shape, f);
        for (std::size_t k = 0; k < count && group > 0; ++k)
          if (!builder.has_file_normal(shape.mesh.indices[offset + k])) needed_ = true;
        offset += count;
      }
    }
    if (!needed_) return;
    std::vector<Vec3> points;
    for (const tinyobj::shape_t& shape : shapes) {
      std::size_t offset = 0;
      for (std::size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
        const std::size_t count = shape.mesh.num_face_vertices[f];
        const unsigned group = smoothing_group(shape, f);
        points.clear();
        for (std::size_t k = 0; k < count; ++k)
          points.push_back(builder.position(shape.mesh.indices[offset + k].vertex_index));
        if (group > 0) {
          const Vec3 n = newell_normal(points);
          for (std::size_t k = 0; k < count; ++k)
            sums_[key(shape.mesh.indices[offset + k].vertex_index, group)] += n;
        }
        offset += count;
      }
    }
  }
  bool needed() const { return needed_; }
  Vec3 at(int vertex, unsigned group) const { return sums_.at(key(vertex, group)); }

 private:
  static uint64_t key(int vertex, unsigned group) {
    return (static_cast<uint64_t>(group) << 32) | static_cast<uint32_t>(vertex);
  }
  bool needed_ = false;
  std::unordered_map<uint64_t, Vec3> sums_;
};

// Reads each mtllib file relative to the OBJ's folder, as tinyobjloader's own reader does, and
// records the ones that do not exist (one warning names them all, instead of tinyobjloader's
// line per file and per usemtl).
class RecordingMaterialReader : public tinyobj::MaterialReader {
 public:
  explicit RecordingMaterialReader(const std::string& folder) : folder_(folder), reader_(folder) {}
  bool operator()(const std::string& name, std::vector<tinyobj::material_t>* materials,
                  std::map<std::string, int>* map, std::string* warn, std::string* err) override {
    std::string own_warn;
    if (reader_(name, materials, map, &own_warn, err)) {
      if (warn) *warn += own_warn;
      return true;
    }
    missing.push_back((std::filesystem::path(folder_) / name).lexically_normal().string());
    return false;
  }
  std::vector<std::string> missing;

 private:
  std::string folder_;
  tinyobj::MaterialFileReader reader_;
};

// tinyobjloader's warnings, less those that the one missing-MTL warning replaces.
std::string filter_warnings(const std::string& text, bool mtl_missing) {
  std::istringstream lines(text);
  std::string kept;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("Failed to load material file(s)", 0) == 0) continue;
    if (mtl_missing && line.rfind("material [", 0) == 0 &&
        line.find("not found in .mtl") != std::string::npos)
      continue;
    kept += line + "\n";
  }
  return kept;
}

}  // namespace

ObjMesh load_obj(const std::string& path) {
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warnings, errors;
  const std::filesystem::path file(path);
  const std::string folder = file.parent_path().string() + "/";
  std::ifstream in(path);
  if (!in) throw InputError(fmt::format("{}: cannot read OBJ file: cannot open it", path));
  RecordingMaterialReader mtl_reader(folder);
  // triangulate = false: tinyobjloader's own triangulation does not handle every concave face;
  // ours does and keeps the winding. Negative (relative) indices, "g" and "o" are resolved by
  // tinyobjloader (every group's faces go into the one mesh).
  const bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warnings, &errors, &in,
                                   &mtl_reader, /*triangulate=*/false);
  if (!ok) {
    std::string what = errors.empty() ? std::string("unknown error") : errors;
    while (!what.empty() && (what.back() == '\n' || what.back() == '\r')) what.pop_back();
    throw InputError(fmt::format("{}: cannot read OBJ file: {}", path, what));
  }
  const bool mtl_missing = !mtl_reader.missing.empty();
  log_lines(path, filter_warnings(warnings, mtl_missing));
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
  // A missing MTL file: the faces without a material get a default one (OpenGL's glMaterial
  // defaults, the phong defaults of scene.h), as tinyobjloader's "Use default material" says.
  int default_material = -1;
  if (mtl_missing) {
    default_material = static_cast<int>(result.materials.size());
    Material m;
    m.name = stem + "/default";
    m.model = PhongMaterial{};
    result.materials.push_back(m);
    log_warning(
        "{}: MTL file {} not found; its materials are replaced by '{}' (phong, diffuse "
        "0.8)",
        path, fmt::join(mtl_reader.missing, ", "), m.name);
  }

  MeshBuilder builder(attrib, path);
  const SmoothNormals smooth(shapes, builder);
  std::vector<Vec3> face_points;
  int face_number = 0;
  for (const tinyobj::shape_t& shape : shapes) {
    std::size_t offset = 0;
    for (std::size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f, ++face_number) {
      const std::size_t count = shape.mesh.num_face_vertices[f];
      int material = f < shape.mesh.material_ids.size() ? shape.mesh.material_ids[f] : -1;
      if (material < 0 || material >= static_cast<int>(materials.size()))
        material = default_material;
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
      const unsigned group = smoothing_group(shape, f);
      const Vec3 face_normal = smooth.needed() ? newell_normal(face_points) : Vec3(0.0);
      for (const glm::ivec3& tri : triangles) {
        glm::ivec3 ids;
        for (int c = 0; c < 3; ++c) {
          const tinyobj::index_t& index = shape.mesh.indices[offset + tri[c]];
          if (!smooth.needed() || builder.has_file_normal(index)) {
            ids[c] = builder.corner(index);
          } else if (group > 0) {
            const Vec3 n = smooth.at(index.vertex_index, group);
            ids[c] = builder.corner(index, &n, static_cast<int>(group));
          } else {
            ids[c] = builder.corner(index, &face_normal, -1 - face_number);
          }
        }
        builder.mesh.triangles.push_back(ids);
        builder.mesh.face_materials.push_back(material);
      }
      offset += count;
    }
  }
  builder.finish();
  result.mesh = std::move(builder.mesh);
  return result;
}

}  // namespace candela
