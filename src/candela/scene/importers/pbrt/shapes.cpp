// Shape directives (pbrt-v4 src/pbrt/shapes.cpp, shapes.h) -> candela shapes. Meshes defined in
// the file go to ImportedScene::meshes in their object space, with the shape's transform.
//
// Front sides. pbrt-v4's triangle (shapes.h, Triangle::InteractionFromIntersection) has the
// geometric normal n = normalize(cross(p0 - p2, p1 - p2)), the counter-clockwise normal, negated
// when ReverseOrientation ^ Transform::SwapsHandedness; but if the mesh has normals "N", n is
// instead turned to the side of the interpolated N (FaceForward), and N itself is negated under
// ReverseOrientation (util/mesh.cpp). A one-sided area light emits on the side of n
// (lights.h DiffuseAreaLight::L). candela's front side is the counter-clockwise one (its loader
// handles mirroring transforms as pbrt does), so the importer reverses a triangle's winding
// where pbrt's n would point the other way: every triangle under ReverseOrientation without N;
// with N, each triangle whose counter-clockwise normal points away from its vertex normals.
#include <cmath>
#include <filesystem>

#include "candela/core/error.h"
#include "candela/scene/importers/pbrt/context.h"
#include "candela/scene/transform.h"

namespace candela::pbrt {

namespace {

// Segments of a full disk: the triangulated disk's area is sin(2 pi/n)/(2 pi/n) of the disk's,
// 0.9984 for n = 64.
constexpr int kDiskSegments = 64;

void orient(TriangleMeshShape& mesh, bool reverse) {
  if (!mesh.normals.empty()) {
    if (reverse)
      for (Vec3& n : mesh.normals) n = -n;
    for (glm::ivec3& t : mesh.triangles) {
      const Vec3 c = glm::cross(mesh.positions[t.y] - mesh.positions[t.x],
                                mesh.positions[t.z] - mesh.positions[t.x]);
      const Vec3 n = mesh.normals[t.x] + mesh.normals[t.y] + mesh.normals[t.z];
      if (glm::dot(c, n) < 0) std::swap(t.y, t.z);
    }
  } else if (reverse) {
    for (glm::ivec3& t : mesh.triangles) std::swap(t.y, t.z);
  }
}

double world_area(const TriangleMeshShape& mesh, const Mat4& m) {
  double area = 0;
  for (const glm::ivec3& t : mesh.triangles) {
    const Vec3 a = Vec3(m * Vec4(mesh.positions[t.x], 1.0));
    const Vec3 b = Vec3(m * Vec4(mesh.positions[t.y], 1.0));
    const Vec3 c = Vec3(m * Vec4(mesh.positions[t.z], 1.0));
    area += 0.5 * glm::length(glm::cross(b - a, c - a));
  }
  return area;
}

void check_affine(const Mat4& m, const std::string& where, const std::string& construct) {
  if (m[0][3] != 0 || m[1][3] != 0 || m[2][3] != 0 || m[3][3] != 1)
    throw InputError(where + ": " + construct +
                     ": the transform is projective (its last row is not 0 0 0 1); candela "
                     "needs an affine transform");
  if (!(std::abs(glm::determinant(Mat3(m))) > 0))
    throw InputError(where + ": " + construct + ": the transform is singular (determinant 0)");
}

// The material of a new shape: the current one, or its emissive copy under an area light.
std::string shape_material(Context& ctx, double area, const std::string& where,
                           const std::string& construct) {
  if (!ctx.gs.area_light) return ctx.current_material();
  if (ctx.object) {
    // pbrt-v4 scene.cpp: "Area lights not supported with object instancing".
    ctx.note(where, construct, "an area light inside ObjectBegin is ignored (as pbrt-v4 does)");
    return ctx.current_material();
  }
  return emissive_material(ctx, *ctx.gs.area_light, area);
}

void add_mesh(Context& ctx, TriangleMeshShape mesh, const std::string& where,
              const std::string& construct) {
  check_affine(ctx.gs.ctm, where, construct);
  orient(mesh, ctx.gs.reverse_orientation);
  round_to_float(mesh);
  const Mat4 m = ctx.to_candela(ctx.gs.ctm);
  const std::string material = shape_material(ctx, world_area(mesh, m), where, construct);
  const std::filesystem::path main(ctx.main_file);
  const std::string key = (main.parent_path() / (main.stem().string() + ".mesh" +
                                                 std::to_string(ctx.mesh_count++) + ".ply"))
                              .string();
  ctx.out->meshes[key] = std::move(mesh);
  ctx.shape_list().push_back(
      {{"type", "ply"}, {"file", key}, {"material", material}, {"transform", matrix_json(m)}});
}

// Positions, indices, uv and N of a trianglemesh or bilinearmesh, checked as pbrt-v4 checks them.
TriangleMeshShape read_mesh(Context& ctx, const ParamList& p, const std::string& where,
                            const std::string& construct, int corners) {
  TriangleMeshShape mesh;
  mesh.positions = p.get_point3s("P");
  std::vector<int> indices = p.get_ints("indices");
  if (mesh.positions.empty())
    throw InputError(where + ": " + construct + ": missing the parameter \"point3 P\"");
  if (indices.empty() && static_cast<int>(mesh.positions.size()) == corners)
    for (int i = 0; i < corners; ++i) indices.push_back(i);
  if (indices.empty() || indices.size() % corners != 0)
    throw InputError(where + ": " + construct +
                     ": expected \"integer indices\" with a multiple "
                     "of " +
                     std::to_string(corners) + " values, found " + std::to_string(indices.size()));
  for (int i : indices)
    if (i < 0 || i >= static_cast<int>(mesh.positions.size()))
      throw InputError(where + ": " + construct + ": vertex index " + std::to_string(i) +
                       " is out of range (" + std::to_string(mesh.positions.size()) +
                       " positions \"P\")");
  const auto per_vertex = [&](size_t n, const char* what) {
    if (n != 0 && n != mesh.positions.size())
      throw InputError(where + ": " + construct + ": expected one \"" + what + "\" per position (" +
                       std::to_string(mesh.positions.size()) + "), found " + std::to_string(n));
  };
  mesh.uvs = p.get_point2s(p.has("uv") ? "uv" : "st");
  per_vertex(mesh.uvs.size(), "uv");
  mesh.normals = p.get_point3s("N");
  per_vertex(mesh.normals.size(), "N");
  for (const Vec3& n : mesh.normals)
    if (glm::length(n) == 0)
      throw InputError(where + ": " + construct + ": a normal \"N\" is (0, 0, 0)");
  if (p.has("S")) {
    p.get_point3s("S");
    ctx.note(where, construct, "tangents \"S\" are ignored");
  }
  if (p.has("faceIndices")) {
    p.get_ints("faceIndices");
    ctx.note(where, construct, "\"faceIndices\" are ignored (used by ptex textures only)");
  }
  if (corners == 3) {
    for (size_t i = 0; i < indices.size(); i += 3)
      mesh.triangles.emplace_back(indices[i], indices[i + 1], indices[i + 2]);
  } else {
    // pbrt-v4 BilinearPatch: vertices p00, p10, p01, p11 with the normal cross(p10-p00, p01-p00);
    // the two triangles (p00, p10, p11) and (p00, p11, p01) keep that side as their front.
    if (mesh.uvs.empty()) {
      // pbrt-v4's default (u, v) of a patch: (0,0), (1,0), (0,1), (1,1) at its corners; a
      // shared vertex takes the last patch's value.
      mesh.uvs.assign(mesh.positions.size(), Vec2(0.0));
      for (size_t i = 0; i < indices.size(); i += 4) {
        mesh.uvs[indices[i]] = Vec2(0, 0);
        mesh.uvs[indices[i + 1]] = Vec2(1, 0);
        mesh.uvs[indices[i + 2]] = Vec2(0, 1);
        mesh.uvs[indices[i + 3]] = Vec2(1, 1);
      }
    }
    for (size_t i = 0; i < indices.size(); i += 4) {
      mesh.triangles.emplace_back(indices[i], indices[i + 1], indices[i + 3]);
      mesh.triangles.emplace_back(indices[i], indices[i + 3], indices[i + 2]);
    }
  }
  return mesh;
}

void disk(Context& ctx, const ParamList& p, const std::string& where) {
  // pbrt-v4 Disk: in the plane z = height, normal +z (-z under ReverseOrientation),
  // u = phi / phimax, v = (radius - r) / (radius - innerradius).
  const double h = p.get_float("height", 0.0), r = p.get_float("radius", 1.0);
  const double ri = p.get_float("innerradius", 0.0);
  const double phimax = std::clamp(p.get_float("phimax", 360.0), 0.0, 360.0) * kPi / 180.0;
  if (!(r > 0) || ri < 0 || ri >= r || !(phimax > 0))
    throw InputError(where +
                     ": Shape \"disk\": expected radius > innerradius >= 0 and "
                     "phimax > 0");
  const int n = std::max(3, static_cast<int>(std::ceil(kDiskSegments * phimax / (2 * kPi))));
  TriangleMeshShape mesh;
  for (int k = 0; k <= n; ++k) {
    const double phi = phimax * k / n;
    mesh.positions.emplace_back(r * std::cos(phi), r * std::sin(phi), h);
    mesh.uvs.emplace_back(static_cast<double>(k) / n, 0.0);
    if (ri > 0) {
      mesh.positions.emplace_back(ri * std::cos(phi), ri * std::sin(phi), h);
      mesh.uvs.emplace_back(static_cast<double>(k) / n, 1.0);
    }
  }
  if (ri > 0) {
    for (int k = 0; k < n; ++k) {
      const int o0 = 2 * k, i0 = 2 * k + 1, o1 = 2 * k + 2, i1 = 2 * k + 3;
      mesh.triangles.emplace_back(i0, o0, o1);
      mesh.triangles.emplace_back(i0, o1, i1);
    }
  } else {
    const int centre = static_cast<int>(mesh.positions.size());
    mesh.positions.emplace_back(0.0, 0.0, h);
    mesh.uvs.emplace_back(0.5, 1.0);
    for (int k = 0; k < n; ++k) mesh.triangles.emplace_back(centre, k, k + 1);
  }
  ctx.note(where, "Shape \"disk\"",
           "triangulated into " + std::to_string(n) + " segments (area " +
               num(std::sin(phimax / n) / (phimax / n)) + " of the disk's)");
  add_mesh(ctx, std::move(mesh), where, "Shape \"disk\"");
}

void sphere(Context& ctx, const ParamList& p, const std::string& where) {
  const double r = p.get_float("radius", 1.0);
  if (p.has("zmin") || p.has("zmax") || p.has("phimax")) {
    const double zmin = p.get_float("zmin", -r), zmax = p.get_float("zmax", r);
    if (zmin > -r || zmax < r || p.get_float("phimax", 360.0) < 360.0)
      throw InputError(where +
                       ": Shape \"sphere\": partial spheres (zmin, zmax, phimax) are "
                       "not supported; candela's sphere is whole");
  }
  if (!(r > 0)) throw InputError(where + ": Shape \"sphere\": expected \"float radius\" > 0");
  check_affine(ctx.gs.ctm, where, "Shape \"sphere\"");
  const Mat4 m = ctx.to_candela(ctx.gs.ctm);
  const std::optional<double> s = similarity_scale(m);
  if (!s)
    throw InputError(where +
                     ": Shape \"sphere\": the transform is not a similarity (uniform "
                     "scale, rotation, translation); candela has no ellipsoids");
  if (ctx.gs.reverse_orientation && ctx.gs.area_light && !ctx.gs.area_light->two_sided)
    throw InputError(where +
                     ": Shape \"sphere\": a one-sided area light on a sphere under "
                     "ReverseOrientation emits inwards; candela's sphere emits outwards only");
  const double area = 4 * kPi * (r * *s) * (r * *s);
  const std::string material = shape_material(ctx, area, where, "Shape \"sphere\"");
  ctx.shape_list().push_back({{"type", "sphere"},
                              {"center", {0.0, 0.0, 0.0}},
                              {"radius", r},
                              {"material", material},
                              {"transform", matrix_json(m)}});
}

void plymesh(Context& ctx, const ParamList& p, const std::string& where) {
  const std::string file =
      ctx.resolve(p.get_string("filename", ""), where, "Shape \"plymesh\" \"filename\"");
  if (p.has("displacement") || p.has("edgelength")) {
    p.get_texture("displacement");
    p.get_float("edgelength", 1.0);
    ctx.note(where, "Shape \"plymesh\"", "displacement is ignored");
  }
  if (ctx.gs.reverse_orientation)
    ctx.note(where, "Shape \"plymesh\"",
             "ReverseOrientation is ignored (the front side is the PLY file's winding)");
  check_affine(ctx.gs.ctm, where, "Shape \"plymesh\"");
  const Mat4 m = ctx.to_candela(ctx.gs.ctm);
  // The emissive copy of a PLY needs its area: pbrt's "power" cannot be honoured without reading
  // the file, so only "L" is used (emissive_material notes a "power").
  const std::string material = shape_material(ctx, -1.0, where, "Shape \"plymesh\"");
  ctx.shape_list().push_back(
      {{"type", "ply"}, {"file", file}, {"material", material}, {"transform", matrix_json(m)}});
}

}  // namespace

void shape_directive(Context& ctx, const std::string& type, const ParamList& params,
                     const std::string& where) {
  const std::string construct = "Shape \"" + type + "\"";
  if (params.has("alpha")) {
    if (!params.get_texture("alpha")) params.get_float("alpha", 1.0);
    ctx.note(where, construct, "\"alpha\" (cut-out) is ignored");
  }
  if (params.has("emissionfilename")) {
    params.get_string("emissionfilename", "");
    ctx.note(where, construct, "\"emissionfilename\" is ignored");
  }
  if (type == "trianglemesh") {
    add_mesh(ctx, read_mesh(ctx, params, where, construct, 3), where, construct);
  } else if (type == "bilinearmesh") {
    add_mesh(ctx, read_mesh(ctx, params, where, construct, 4), where, construct);
  } else if (type == "sphere") {
    sphere(ctx, params, where);
  } else if (type == "disk") {
    disk(ctx, params, where);
  } else if (type == "plymesh") {
    plymesh(ctx, params, where);
  } else {
    throw InputError(where + ": " + construct +
                     ": unsupported shape type; supported: "
                     "trianglemesh, plymesh, bilinearmesh, sphere, disk");
  }
  ctx.report_unused(params, construct);
}

}  // namespace candela::pbrt
