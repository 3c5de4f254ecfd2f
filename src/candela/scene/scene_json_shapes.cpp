// "shapes" of DESIGN.md section 2: sphere, quad, polygon, mesh, obj, each with a material and an
// optional transform (scene/transform.h). Everything but spheres becomes a triangle mesh here.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "candela/core/error.h"
#include "candela/scene/importers/obj_importer.h"
#include "candela/scene/scene_json_meshfiles.h"
#include "candela/scene/scene_json_parts.h"
#include "candela/scene/transform.h"
#include "candela/scene/triangulate.h"

namespace candela::scene_json {

namespace {

const std::vector<std::string> kShapeTypes = {"sphere", "quad", "polygon", "mesh",
                                              "obj",    "ply",  "gltf"};
// The types a "shapes" entry may have: the shape types, and instances of objects
// (scene_json_instances.cpp; not inside objects).
const std::vector<std::string> kShapeEntryTypes = {"sphere", "quad", "polygon", "mesh",
                                                   "obj",    "ply",  "gltf",    "instance"};

std::vector<std::string> shape_keys(const std::string& type) {
  std::vector<std::string> keys = {"type"};
  if (type == "sphere") keys.insert(keys.end(), {"center", "radius"});
  if (type == "quad" || type == "polygon") keys.insert(keys.end(), {"vertices"});
  if (type == "mesh") keys.insert(keys.end(), {"positions", "indices", "normals", "uvs"});
  if (type == "obj" || type == "ply" || type == "gltf") keys.insert(keys.end(), {"file"});
  keys.insert(keys.end(), {"material", "transform"});
  if (type != "gltf") keys.insert(keys.end(), {"interior", "exterior"});
  return keys;
}

// ---------------------------------------------------------------------------------------------
// transform: {scale, rotate, translate} or {matrix}.
Vec3 read_scale(const Node& node) {
  const char* expected = "a non-zero number or an array of 3 non-zero numbers";
  Vec3 s(1.0);
  if (node.json().is_number())
    s = Vec3(node.number());
  else if (node.json().is_array())
    s = node.vec3();
  else
    node.fail_expected(expected);
  if (s.x == 0.0 || s.y == 0.0 || s.z == 0.0) node.fail_expected(expected);
  return s;
}

Mat4 read_matrix(const Node& node) {
  const char* expected = "a 4x4 matrix: 4 rows of 4 numbers, or 16 numbers, row-major";
  const std::size_t size = node.expect_array(expected);
  double rows[4][4];
  if (size == 16) {
    for (int i = 0; i < 16; ++i) rows[i / 4][i % 4] = node.at(i).number();
  } else if (size == 4) {
    for (int r = 0; r < 4; ++r) {
      const Node row = node.at(r);
      if (!row.json().is_array() || row.json().size() != 4) row.fail_expected("a row of 4 numbers");
      for (int c = 0; c < 4; ++c) rows[r][c] = row.at(c).number();
    }
  } else {
    node.fail(fmt::format("expected {}, found an array of {}", expected, size));
  }
  if (rows[3][0] != 0.0 || rows[3][1] != 0.0 || rows[3][2] != 0.0 || rows[3][3] != 1.0)
    node.fail(
        fmt::format("expected an affine matrix, whose last row is [0, 0, 0, 1], found "
                    "[{}, {}, {}, {}]",
                    rows[3][0], rows[3][1], rows[3][2], rows[3][3]));
  const Mat4 m = matrix_from_rows(rows);
  const std::string problem = transform_problem(m);
  if (problem.find("non-singular") != std::string::npos)
    node.fail_expected("an invertible matrix (its upper-left 3x3 has determinant 0)");
  if (!problem.empty()) node.fail(problem);
  return m;
}

Transform read_transform(const Node& node) {
  node.check_keys({"scale", "rotate", "translate", "matrix"});
  if (node.has("matrix")) {
    for (const char* other : {"scale", "rotate", "translate"})
      if (node.has(other))
        node.child(other).fail("'matrix' excludes 'scale', 'rotate' and 'translate'");
    return make_transform(read_matrix(node.child("matrix")));
  }
  const Vec3 scale = node.has("scale") ? read_scale(node.child("scale")) : Vec3(1.0);
  Vec3 axis(0.0, 1.0, 0.0);
  double degrees = 0.0;
  if (const auto rotate = node.optional("rotate")) {
    const char* expected = "[axis_x, axis_y, axis_z, degrees]";
    if (!rotate->json().is_array()) rotate->fail_expected(expected);
    if (rotate->json().size() != 4)
      rotate->fail(
          fmt::format("expected {}, found an array of {}", expected, rotate->json().size()));
    for (int i = 0; i < 3; ++i) axis[i] = rotate->at(i).number();
    degrees = rotate->at(3).number();
    if (!(glm::length(axis) > 0.0)) rotate->fail_expected("a non-zero rotation axis");
  }
  const Vec3 translate = node.vec3_or("translate", Vec3(0.0));
  const Mat4 m = compose_srt(scale, axis, degrees, translate);
  // Each factor is fine alone yet the product may not be: scale 1e-300 has determinant 1e-900.
  const std::string problem = transform_problem(m);
  if (!problem.empty()) node.fail(problem);
  return make_transform(m);
}

// ---------------------------------------------------------------------------------------------
int find_material(const Node& node, const Scene& scene, int file_material_count) {
  const std::string name = node.string();
  std::vector<std::string> names;
  for (int i = 0; i < file_material_count; ++i) {
    if (scene.materials[i].name == name) return i;
    names.push_back(scene.materials[i].name);
  }
  if (names.empty())
    node.fail(fmt::format("unknown material '{}'; the scene defines no \"materials\"", name));
  node.fail(fmt::format("unknown material '{}'; {}defined materials: {}", name,
                        did_you_mean(name, names), join(names)));
}

std::vector<Vec3> read_points(const Node& node, std::string_view what) {
  const std::size_t count = node.expect_array(what);
  std::vector<Vec3> points(count);
  for (std::size_t i = 0; i < count; ++i) points[i] = node.at(i).vec3();
  return points;
}

// Texture coordinates of a polygon (docs/SCENE_FORMAT.md, "Texture coordinates"): its vertices
// in the plane's basis s = the unit first edge v0 -> v1, t = n x s (right-handed with the front
// normal n, so the polygon is counter-clockwise in (u, v) as seen from its front), each
// coordinate mapped linearly onto [0, 1] over the polygon's extent along it.
std::vector<Vec2> polygon_uvs(const std::vector<Vec3>& points, const Vec3& normal) {
  const Vec3 s = glm::normalize(points[1] - points[0]);
  const Vec3 t = glm::cross(normal, s);
  std::vector<Vec2> st(points.size());
  Vec2 lo(kInfinity), hi(-kInfinity);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3 d = points[i] - points[0];
    st[i] = Vec2(glm::dot(d, s), glm::dot(d, t));
    lo = glm::min(lo, st[i]);
    hi = glm::max(hi, st[i]);
  }
  // A polygon that triangulated has a non-zero extent along both axes of its plane.
  for (Vec2& p : st) p = (p - lo) / (hi - lo);
  return st;
}

TriangleMeshShape read_polygon(const Node& shape, bool quad) {
  const Node vertices = shape.required("vertices");
  const std::vector<Vec3> points =
      read_points(vertices, quad ? "an array of 4 points" : "an array of at least 3 points");
  if (quad && points.size() != 4)
    vertices.fail(
        fmt::format("expected an array of 4 points, found an array of {}", points.size()));
  if (!quad && points.size() < 3)
    vertices.fail(
        fmt::format("expected an array of at least 3 points, found an array of {}", points.size()));
  // Non-planar polygons are triangulated in their best-fit plane with one warning (measured data
  // such as the Cornell box's walls, and the peers' files, are not exactly flat).
  const TriangulateOptions options{.require_planar = false};
  const Triangulation t =
      quad ? triangulate_quad(points, options) : triangulate_polygon(points, options);
  if (!t.ok()) vertices.fail(t.error);
  if (!t.planar(options.planar_tolerance))
    shape.warn(fmt::format(
        "{} is not planar (max distance from its best-fit plane {:.3g} = {:.3g} % of its size); "
        "triangulated",
        quad ? "quad" : "polygon", t.plane_distance, 100.0 * t.plane_distance / t.size));
  TriangleMeshShape mesh;
  mesh.positions = points;
  mesh.triangles = t.triangles;
  mesh.uvs = quad ? std::vector<Vec2>{{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}}
                  : polygon_uvs(points, t.normal);
  return mesh;
}

// Drops zero-area triangles with one warning for the shape; an error if none is left.
void drop_degenerate(const Node& shape, TriangleMeshShape& mesh, const Node& where) {
  std::size_t kept = 0;
  const std::size_t total = mesh.triangles.size();
  for (std::size_t i = 0; i < total; ++i) {
    const glm::ivec3 t = mesh.triangles[i];
    if (is_degenerate_triangle(mesh.positions[t.x], mesh.positions[t.y], mesh.positions[t.z]))
      continue;
    mesh.triangles[kept] = t;
    if (!mesh.face_materials.empty()) mesh.face_materials[kept] = mesh.face_materials[i];
    ++kept;
  }
  if (kept == 0) where.fail("every triangle has zero area");
  if (kept < total)
    shape.warn(fmt::format("dropped {} of {} triangles with zero area", total - kept, total));
  mesh.triangles.resize(kept);
  if (!mesh.face_materials.empty()) mesh.face_materials.resize(kept);
}

TriangleMeshShape read_mesh(const Node& shape) {
  TriangleMeshShape mesh;
  const Node positions = shape.required("positions");
  mesh.positions = read_points(positions, "an array of points");
  if (mesh.positions.empty()) positions.fail_expected("a non-empty array of points");
  const int count = static_cast<int>(mesh.positions.size());

  const Node indices = shape.required("indices");
  const std::size_t triangles = indices.expect_array("an array of [i, j, k] index triples");
  if (triangles == 0) indices.fail_expected("a non-empty array of [i, j, k] index triples");
  for (std::size_t t = 0; t < triangles; ++t) {
    const Node tri = indices.at(t);
    if (!tri.json().is_array()) tri.fail_expected("an array of 3 integers");
    if (tri.json().size() != 3)
      tri.fail(
          fmt::format("expected an array of 3 integers, found an array of {}", tri.json().size()));
    glm::ivec3 ids;
    for (int c = 0; c < 3; ++c) ids[c] = static_cast<int>(tri.at(c).integer(0, count - 1));
    mesh.triangles.push_back(ids);
  }
  auto expect_per_vertex = [&](const Node& node, const char* what) {
    const std::size_t n = node.expect_array(fmt::format("an array of {} {}", count, what));
    if (n != mesh.positions.size())
      node.fail(fmt::format("expected an array of {} {} (one per position), found an array of {}",
                            count, what, n));
  };
  if (const auto normals = shape.optional("normals")) {
    expect_per_vertex(*normals, "normals");
    for (int i = 0; i < count; ++i) {
      const Node n = normals->at(i);
      const Vec3 v = n.vec3();
      if (!(glm::length(v) > 0.0)) n.fail_expected("a non-zero normal");
      mesh.normals.push_back(glm::normalize(v));
    }
  }
  if (const auto uvs = shape.optional("uvs")) {
    expect_per_vertex(*uvs, "uvs");
    for (int i = 0; i < count; ++i) mesh.uvs.push_back(uvs->at(i).vec2());
  }
  drop_degenerate(shape, mesh, indices);
  return mesh;
}

// The OBJ's MTL materials become scene materials named "<stem>/<name>"; one already in the scene
// under that name (defined in the file, or by an earlier obj shape) is used instead.
void assign_mtl_materials(const Node& shape, const ObjMesh& obj, const std::string& path,
                          TriangleMeshShape& mesh, Scene& scene) {
  const std::size_t missing =
      std::count(mesh.face_materials.begin(), mesh.face_materials.end(), -1);
  if (missing > 0)
    shape.fail(
        fmt::format("missing required key 'material': {} of the {} triangles of {} have no "
                    "MTL material",
                    missing, mesh.face_materials.size(), path));
  std::vector<int> scene_index(obj.materials.size(), -1);
  for (int& m : mesh.face_materials) {
    if (scene_index[m] < 0) {
      const Material& mtl = obj.materials[m];
      auto it = std::find_if(scene.materials.begin(), scene.materials.end(),
                             [&](const Material& s) { return s.name == mtl.name; });
      if (it == scene.materials.end()) it = scene.materials.insert(scene.materials.end(), mtl);
      scene_index[m] = static_cast<int>(it - scene.materials.begin());
    }
    m = scene_index[m];
  }
  mesh.material = mesh.face_materials.front();
  if (std::all_of(mesh.face_materials.begin(), mesh.face_materials.end(),
                  [&](int m) { return m == mesh.material; }))
    mesh.face_materials.clear();
}

TriangleMeshShape read_obj(const Node& shape, Scene& scene, int file_material_count) {
  const Node file = shape.required("file");
  const std::string name = file.nonempty_string();
  const std::string path = resolve_path(shape.context(), name);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    file.fail(fmt::format("OBJ file not found: {} (\"{}\" relative to the scene file's folder)",
                          path, name));
  ObjMesh obj;
  try {
    obj = load_obj(path);
  } catch (const InputError& e) {
    file.fail(e.what());
  }
  if (obj.mesh.triangles.empty())
    file.fail(fmt::format("{} has no faces with a non-zero area", path));
  if (obj.dropped_faces > 0)
    shape.warn(fmt::format("dropped {} faces of {} with zero area or not simple", obj.dropped_faces,
                           path));
  TriangleMeshShape mesh = std::move(obj.mesh);
  if (const auto material = shape.optional("material")) {
    mesh.material = find_material(*material, scene, file_material_count);
    mesh.face_materials.clear();
  } else {
    assign_mtl_materials(shape, obj, path, mesh, scene);
  }
  return mesh;
}

}  // namespace

