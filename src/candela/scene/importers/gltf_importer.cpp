// glTF 2.0 -> GltfScene (gltf_importer.h): load with tinygltf, walk the default scene's nodes,
// convert primitives, lights and the first camera. Materials: gltf_materials.cpp; accessors:
// gltf_accessors.cpp.
#include "candela/scene/importers/gltf_importer.h"

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "candela/core/error.h"
#include "candela/scene/importers/gltf_parts.h"
#include "candela/scene/scene_limits.h"
#include "candela/scene/triangulate.h"

namespace candela {

namespace {

using gltf::read_accessor;

struct Walk {
  const tinygltf::Model& model;
  const std::string& path;
  GltfScene& out;
  std::vector<int> material_cache;
  std::vector<bool> on_path;  // nodes on the way from the root: a cycle is an error
  std::size_t depth = 0;      // length of that way: visit() recurses once per level
};

// Node hierarchies deeper than this are refused: visit() recurses once per level (real files,
// skeletons included, nest a few dozen levels). 1024 overflowed the 8 MB stack under ASan, whose
// frames of visit() are several kB.
constexpr std::size_t kMaxNodeDepth = 256;

// The JSON text of a .gltf file, or the JSON chunk of a .glb (glTF 2.0 section 4.4: a 12-byte
// header, then chunk 0 = length, type "JSON", data), checked for its nesting depth before
// tinygltf parses it: tinygltf copies "extras" and "extensions" into tinygltf::Value recursively.
void check_gltf_json_depth(const std::string& path, bool binary) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  const std::string data = bytes.str();
  if (!binary) return limits::check_json_depth(data, path);
  if (data.size() < 20) return;  // tinygltf reports the short header
  uint32_t length = 0;
  std::memcpy(&length, data.data() + 12, sizeof length);
  limits::check_json_depth(std::string_view(data).substr(20, length), path);
}

// A node's local transform (specification section 3.5.3 "Transformations"): `matrix`
// (column-major) or T * R * S with the rotation a unit quaternion (x, y, z, w).
Mat4 local_matrix(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) {
    Mat4 m(1.0);
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m[c][r] = node.matrix[4 * c + r];
    return m;
  }
  Mat4 t(1.0), r(1.0), s(1.0);
  if (node.translation.size() == 3)
    t = glm::translate(Mat4(1.0),
                       Vec3(node.translation[0], node.translation[1], node.translation[2]));
  if (node.rotation.size() == 4)
    r = glm::mat4_cast(glm::normalize(
        glm::dquat(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2])));
  if (node.scale.size() == 3)
    s = glm::scale(Mat4(1.0), Vec3(node.scale[0], node.scale[1], node.scale[2]));
  return t * r * s;
}

bool usable(const Mat4& m) {
  return m[0][3] == 0.0 && m[1][3] == 0.0 && m[2][3] == 0.0 && m[3][3] == 1.0 &&
         std::abs(glm::determinant(Mat3(m))) > 1e-300;
}

// Triangle vertex indices of a primitive (specification section 3.7.2.1, "Topology types").
std::vector<glm::ivec3> primitive_triangles(const std::vector<uint32_t>& ids, int mode) {
  std::vector<glm::ivec3> tris;
  const auto id = [&](std::size_t i) { return static_cast<int>(ids[i]); };
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    for (std::size_t i = 0; i + 2 < ids.size(); i += 3)
      tris.emplace_back(id(i), id(i + 1), id(i + 2));
  } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
    for (std::size_t i = 0; i + 2 < ids.size(); ++i)
      tris.emplace_back(id(i), id(i + 1 + i % 2), id(i + 2 - i % 2));
  } else {  // TRIANGLE_FAN
    for (std::size_t i = 1; i + 1 < ids.size(); ++i) tris.emplace_back(id(i), id(i + 1), id(0));
  }
  return tris;
}

