// Tungsten "mesh" primitives (src/core/primitives/TriangleMesh.cpp): a .wo3 (or .obj) file, a
// bsdf or an array of bsdfs indexed by each triangle's material (clamped to the array), "smooth"
// (shading normals; default false: the geometric normal), "recompute_normals" (with smooth:
// Tungsten's own vertex normals) and "backface_culling". Its front side is the one from which
// the transformed triangle is counter-clockwise, (p1 - p0) x (p2 - p0) (intersect, hitBackside).
#include "candela/scene/importers/tungsten/tungsten_mesh.h"

#include <cmath>
#include <filesystem>
#include <map>

#include <fmt/format.h>

#include "candela/scene/importers/tungsten/tungsten_bsdfs.h"
#include "candela/scene/importers/tungsten/tungsten_primitives.h"

namespace candela::tungsten {

namespace {

using scene_json::child_pointer;

std::string resolve(const Node& file, const Context& context) {
  const std::filesystem::path p(file.nonempty_string());
  return (p.is_absolute() ? p : (context.file.folder / p)).lexically_normal().string();
}

// The triangles of `mesh` whose material index selects `index` of `count` bsdfs, as a candela
// mesh (vertices compacted), in the primitive's local coordinates.
TriangleMeshShape submesh(const Wo3Mesh& mesh, int index, int count, bool smooth,
                          bool reverse_winding) {
  TriangleMeshShape out;
  std::vector<int> remap(mesh.positions.size(), -1);
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (std::clamp(mesh.materials[t], 0, count - 1) != index) continue;
    glm::ivec3 tri;
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.triangles[t][k];
      if (remap[v] < 0) {
        remap[v] = static_cast<int>(out.positions.size());
        out.positions.push_back(mesh.positions[v]);
        out.uvs.push_back(mesh.uvs[v]);
        if (smooth) out.normals.push_back(mesh.normals[v]);
      }
      tri[k] = remap[v];
    }
    out.triangles.push_back(reverse_winding ? glm::ivec3(tri.x, tri.z, tri.y) : tri);
  }
  return out;
}

double world_area(const Wo3Mesh& mesh, const Mat4& m) {
  double area = 0.0;
  for (const glm::ivec3& t : mesh.triangles) {
    const Vec3 p0(m * Vec4(mesh.positions[t.x], 1.0)), p1(m * Vec4(mesh.positions[t.y], 1.0)),
        p2(m * Vec4(mesh.positions[t.z], 1.0));
    area += 0.5 * glm::length(glm::cross(p1 - p0, p2 - p0));
  }
  return area;
}

}  // namespace

void recompute_smooth_normals(Wo3Mesh& mesh) {
  // TriangleMesh::calcSmoothVertexNormals, step by step.
  const double split = std::cos(kPi * 0.15);
  std::vector<Vec3> geometric(mesh.positions.size(), Vec3(0.0));
  std::multimap<std::array<double, 3>, size_t> at_position;
  for (size_t i = 0; i < mesh.positions.size(); ++i)
    at_position.emplace(
        std::array<double, 3>{mesh.positions[i].x, mesh.positions[i].y, mesh.positions[i].z}, i);
  const auto face_normal = [&](const glm::ivec3& t) {
    return glm::cross(mesh.positions[t.y] - mesh.positions[t.x],
                      mesh.positions[t.z] - mesh.positions[t.x]);
  };
  for (glm::ivec3& t : mesh.triangles) {
    Vec3 n = face_normal(t);
    n = n == Vec3(0.0) ? Vec3(0, 1, 0) : glm::normalize(n);
    for (int k = 0; k < 3; ++k) {
      Vec3& g = geometric[t[k]];
      if (g == Vec3(0.0)) {
        g = n;
      } else if (glm::dot(g, n) < split) {  // a crease: this corner gets its own vertex
        mesh.positions.push_back(mesh.positions[t[k]]);
        mesh.uvs.push_back(mesh.uvs[t[k]]);
        mesh.normals.push_back(Vec3(0.0));
        geometric.push_back(n);
        t[k] = static_cast<int>(mesh.positions.size() - 1);
      }
    }
  }
  std::vector<Vec3> sum(mesh.positions.size(), Vec3(0.0));
  for (const glm::ivec3& t : mesh.triangles) {
    const Vec3 n = face_normal(t);  // area-weighted
    const double len = glm::length(n);
    if (len == 0.0) continue;
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = mesh.positions[t[k]];
      const auto range = at_position.equal_range({p.x, p.y, p.z});
      for (auto it = range.first; it != range.second; ++it)
        if (glm::dot(geometric[it->second], n / len) >= split) sum[it->second] += n;
    }
  }
  // Split copies are not in at_position (Tungsten builds its map before splitting too), so only
  // the original vertices gather; a copy keeps its face's normal.
  for (size_t i = 0; i < mesh.positions.size(); ++i)
    mesh.normals[i] = sum[i] == Vec3(0.0) ? geometric[i] : glm::normalize(sum[i]);
}

