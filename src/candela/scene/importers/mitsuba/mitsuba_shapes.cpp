// Mitsuba 3 shapes -> candela shapes (docs/SCENE_FORMAT.md section 7): obj and ply files keep
// their file, serialized meshes are read into ImportedScene::meshes, and the built-in shapes are
// built as Mitsuba 3 builds them (src/shapes/rectangle.cpp, cube.cpp, disk.cpp, sphere.cpp).
#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "candela/scene/importers/mitsuba/mitsuba_parts.h"
#include "candela/scene/transform.h"

namespace candela::mitsuba {

namespace {

constexpr const char* kShapeTypes = "obj, ply, serialized, rectangle, cube, sphere, disk";
constexpr int kDiskSegments = 64;

// Mitsuba's flip_normals turns the faces around (mesh.cpp pack: indices (2, 1, 0), normals
// negated).
void flip(TriangleMeshShape& mesh) {
  for (glm::ivec3& t : mesh.triangles) std::swap(t[0], t[2]);
  for (Vec3& n : mesh.normals) n = -n;
}

Json mesh_json(const TriangleMeshShape& mesh) {
  Json positions = Json::array(), indices = Json::array(), uvs = Json::array();
  for (const Vec3& p : mesh.positions) positions.push_back(Json::array({p.x, p.y, p.z}));
  for (const glm::ivec3& t : mesh.triangles) indices.push_back(Json::array({t.x, t.y, t.z}));
  for (const Vec2& uv : mesh.uvs) uvs.push_back(Json::array({uv.x, uv.y}));
  Json shape = {{"type", "mesh"}, {"positions", positions}, {"indices", indices}};
  if (!mesh.uvs.empty()) shape["uvs"] = uvs;
  return shape;
}

// Candela's t = 1 - Mitsuba's v on every mesh built here (see mitsuba_materials.cpp).
void add_vertex(TriangleMeshShape& mesh, const Vec3& p, double u, double v) {
  mesh.positions.push_back(p);
  mesh.uvs.emplace_back(u, 1.0 - v);
}

// rectangle.cpp: [-1, 1]^2 in z = 0, normal +z, uv = (x, y) / 2 + 1/2, faces {1,2,0}, {1,3,2}.
TriangleMeshShape rectangle() {
  TriangleMeshShape mesh;
  add_vertex(mesh, Vec3(-1, -1, 0), 0, 0);
  add_vertex(mesh, Vec3(1, -1, 0), 1, 0);
  add_vertex(mesh, Vec3(-1, 1, 0), 0, 1);
  add_vertex(mesh, Vec3(1, 1, 0), 1, 1);
  mesh.triangles = {{1, 2, 0}, {1, 3, 2}};
  return mesh;
}

// cube.cpp: 24 vertices, four per side; corner c at (+-1, +-1, +-1) with bit k of c the sign of
// axis k; the two triangles of side s are {4s, 4s+1, 4s+2} and {4s+3, 4s, 4s+2}.
TriangleMeshShape cube() {
  static const int kCorner[24] = {1, 5, 4, 0, 3, 2, 6, 7, 1, 3, 7, 5,
                                  5, 7, 6, 4, 4, 6, 2, 0, 3, 1, 0, 2};
  static const double kUv[4][2] = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
  TriangleMeshShape mesh;
  for (int s = 0; s < 6; ++s) {
    for (int k = 0; k < 4; ++k) {
      const int c = kCorner[4 * s + k];
      add_vertex(mesh, Vec3(c & 1 ? 1 : -1, c & 2 ? 1 : -1, c & 4 ? 1 : -1), kUv[k][0], kUv[k][1]);
    }
    mesh.triangles.push_back({4 * s, 4 * s + 1, 4 * s + 2});
    mesh.triangles.push_back({4 * s + 3, 4 * s, 4 * s + 2});
  }
  return mesh;
}

// disk.cpp: the unit disk in z = 0, normal +z, uv = (r, phi / 2 pi). Triangulated as a fan of
// kDiskSegments triangles whose outer radius keeps the disk's area pi (so an emitter keeps its
// power); each triangle has its own centre vertex so that the uv seam at phi = 0 is kept.
TriangleMeshShape disk() {
  const int n = kDiskSegments;
  const double step = 2.0 * kPi / n;
  const double r = std::sqrt(2.0 * kPi / (n * std::sin(step)));
  TriangleMeshShape mesh;
  for (int i = 0; i <= n; ++i)
    add_vertex(mesh, Vec3(r * std::cos(i * step), r * std::sin(i * step), 0), 1.0, double(i) / n);
  for (int i = 0; i < n; ++i) {
    add_vertex(mesh, Vec3(0.0), 0.0, (i + 0.5) / n);
    mesh.triangles.push_back({n + 1 + i, i, i + 1});
  }
  round_to_float(mesh);
  return mesh;
}

bool is_similarity(const Mat4& m) {
  return similarity_scale(m).has_value();
}

std::string shape_material(Context& c, Props& p, pugi::xml_node shape, int index) {
  const std::vector<pugi::xml_node> bsdfs = p.children("bsdf");
  if (bsdfs.size() > 1) c.fail(bsdfs[1], "a shape has at most one <bsdf>");
  std::string material = bsdfs.empty() ? default_material(c) : convert_bsdf(c, bsdfs.front());
  for (pugi::xml_node emitter : p.children("emitter")) {
    Props e(c, emitter);
    if (e.type() != "area")
      c.fail(emitter,
             fmt::format("an emitter inside a shape must be of type 'area', found '{}'", e.type()));
    if (e.object("radiance"))
      c.fail(e.node("radiance"), "a textured area emitter radiance is not supported");
    const Color radiance = e.colour("radiance", Color(1.0));
    e.report_unused();
    material = emissive_material(c, material, radiance);
  }
  (void)shape;
  (void)index;
  return material;
}

}  // namespace

void convert_shape(Context& c, pugi::xml_node shape, int index) {
  Props p(c, shape);
  const std::string& type = p.type();
  if (type.empty()) c.fail(shape, fmt::format("<shape> needs a type; supported: {}", kShapeTypes));
  const Mat4 to_world = p.transform("to_world");
  const bool flip_normals = p.boolean("flip_normals", false);
  for (const char* medium : {"interior", "exterior"})
    if (p.has(medium)) c.fail(p.node(medium), "participating media are not supported");
  Json out;
  bool has_transform = true;
  if (type == "obj" || type == "ply") {
    const std::string file = p.string("filename", "");
    if (file.empty()) c.fail(shape, fmt::format("<shape type=\"{}\"> needs a 'filename'", type));
    const std::string path = c.absolute_path(shape, file);
    if (!std::filesystem::exists(path))
      c.fail(p.node("filename"),
             fmt::format("mesh file '{}' not found (resolved to {})", file, path));
    out = {{"type", type}, {"file", path}};
    if (flip_normals)
      c.note(shape,
             "flip_normals on an obj/ply file is not supported: emission and dielectrics "
             "keep the file's winding (reflection is two-sided either way)");
    if (p.boolean("face_normals", false))
      c.note(shape, "face_normals: candela uses the file's vertex normals where it has them");
    const bool flip_tex = p.boolean("flip_tex_coords", type == "obj");
    if (flip_tex != (type == "obj"))
      c.note(shape, "flip_tex_coords differs from the default: textures are mirrored vertically");
    if (type == "ply")
      c.note(shape,
             "ply: textures may appear mirrored vertically (Mitsuba reads ply uvs without flipping "
             "them)");
  } else if (type == "serialized") {
    const std::string file = p.string("filename", "");
    if (file.empty()) c.fail(shape, "<shape type=\"serialized\"> needs a 'filename'");
    const std::string path = c.absolute_path(shape, file);
    const int shape_index = p.integer("shape_index", 0);
    TriangleMeshShape mesh = read_serialized(path, shape_index, c.where(p.node("filename")));
    if (p.boolean("face_normals", false)) mesh.normals.clear();
    if (flip_normals) flip(mesh);
    // The key names the mesh as `candela convert` will write it: beside the .serialized file.
    const std::filesystem::path fp(path);
    const std::string key =
        (fp.parent_path() / fmt::format("{}_{}{}.ply", fp.stem().string(), shape_index,
                                        flip_normals ? "_flipped" : ""))
            .string();
    c.out.meshes[key] = std::move(mesh);
    out = {{"type", "ply"}, {"file", key}};
  } else if (type == "rectangle" || type == "cube" || type == "disk") {
    TriangleMeshShape mesh = type == "rectangle" ? rectangle() : type == "cube" ? cube() : disk();
    if (flip_normals) flip(mesh);
    out = mesh_json(mesh);
    if (type == "disk")
      c.note(shape, fmt::format("disk: triangulated into {} triangles of the same total area",
                                kDiskSegments));
  } else if (type == "sphere") {
    // sphere.cpp: to_world * translate(center) * scale(radius); radius = |M (1, 0, 0)|.
    const Vec3 center = p.point("center", Vec3(0.0));
    const double radius = p.number("radius", 1.0);
    const Mat4 m = to_world * translation_matrix(center) * scale_matrix(Vec3(radius));
    if (!is_similarity(m))
      c.note(shape,
             "sphere: to_world is not a similarity; the radius is |to_world (r, 0, 0)| "
             "as in Mitsuba, the sphere stays round");
    const Vec3 world_center(m[3]);
    const double world_radius = glm::length(Vec3(m[0]));
    if (!(world_radius > 0.0)) c.fail(shape, "sphere: radius must be > 0");
    out = {{"type", "sphere"},
           {"center", Json::array({world_center.x, world_center.y, world_center.z})},
           {"radius", world_radius}};
    if (flip_normals)
      c.note(shape, "flip_normals on a sphere is not supported: its front stays the outside");
    has_transform = false;
  } else {
    c.fail(shape, fmt::format("unknown shape type '{}'; supported: {}", type, kShapeTypes));
  }
  out["material"] = shape_material(c, p, shape, index);
  if (has_transform && to_world != Mat4(1.0))
    out["transform"] = {{"matrix", matrix_json(to_world)}};
  p.report_unused();
  c.out.document["shapes"].push_back(out);
}

}  // namespace candela::mitsuba