void add_primitive(Walk& w, int mesh_index, int p, const Mat4& world) {
  const tinygltf::Primitive& prim = w.model.meshes[mesh_index].primitives[p];
  const std::string name = fmt::format("/meshes/{}/primitives/{}", mesh_index, p);
  const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
  if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
      mode != TINYGLTF_MODE_TRIANGLE_FAN) {
    w.out.notes.push_back(fmt::format(
        "{}: {}: mode {} (points or lines) is not a surface; left out", w.path, name, mode));
    return;
  }
  const auto attribute = [&](const char* key) {
    const auto it = prim.attributes.find(key);
    return it == prim.attributes.end() ? -1 : it->second;
  };
  if (attribute("POSITION") < 0)
    throw InputError(fmt::format("{}: {}: no POSITION attribute", w.path, name));
  GltfMesh out;
  out.name = name;
  out.to_world = world;
  TriangleMeshShape& mesh = out.mesh;
  const std::vector<double> xyz =
      read_accessor(w.model, attribute("POSITION"), 3, w.path, name + " POSITION");
  const std::size_t count = xyz.size() / 3;
  for (std::size_t i = 0; i < count; ++i)
    mesh.positions.emplace_back(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
  if (attribute("NORMAL") >= 0) {
    const std::vector<double> n =
        read_accessor(w.model, attribute("NORMAL"), 3, w.path, name + " NORMAL");
    bool ok = n.size() == xyz.size();
    for (std::size_t i = 0; ok && i < count; ++i) {
      const Vec3 v(n[3 * i], n[3 * i + 1], n[3 * i + 2]);
      ok = glm::length(v) > 0.0 && std::isfinite(glm::length(v));
      mesh.normals.push_back(ok ? glm::normalize(v) : Vec3(0.0));
    }
    if (!ok) {
      mesh.normals.clear();
      w.out.notes.push_back(
          fmt::format("{}: {}: NORMAL has zero or missing normals; flat shading", w.path, name));
    }
  }
  if (attribute("TEXCOORD_0") >= 0) {
    const std::vector<double> uv =
        read_accessor(w.model, attribute("TEXCOORD_0"), 2, w.path, name + " TEXCOORD_0");
    if (uv.size() == 2 * count)
      for (std::size_t i = 0; i < count; ++i) mesh.uvs.emplace_back(uv[2 * i], 1.0 - uv[2 * i + 1]);
  }
  std::vector<uint32_t> ids;
  if (prim.indices >= 0) {
    for (const double v : read_accessor(w.model, prim.indices, 1, w.path, name + " indices")) {
      if (!(v >= 0.0 && v < static_cast<double>(count)))
        throw InputError(
            fmt::format("{}: {}: index {} is outside the {} vertices", w.path, name, v, count));
      ids.push_back(static_cast<uint32_t>(v));
    }
  } else {
    for (std::size_t i = 0; i < count; ++i) ids.push_back(static_cast<uint32_t>(i));
  }
  std::size_t dropped = 0;
  for (const glm::ivec3& t : primitive_triangles(ids, mode)) {
    if (is_degenerate_triangle(mesh.positions[t.x], mesh.positions[t.y], mesh.positions[t.z]))
      ++dropped;
    else
      mesh.triangles.push_back(t);
  }
  if (dropped > 0)
    w.out.notes.push_back(
        fmt::format("{}: {}: {} triangles with zero area left out", w.path, name, dropped));
  if (mesh.triangles.empty()) return;
  mesh.material = gltf::convert_material(w.model, prim.material, w.path, w.material_cache, w.out);
  w.out.meshes.push_back(std::move(out));
}