void convert_mesh(const Node& primitive, const Mat4& transform, Context& context) {
  context.note_unknown_keys(
      primitive, {"name", "type", "transform", "emission", "power", "bsdf", "int_medium",
                  "ext_medium", "file", "smooth", "backface_culling", "recompute_normals"});
  const Node file = primitive.required("file");
  const std::string path = resolve(file, context);
  const bool smooth = primitive.boolean_or("smooth", false);
  const bool recompute = primitive.boolean_or("recompute_normals", false);
  if (primitive.boolean_or("backface_culling", false))
    context.note(child_pointer(primitive.pointer(), "backface_culling"),
                 "backface culling ignored: candela's triangles are hit from both sides");
  const double det = glm::determinant(Mat3(transform));
  if (!(std::abs(det) > 1e-12 * std::pow(glm::length(Vec3(transform[0])) + 1e-300, 3.0)))
    primitive.child("transform").fail("the mesh transform is singular (a zero scale)");

  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".obj") {
    if (!std::filesystem::exists(path))
      file.fail(fmt::format("mesh file '{}' not found (resolved to {})", file.string(), path));
    const auto material = material_for(primitive, primitive_emission(primitive, 0.0), context);
    if (primitive.has("power"))
      context.note(child_pointer(primitive.pointer(), "power"),
                   "power on an .obj mesh is not converted (its area is not known here)");
    if (!material) return;
    context.out.document["shapes"].push_back(
        Json{{"type", "obj"},
             {"file", path},
             {"material", *material},
             {"transform", {{"matrix", json_matrix_rows(transform)}}}});
    context.note(primitive.pointer(),
                 "an .obj mesh: read by candela's OBJ loader (its own "
                 "normals and uvs), not by Tungsten's geometry-only loader");
    return;
  }
  if (ext != ".wo3")
    file.fail(fmt::format("expected a .wo3 or .obj mesh file, found '{}'", file.string()));
  if (!std::filesystem::exists(path))
    file.fail(fmt::format("mesh file '{}' not found (resolved to {})", file.string(), path));
  Wo3Mesh mesh = read_wo3(path, scene_json::located(context.file, file.pointer(), ""));
  if (smooth && recompute) recompute_smooth_normals(mesh);
  bool use_normals = smooth;
  if (smooth)
    for (const Vec3& n : mesh.normals)
      if (!(glm::dot(n, n) > 0.0) || !std::isfinite(n.x + n.y + n.z)) use_normals = false;
  if (smooth && !use_normals)
    context.note(child_pointer(primitive.pointer(), "smooth"),
                 "the mesh has zero or invalid vertex normals: flat shading");

  // A mirroring transform flips Tungsten's front side (the transformed winding) but not
  // candela's (scene/transform.h keeps the front of the local normal), so the winding is
  // reversed here to keep Tungsten's.
  const bool reverse = det < 0.0;
  const auto bsdf = primitive.optional("bsdf");
  const int count = bsdf && bsdf->json().is_array() ? static_cast<int>(bsdf->json().size()) : 1;
  if (count == 0) bsdf->fail_expected("a bsdf or a non-empty array of bsdfs");
  const double area = world_area(mesh, transform);
  const auto emission = primitive_emission(primitive, area > 0.0 ? 1.0 / (kPi * area) : 0.0);
  for (int i = 0; i < count; ++i) {
    TriangleMeshShape part = submesh(mesh, i, count, use_normals, reverse);
    if (part.triangles.empty()) continue;
    round_to_float(part);
    std::string key = path;
    std::vector<std::string> variant;
    if (count > 1) variant.push_back(fmt::format("bsdf{}", i));
    if (!use_normals) variant.push_back("flat");
    if (use_normals && recompute) variant.push_back("recomputed");
    if (reverse) variant.push_back("reversed");
    if (!variant.empty()) key = fmt::format("{}#{}", path, scene_json::join(variant, ","));
    const std::optional<std::string> material =
        count > 1 ? material_for_value(bsdf->at(static_cast<size_t>(i)), primitive.pointer(),
                                       emission, context)
                  : material_for(primitive, emission, context);
    if (!material) {
      context.note(primitive.pointer(), "a 'forward' (index-matched, invisible) surface; skipped");
      continue;
    }
    context.out.meshes[key] = std::move(part);
    context.out.document["shapes"].push_back(
        Json{{"type", "ply"},
             {"file", key},
             {"material", *material},
             {"transform", {{"matrix", json_matrix_rows(transform)}}}});
  }
}

}  // namespace candela::tungsten
