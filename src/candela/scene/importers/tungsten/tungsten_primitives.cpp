// Tungsten primitives -> candela shapes and lights. Geometry and orientation are read from each
// primitive's prepareForRender / intersect in Tungsten's src/core/primitives/. Area primitives
// become candela triangle meshes written in world space (the document keeps them exactly), so
// that any Tungsten transform works, including the degenerate scales a quad allows.
#include "candela/scene/importers/tungsten/tungsten_primitives.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "candela/scene/importers/tungsten/tungsten_bsdfs.h"
#include "candela/scene/importers/tungsten/tungsten_mesh.h"
#include "candela/scene/importers/tungsten/tungsten_transform.h"
#include "candela/scene/transform.h"

namespace candela::tungsten {

namespace {

using scene_json::child_pointer;

const std::vector<std::string> kPrimitiveKeys = {"name",  "type", "transform",  "emission",
                                                 "power", "bsdf", "int_medium", "ext_medium"};

std::vector<std::string> primitive_keys(std::vector<std::string> extra) {
  extra.insert(extra.end(), kPrimitiveKeys.begin(), kPrimitiveKeys.end());
  return extra;
}

Mat4 object_to_world(const Node& primitive, Context& context) {
  const auto t = primitive.optional("transform");
  return context.world * (t ? read_transform(*t, context) : Mat4(1.0));
}

Vec3 point(const Mat4& m, const Vec3& p) {
  return Vec3(m * Vec4(p, 1.0));
}
Vec3 vector(const Mat4& m, const Vec3& v) {
  return Mat3(m) * v;
}

// A world-space triangle mesh as a candela "mesh" shape.
struct WorldMesh {
  std::vector<Vec3> positions;
  std::vector<Vec2> uvs;
  std::vector<glm::ivec3> triangles;
  double area() const {
    double a = 0.0;
    for (const glm::ivec3& t : triangles)
      a += 0.5 * glm::length(glm::cross(positions[t[1]] - positions[t[0]],
                                        positions[t[2]] - positions[t[0]]));
    return a;
  }
};

void add_world_mesh(const Node& primitive, const WorldMesh& mesh, double power_to_radiance_area,
                    Context& context) {
  if (!(power_to_radiance_area > 0.0)) {
    context.note(primitive.pointer(), "the primitive has no area (a zero scale); skipped");
    return;
  }
  const auto emission = primitive_emission(primitive, 1.0 / (kPi * power_to_radiance_area));
  const auto material = material_for(primitive, emission, context);
  if (!material) {
    context.note(primitive.pointer(), "a 'forward' (index-matched, invisible) surface; skipped");
    return;
  }
  Json positions = Json::array(), uvs = Json::array(), indices = Json::array();
  for (const Vec3& p : mesh.positions) positions.push_back(json_vec3(p));
  for (const Vec2& uv : mesh.uvs) uvs.push_back(json_vec2(uv));
  for (const glm::ivec3& t : mesh.triangles) indices.push_back(Json::array({t.x, t.y, t.z}));
  Json shape = {{"type", "mesh"}, {"positions", positions}, {"indices", indices}};
  if (!mesh.uvs.empty()) shape["uvs"] = uvs;
  shape["material"] = *material;
  context.out.document["shapes"].push_back(std::move(shape));
}

// Quad.cpp: the unit square [-0.5, 0.5]^2 of the local xz plane; edge0 = M x, edge1 = M z,
// base = M 0 - (edge0 + edge1)/2, front normal edge1 x edge0 (local +y for a proper M), uv
// (u, v) along (edge0, edge1); emission from the front only (evalDirect).
void quad(const Node& primitive, const Mat4& m, Context& context) {
  context.note_unknown_keys(primitive, kPrimitiveKeys);
  const Vec3 e0 = vector(m, Vec3(1, 0, 0)), e1 = vector(m, Vec3(0, 0, 1));
  const Vec3 base = point(m, Vec3(0.0)) - 0.5 * e0 - 0.5 * e1;
  WorldMesh mesh;
  // Counter-clockwise seen from e1 x e0: (e1) x (e0 + e1) = e1 x e0.
  mesh.positions = {base, base + e1, base + e0 + e1, base + e0};
  mesh.uvs = {Vec2(0, 0), Vec2(0, 1), Vec2(1, 1), Vec2(1, 0)};
  mesh.triangles = {glm::ivec3(0, 1, 2), glm::ivec3(0, 2, 3)};
  add_world_mesh(primitive, mesh, glm::length(glm::cross(e1, e0)), context);
}

// Cube.cpp: the cube [-0.5, 0.5]^3 scaled by the column lengths of M and rotated by its
// normalized columns (extractScale, extractRotation), outward front faces; on the face whose
// normal is axis `dim`, uv = the local coordinates (dim + 1, dim + 2) mapped to [0, 1].
void cube(const Node& primitive, const Mat4& m, Context& context) {
  context.note_unknown_keys(primitive, kPrimitiveKeys);
  const bool mirrors = glm::determinant(Mat3(m)) < 0.0;
  WorldMesh mesh;
  for (int dim = 0; dim < 3; ++dim)
    for (int sign = -1; sign <= 1; sign += 2) {
      const int a = (dim + 1) % 3, b = (dim + 2) % 3;
      const int first = static_cast<int>(mesh.positions.size());
      // Corners in (a, b) order (0,0), (1,0), (1,1), (0,1): counter-clockwise seen from the
      // +dim side, since e_a x e_b = e_dim; reversed for the -dim face.
      const std::array<Vec2, 4> corners = {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)};
      for (const Vec2& c : corners) {
        Vec3 local(0.0);
        local[dim] = 0.5 * sign;
        local[a] = c.x - 0.5;
        local[b] = c.y - 0.5;
        mesh.positions.push_back(point(m, local));
        mesh.uvs.push_back(c);
      }
      const bool flip = (sign < 0) != mirrors;
      for (const glm::ivec3 t : {glm::ivec3(0, 1, 2), glm::ivec3(0, 2, 3)})
        mesh.triangles.push_back(flip ? glm::ivec3(first + t.x, first + t.z, first + t.y)
                                      : glm::ivec3(first) + t);
    }
  add_world_mesh(primitive, mesh, mesh.area(), context);
}

// Disk.cpp: centre M 0, normal normalize(M y) (transformVector, not the inverse transpose),
// radius max(|M x|, |M z|); emission from the front, within cone_angle of the normal. Candela
// has no analytic disk: a 64-gon whose radius is enlarged so its area is exactly pi r^2.
void disk(const Node& primitive, const Mat4& m, Context& context) {
  context.note_unknown_keys(primitive, primitive_keys({"cone_angle"}));
  const Vec3 c = point(m, Vec3(0.0));
  const Vec3 ny = vector(m, Vec3(0, 1, 0));
  const double r =
      std::max(glm::length(vector(m, Vec3(1, 0, 0))), glm::length(vector(m, Vec3(0, 0, 1))));
  const double cone = primitive.number_or("cone_angle", 90.0);
  if (cone < 90.0 && (primitive.has("emission") || primitive.has("power")))
    context.note(child_pointer(primitive.pointer(), "cone_angle"),
                 fmt::format("emission cone of {} degrees ignored: candela's emitter is "
                             "Lambertian over the whole hemisphere",
                             cone));
  if (!(r > 0.0) || ny == Vec3(0.0)) {
    context.note(primitive.pointer(), "the disk has no area (a zero scale); skipped");
    return;
  }
  const Vec3 n = glm::normalize(ny);
  const Vec3 helper = std::abs(n.x) > 0.9 ? Vec3(0, 1, 0) : Vec3(1, 0, 0);
  const Vec3 s = glm::normalize(glm::cross(helper, n)), t = glm::cross(n, s);
  constexpr int kSides = 64;
  const double step = 2.0 * kPi / kSides;
  const double r_poly = r * std::sqrt(step / std::sin(step));  // (N/2) r'^2 sin(2pi/N) = pi r^2
  WorldMesh mesh;
  mesh.positions.push_back(c);
  for (int i = 0; i < kSides; ++i)
    mesh.positions.push_back(c + r_poly * (std::cos(i * step) * s + std::sin(i * step) * t));
  for (int i = 0; i < kSides; ++i)  // s x t = n: counter-clockwise seen from the front
    mesh.triangles.push_back(glm::ivec3(0, 1 + i, 1 + (i + 1) % kSides));
  context.note(primitive.pointer(),
               "disk tessellated as a 64-gon of the same area (candela has "
               "no analytic disk); its texture coordinates are not "
               "Tungsten's");
  add_world_mesh(primitive, mesh, kPi * r * r, context);
}

// Sphere.cpp: centre M 0, radius the largest column length of M; front = outside.
void sphere(const Node& primitive, const Mat4& m, Context& context) {
  context.note_unknown_keys(primitive, kPrimitiveKeys);
  const Vec3 lengths = column_lengths(m);
  const double r = std::max({lengths.x, lengths.y, lengths.z});
  if (!(r > 0.0)) {
    context.note(primitive.pointer(), "the sphere has radius 0; skipped");
    return;
  }
  if (std::min({lengths.x, lengths.y, lengths.z}) < r * (1.0 - 1e-6))
    context.note(child_pointer(primitive.pointer(), "transform"),
                 "non-uniform scale on a sphere: Tungsten (and candela) use the largest, " +
                     fmt::format("{}", r));
  const auto emission = primitive_emission(primitive, 1.0 / (kPi * 4.0 * kPi * r * r));
  const auto material = material_for(primitive, emission, context);
  if (!material) {
    context.note(primitive.pointer(), "a 'forward' (index-matched, invisible) surface; skipped");
    return;
  }
  context.out.document["shapes"].push_back(Json{{"type", "sphere"},
                                                {"center", json_vec3(point(m, Vec3(0.0)))},
                                                {"radius", r},
                                                {"material", *material}});
}

// Point.cpp: intensity (W/sr) = emission, or power / (4 pi).
void point_light(const Node& primitive, const Mat4& m, Context& context) {
  context.note_unknown_keys(primitive, kPrimitiveKeys);
  const auto emission = primitive_emission(primitive, 1.0 / (4.0 * kPi));
  if (!emission) return;
  context.out.document["lights"].push_back(Json{{"type", "point"},
                                                {"position", json_vec3(point(m, Vec3(0.0)))},
                                                {"intensity", json_vec3(*emission)}});
}

// InfiniteSphere.cpp: constant radiance, or an equirectangular image (orientation: see
// world_rotation_for_environment); power -> radiance / (4 pi) (powerToRadianceFactor).
void infinite_sphere(const Node& primitive, Context& context) {
  context.note_unknown_keys(primitive, primitive_keys({"sample"}));
  Json light = {{"type", "environment"}};
  const auto e = primitive.optional("emission");
  const bool textured = e && (e->json().is_string() || e->json().is_object());
  if (textured) {
    const Json tex = convert_albedo(*e, context);
    if (tex.is_array()) {
      light["radiance"] = tex;
    } else if (tex.value("type", "") == "image") {
      light["file"] = tex["file"];
      light["radiance"] = json_vec3(Vec3(1.0));
    } else {
      e->fail("an infinite_sphere emission must be a colour or an image (bitmap)");
    }
  } else {
    const auto radiance = primitive_emission(primitive, 1.0 / (4.0 * kPi));
    if (!radiance) return;
    light["radiance"] = json_vec3(*radiance);
  }
  context.out.document["lights"].push_back(std::move(light));
}

}  // namespace