// KHR_lights_punctual (Khronos extension specification): lights shine along the node's -Z;
// colour x intensity is passed through as candela's intensity (docs/IMPORT.md).
void add_light(Walk& w, int index, const Mat4& world) {
  const std::string where = fmt::format("/extensions/KHR_lights_punctual/lights/{}", index);
  if (index < 0 || index >= static_cast<int>(w.model.lights.size()))
    throw InputError(fmt::format("{}: {} does not exist", w.path, where));
  const tinygltf::Light& l = w.model.lights[index];
  Color colour(1.0);
  for (int c = 0; c < 3 && c < static_cast<int>(l.color.size()); ++c)
    colour[c] = std::max(l.color[c], 0.0);
  const Color intensity = colour * std::max(l.intensity, 0.0);
  const Vec3 position(world[3]);
  const Vec3 direction = glm::normalize(Mat3(world) * Vec3(0.0, 0.0, -1.0));
  if (l.range > 0.0)
    w.out.notes.push_back(
        fmt::format("{}: {}: range {} is ignored (candela's lights reach "
                    "everywhere, with inverse-square falloff)",
                    w.path, where, l.range));
  if (l.type == "point") {
    PointLight p;
    p.position = position;
    p.intensity = p.specular = intensity;
    w.out.lights.push_back(p);
  } else if (l.type == "spot") {
    // The extension's cone: full intensity inside innerConeAngle, falling as the square of a
    // linear ramp in cos(angle) to 0 at outerConeAngle. candela's (OpenGL's) spot is cos^e
    // inside a hard cutoff: cutoff = outer angle, e chosen so that both agree halfway.
    const double outer = std::clamp(l.spot.outerConeAngle, 0.0, kPi / 2.0);
    const double inner = std::clamp(l.spot.innerConeAngle, 0.0, outer);
    SpotLight s;
    s.position = position;
    s.direction = direction;
    s.intensity = s.specular = intensity;
    s.cutoff_deg = outer * 180.0 / kPi;
    const double mid = 0.5 * (inner + outer);
    if (outer - inner > 1e-9 && mid > 0.0) {
      const double ramp = (std::cos(mid) - std::cos(outer)) / (std::cos(inner) - std::cos(outer));
      s.exponent = std::log(ramp * ramp) / std::log(std::cos(mid));
    }
    w.out.notes.push_back(
        fmt::format("{}: {}: spot cone inner {:.4g} / outer {:.4g} rad mapped to "
                    "cutoff {:.4g} degrees, exponent {:.4g}",
                    w.path, where, inner, outer, s.cutoff_deg, s.exponent));
    w.out.lights.push_back(s);
  } else if (l.type == "directional") {
    DirectionalLight d;
    d.direction = direction;
    d.intensity = d.specular = intensity;
    w.out.lights.push_back(d);
  } else {
    throw InputError(
        fmt::format("{}: {}: unknown light type '{}'; valid types: point, spot, "
                    "directional",
                    w.path, where, l.type));
  }
}

// A camera looks along its node's -Z with +Y up (specification section 3.10.1).
void set_camera(Walk& w, int index, const Mat4& world) {
  if (index < 0 || index >= static_cast<int>(w.model.cameras.size()))
    throw InputError(fmt::format("{}: camera {} does not exist", w.path, index));
  const tinygltf::Camera& c = w.model.cameras[index];
  CameraDesc camera;
  camera.position = Vec3(world[3]);
  camera.look_at = camera.position + glm::normalize(Mat3(world) * Vec3(0.0, 0.0, -1.0));
  camera.up = Mat3(world) * Vec3(0.0, 1.0, 0.0);
  double aspect = 0.0;
  if (c.type == "orthographic") {
    camera.type = CameraDesc::Type::kOrthographic;
    camera.ortho_height = 2.0 * std::abs(c.orthographic.ymag);
    if (c.orthographic.ymag != 0.0) aspect = std::abs(c.orthographic.xmag / c.orthographic.ymag);
  } else {
    if (!(c.perspective.yfov > 0.0 && c.perspective.yfov < kPi))
      throw InputError(fmt::format("{}: /cameras/{}: yfov {} is not in (0, pi)", w.path, index,
                                   c.perspective.yfov));
    camera.fov_deg = c.perspective.yfov * 180.0 / kPi;
    aspect = c.perspective.aspectRatio;
  }
  // The image is 512 pixels high (candela's default), as wide as the aspect ratio says.
  if (aspect > 0.0)
    camera.width = std::max(1, static_cast<int>(std::lround(camera.height * aspect)));
  w.out.camera = camera;
}