std::string resolve_path(const FileContext& context, const std::string& name) {
  const std::filesystem::path p(name);
  return (p.is_absolute() ? p : context.folder / p).lexically_normal().string();
}

Transform read_shape_transform(const Node& node) {
  return read_transform(node);
}

void read_shapes(const Node& node, Scene& scene, int file_material_count) {
  const std::size_t count = node.expect_array("an array of shapes");
  for (std::size_t i = 0; i < count; ++i) {
    const Node shape = node.at(i);
    if (!shape.json().is_object()) shape.fail_expected("a shape: an object with a \"type\"");
    if (!shape.has("type"))
      shape.fail(
          fmt::format("missing required key 'type'; valid types: {}", join(kShapeEntryTypes)));
    const std::string type = shape.child("type").choice(kShapeEntryTypes, "shape type");
    if (type == "instance") {  // scene_json_instances.cpp
      read_instance(shape, scene);
      continue;
    }
    shape.check_keys(shape_keys(type));
    const std::optional<Transform> transform =
        shape.has("transform") ? std::optional(read_transform(shape.child("transform")))
                               : std::nullopt;
    if (type == "gltf") {  // several shapes, materials and lights (scene_json_meshfiles.h)
      const std::optional<int> material =
          shape.has("material")
              ? std::optional(find_material(shape.child("material"), scene, file_material_count))
              : std::nullopt;
      read_gltf_shape(shape, transform, material, scene);
      continue;
    }
    Shape out;
    out.type = type;
    out.pointer = shape.pointer();
    if (type == "sphere") {
      SphereShape s;
      s.material = find_material(shape.required("material"), scene, file_material_count);
      s.center = shape.vec3_or("center", s.center);
      s.radius = shape.number_or("radius", s.radius, greater_than(0.0));
      if (transform) {
        const std::optional<double> scale = similarity_scale(transform->matrix);
        if (!scale)
          shape.child("transform")
              .fail_expected("a similarity (uniform scale, rotation, translation) for a sphere");
        s.center = transform->point(s.center);
        s.radius *= *scale;
      }
      out.geometry = s;
    } else {
      TriangleMeshShape mesh;
      if (type == "obj") {
        mesh = read_obj(shape, scene, file_material_count);
      } else {
        const int material = find_material(shape.required("material"), scene, file_material_count);
        if (type == "ply") {
          mesh = read_ply_shape(shape);
          drop_degenerate(shape, mesh, shape.child("file"));
        } else {
          mesh = type == "mesh" ? read_mesh(shape) : read_polygon(shape, type == "quad");
        }
        mesh.material = material;
      }
      if (transform) transform_mesh(mesh, *transform);
      out.geometry = std::move(mesh);
    }
    read_shape_media(shape, scene, out);
    scene.shapes.push_back(std::move(out));
  }
}

}  // namespace candela::scene_json