const std::vector<std::string>& primitive_type_names() {
  static const std::vector<std::string> kNames = {
      "mesh",         "cube",      "sphere",          "quad",
      "disk",         "curves",    "point",           "skydome",
      "cylinder",     "instances", "infinite_sphere", "infinite_sphere_cap",
      "minecraft_map"};
  return kNames;
}

std::optional<Color> primitive_emission(const Node& primitive, double power_to_radiance) {
  // Primitive::prepareForRender: "power" replaces "emission" when both are given.
  if (const auto power = primitive.optional("power")) {
    if (!(power->json().is_number() || power->json().is_array()))
      power->fail_expected("a power: a number or [r, g, b] (textured power is not supported)");
    return read_colour(*power) * power_to_radiance;
  }
  if (const auto e = primitive.optional("emission")) {
    if (!(e->json().is_number() || e->json().is_array()))
      e->fail_expected(
          "an emission colour: a number or [r, g, b] (textured emission is "
          "supported on infinite_sphere only)");
    return read_colour(*e);
  }
  return std::nullopt;
}

Mat4 world_rotation_for_environment(const Node& primitives, Context& context) {
  std::optional<Mat4> world;
  for (size_t i = 0; i < primitives.json().size(); ++i) {
    const Node p = primitives.at(i);
    // Only a look (convert_primitive reports a bad "type"): json::value would throw
    // nlohmann's type_error on a "type" that is not a string (a libFuzzer find).
    if (!p.json().is_object()) continue;
    const auto type = p.json().find("type");
    if (type == p.json().end() || !type->is_string() || *type != "infinite_sphere") continue;
    const auto e = p.optional("emission");
    if (!e || !(e->json().is_string() || e->json().is_object())) continue;
    Mat4 r(1.0);
    if (const auto t = p.optional("transform")) {
      const Mat4 m = read_transform(*t, context);
      const Vec3 len = column_lengths(m);
      for (int c = 0; c < 3; ++c)
        if (len[c] > 0.0) r[c] = Vec4(Vec3(m[c]) / len[c], 0.0);
    }
    const Mat4 w = rotation_matrix(Vec3(0, 1, 0), 90.0) * glm::transpose(r);
    if (!world) {
      world = w;
      context.note(p.pointer(),
                   "environment image: the whole scene is rotated (matrix " +
                       json_matrix_rows(w).dump() +
                       ") so that the image keeps its orientation (Tungsten puts +x at the "
                       "image centre, candela -z)");
    } else if (*world != w) {
      context.note(p.pointer(),
                   "a second environment image with another rotation: it is seen "
                   "rotated relative to Tungsten's render");
    }
  }
  return world.value_or(Mat4(1.0));
}