void visit(Walk& w, int index, const Mat4& parent) {
  if (index < 0 || index >= static_cast<int>(w.model.nodes.size()))
    throw InputError(fmt::format("{}: node {} does not exist (the file has {})", w.path, index,
                                 w.model.nodes.size()));
  if (w.on_path[index])
    throw InputError(fmt::format("{}: /nodes/{} is its own ancestor (a cycle)", w.path, index));
  if (++w.depth > kMaxNodeDepth)
    throw InputError(fmt::format("{}: /nodes/{}: the node hierarchy is deeper than {} levels",
                                 w.path, index, kMaxNodeDepth));
  w.on_path[index] = true;
  const tinygltf::Node& node = w.model.nodes[index];
  const Mat4 world = parent * local_matrix(node);
  const bool ok = usable(world);
  if (!ok && (node.mesh >= 0 || node.camera >= 0 || !node.extensions.empty()))
    w.out.notes.push_back(
        fmt::format("{}: /nodes/{}: its global transform is singular (a zero "
                    "scale) or not affine; what it holds is left out",
                    w.path, index));
  if (ok && node.mesh >= 0) {
    if (node.mesh >= static_cast<int>(w.model.meshes.size()))
      throw InputError(
          fmt::format("{}: /nodes/{}: mesh {} does not exist", w.path, index, node.mesh));
    if (node.skin >= 0 || !w.model.meshes[node.mesh].weights.empty())
      w.out.notes.push_back(
          fmt::format("{}: /nodes/{}: skin and morph targets are ignored (the "
                      "rest pose is used)",
                      w.path, index));
    for (std::size_t p = 0; p < w.model.meshes[node.mesh].primitives.size(); ++p)
      add_primitive(w, node.mesh, static_cast<int>(p), world);
  }
  if (ok && node.camera >= 0 && !w.out.camera) set_camera(w, node.camera, world);
  const auto light = node.extensions.find("KHR_lights_punctual");
  if (ok && light != node.extensions.end() && light->second.Has("light"))
    add_light(w, light->second.Get("light").GetNumberAsInt(), world);
  for (const int child : node.children) visit(w, child, world);
  w.on_path[index] = false;
  --w.depth;
}

}  // namespace

GltfScene read_gltf(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(fmt::format("{}: glTF file not found", path));
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string error, warning;
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  check_gltf_json_depth(path, ext == ".glb");
  const bool ok = ext == ".glb" ? loader.LoadBinaryFromFile(&model, &error, &warning, path)
                                : loader.LoadASCIIFromFile(&model, &error, &warning, path);
  if (!ok) {
    std::string reason = error.empty() ? warning : error;
    std::replace(reason.begin(), reason.end(), '\n', ' ');
    while (!reason.empty() && reason.back() == ' ') reason.pop_back();
    throw InputError(fmt::format("{}: invalid glTF file: {}", path, reason));
  }
  GltfScene out;
  for (const std::string& required : model.extensionsRequired)
    if (required != "KHR_lights_punctual" && required != "KHR_materials_emissive_strength" &&
        required != "KHR_materials_transmission" && required != "KHR_materials_ior")
      out.notes.push_back(
          fmt::format("{}: required extension {} is not supported; the file is "
                      "read without it",
                      path, required));
  if (model.scenes.empty()) throw InputError(fmt::format("{}: glTF file has no scenes", path));
  const int scene = model.defaultScene >= 0 ? model.defaultScene : 0;
  if (scene >= static_cast<int>(model.scenes.size()))
    throw InputError(fmt::format("{}: the default scene {} does not exist", path, scene));
  Walk walk{model, path, out, {}, std::vector<bool>(model.nodes.size(), false), 0};
  for (const int root : model.scenes[scene].nodes) visit(walk, root, Mat4(1.0));
  return out;
}

}  // namespace candela
