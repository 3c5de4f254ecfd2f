// `ply` and `gltf` shapes (scene_json_meshfiles.h).
#include "candela/scene/scene_json_meshfiles.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "candela/core/error.h"
#include "candela/scene/importers/gltf_importer.h"
#include "candela/scene/importers/ply_reader.h"
#include "candela/scene/scene_json_parts.h"

namespace candela::scene_json {

namespace {

// Indices inside the mesh, normals and uvs one per position; normals made unit, or dropped with
// a warning when one of them has no direction (some exporters write zeros).
void check_mesh(const Node& shape, const Node& file, const std::string& path,
                TriangleMeshShape& mesh) {
  const int count = static_cast<int>(mesh.positions.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int c = 0; c < 3; ++c)
      if (mesh.triangles[t][c] < 0 || mesh.triangles[t][c] >= count)
        file.fail(fmt::format("{}: triangle {} names vertex {}, but the mesh has {} vertices", path,
                              t, mesh.triangles[t][c], count));
  if (!mesh.uvs.empty() && mesh.uvs.size() != mesh.positions.size())
    file.fail(fmt::format("{}: {} uvs for {} vertices", path, mesh.uvs.size(), count));
  if (mesh.normals.empty()) return;
  bool ok = mesh.normals.size() == mesh.positions.size();
  for (const Vec3& n : mesh.normals)
    ok = ok && glm::length(n) > 0.0 && std::isfinite(n.x + n.y + n.z);
  if (!ok) {
    shape.warn(
        fmt::format("{}: some vertex normals are zero or missing; the mesh is flat-shaded", path));
    mesh.normals.clear();
    return;
  }
  for (Vec3& n : mesh.normals) n = glm::normalize(n);
}

Vec3 transformed_direction(const Transform& t, const Vec3& d) {
  return glm::normalize(t.vector(d));
}

// The scene index of each GltfScene material: an existing one of the same name, else appended
// with its textures (and their images, shared by key with textures already in the scene).
std::vector<int> merge_materials(GltfScene& g, Scene& scene) {
  std::vector<int> texture_index(g.textures.size(), -1);
  const auto texture_of = [&](int t) {
    if (texture_index[t] >= 0) return texture_index[t];
    Texture texture = g.textures[t];
    const auto same =
        std::find_if(scene.textures.begin(), scene.textures.end(), [&](const Texture& s) {
          return s.type == Texture::Type::kImage && s.file == texture.file;
        });
    if (same != scene.textures.end()) {
      texture.image = same->image;
    } else {
      scene.texture_images.push_back(std::move(g.images[texture.image]));
      texture.image = static_cast<int>(scene.texture_images.size()) - 1;
    }
    scene.textures.push_back(texture);
    return texture_index[t] = static_cast<int>(scene.textures.size()) - 1;
  };
  const auto remap = [&](ColorParam& c) {
    if (c.textured()) c.texture = texture_of(c.texture);
  };
  std::vector<int> index;
  for (Material& m : g.materials) {
    const auto it = std::find_if(scene.materials.begin(), scene.materials.end(),
                                 [&](const Material& s) { return s.name == m.name; });
    if (it != scene.materials.end()) {
      index.push_back(static_cast<int>(it - scene.materials.begin()));
      continue;
    }
    if (auto* r = std::get_if<RoughMaterial>(&m.model)) remap(r->base);
    if (auto* d = std::get_if<DielectricMaterial>(&m.model)) remap(d->tint);
    scene.materials.push_back(m);
    index.push_back(static_cast<int>(scene.materials.size()) - 1);
  }
  return index;
}

}  // namespace

TriangleMeshShape read_ply_shape(const Node& shape) {
  const Node file = shape.required("file");
  const std::string name = file.nonempty_string();
  const std::string path = resolve_path(shape.context(), name);
  TriangleMeshShape mesh;
  const MeshTable* table = shape.context().meshes;
  // An importer's key is the name as it wrote it (absolute) or its normalised form.
  const auto in_table = [&](const std::string& key) {
    return table ? table->find(key) : MeshTable::const_iterator{};
  };
  auto it = in_table(name);
  if (table && it == table->end()) it = in_table(path);
  if (table && it != table->end()) {
    mesh = it->second;
  } else {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
      file.fail(fmt::format("PLY file not found: {} (\"{}\" relative to the scene file's folder)",
                            path, name));
    PlyMesh ply;
    try {
      ply = read_ply(path);
    } catch (const InputError& e) {
      file.fail(e.what());
    }
    if (ply.dropped_faces > 0)
      shape.warn(fmt::format("dropped {} faces of {} with fewer than 3 vertices or not simple",
                             ply.dropped_faces, path));
    mesh = std::move(ply.mesh);
  }
  mesh.face_materials.clear();
  mesh.material = 0;
  check_mesh(shape, file, path, mesh);
  return mesh;
}

void read_gltf_shape(const Node& shape, const std::optional<Transform>& transform,
                     std::optional<int> material, Scene& scene) {
  const Node file = shape.required("file");
  const std::string name = file.nonempty_string();
  const std::string path = resolve_path(shape.context(), name);
  GltfScene g;
  try {
    g = read_gltf(path);
  } catch (const InputError& e) {
    file.fail(e.what());
  }
  for (const std::string& note : g.notes) shape.warn(note);
  if (g.meshes.empty()) file.fail(fmt::format("{}: the glTF scene has no triangles", path));
  const Transform outer = transform.value_or(Transform{});
  const std::vector<int> materials = material ? std::vector<int>{} : merge_materials(g, scene);
  for (GltfMesh& m : g.meshes) {
    Shape out;
    out.type = "gltf";
    out.pointer = shape.pointer();
    m.mesh.material = material ? *material : materials[m.mesh.material];
    const Mat4 to_world = outer.matrix * m.to_world;
    if (const std::string problem = transform_problem(to_world); !problem.empty()) {
      // A node scaled to zero is glTF's way of hiding it: nothing to draw (a warning).
      if (problem.find("non-singular") == std::string::npos)
        file.fail(fmt::format("{}: a mesh's node transform: {}", path, problem));
      shape.warn(fmt::format("{}: a mesh whose node transform is singular is left out", path));
      continue;
    }
    transform_mesh(m.mesh, make_transform(to_world));
    out.geometry = std::move(m.mesh);
    scene.shapes.push_back(std::move(out));
  }
  for (Light& light : g.lights) {
    if (auto* p = std::get_if<PointLight>(&light)) p->position = outer.point(p->position);
    if (auto* s = std::get_if<SpotLight>(&light)) {
      s->position = outer.point(s->position);
      s->direction = transformed_direction(outer, s->direction);
    }
    if (auto* d = std::get_if<DirectionalLight>(&light))
      d->direction = transformed_direction(outer, d->direction);
    scene.lights.push_back(light);
  }
  std::optional<CameraDesc>* camera = shape.context().gltf_camera;
  if (g.camera && camera && !*camera) {
    CameraDesc c = *g.camera;
    c.up = outer.vector(c.up);
    c.look_at = outer.point(c.look_at);
    c.position = outer.point(c.position);
    *camera = c;
  }
}

}  // namespace candela::scene_json