void convert_primitive(const Node& primitive, Context& context) {
  if (!primitive.json().is_object())
    primitive.fail_expected("a primitive: an object with a \"type\"");
  const std::string type =
      primitive.required("type").choice(primitive_type_names(), "primitive type");
  for (const char* key : {"int_medium", "ext_medium"})
    if (primitive.has(key))
      context.note(child_pointer(primitive.pointer(), key),
                   "participating media are not supported yet; the medium is ignored");
  if (type == "infinite_sphere") return infinite_sphere(primitive, context);
  const Mat4 m = object_to_world(primitive, context);
  if (type == "quad") return quad(primitive, m, context);
  if (type == "cube") return cube(primitive, m, context);
  if (type == "sphere") return sphere(primitive, m, context);
  if (type == "disk") return disk(primitive, m, context);
  if (type == "point") return point_light(primitive, m, context);
  if (type == "mesh") return convert_mesh(primitive, m, context);
  if (type == "skydome")
    primitive.child("type").fail(
        "skydome (Tungsten's procedural Hosek-Wilkie sky) is not supported; replace it by an "
        "infinite_sphere with an environment image");
  primitive.child("type").fail("primitive type '" + type +
                               "' is not supported; supported: quad, cube, sphere, disk, mesh, "
                               "point, infinite_sphere");
}

}  // namespace candela::tungsten
