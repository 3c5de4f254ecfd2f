// Meshing for `radiosity`: shapes -> flat primitives -> one Surface per side that can receive or
// emit light -> a grid of roots per surface, each a complete quadtree down to the patch size.
//
// Which sides exist. The scene format reflects diffusely on both sides of a surface (DESIGN.md
// section 2), so both sides of every primitive may carry radiosity. A side is kept if it emits,
// or if anything could light it: an environment, a directional light arriving on its side, or
// any point of the scene (shapes and point/spot lights, through the corners of their bounding
// box) strictly in front of its plane. The outsides of a closed room (the Cornell box) have
// nothing in front of them and are dropped. The inside of a sphere is kept only if a light or
// another shape reaches into it, or it emits from both sides.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "candela/core/error.h"
#include "candela/core/log.h"
#include "candela/core/memory_budget.h"
#include "candela/materials/opengl_coefficients.h"
#include "candela/radiosity/patch_mesh.h"

namespace candela {

namespace {

// A flat primitive before sides are chosen.
struct Primitive {
  int shape, material;
  std::array<int, 2> triangles;
  bool triangle;
  Vec3 origin, e1, e2;
  Vec2 uv_origin, uv_e1, uv_e2;
  bool sphere;
};

double primitive_area(const Primitive& p) {
  return glm::length(glm::cross(p.e1, p.e2)) * (p.triangle ? 0.5 : 1.0);
}

// Triangles of a mesh, consecutive pairs merged where they form a planar parallelogram with
// the same material and affine texture coordinates.
void mesh_primitives(const TriangleMeshShape& mesh, int shape, bool sphere,
                     std::vector<Primitive>& out) {
  const auto uv_of = [&](int i) { return mesh.uvs.empty() ? Vec2(0.0) : mesh.uvs[i]; };
  const size_t n = mesh.triangles.size();
  for (size_t t = 0; t < n; ++t) {
    const glm::ivec3 a = mesh.triangles[t];
    const Vec3 p0 = mesh.positions[a[0]], p1 = mesh.positions[a[1]], p2 = mesh.positions[a[2]];
    const Vec3 cross = glm::cross(p1 - p0, p2 - p0);
    const double len = glm::length(cross);
    const int material = material_of_triangle(mesh, static_cast<int>(t));
    if (!(len > 0.0)) continue;  // degenerate: no surface
    if (t + 1 < n && material_of_triangle(mesh, static_cast<int>(t + 1)) == material) {
      const glm::ivec3 b = mesh.triangles[t + 1];
      // r: the vertex of a not in b; s: the vertex of b not in a.
      int r = -1, shared = 0, s = -1;
      for (int i = 0; i < 3; ++i) {
        const bool in_b = a[i] == b[0] || a[i] == b[1] || a[i] == b[2];
        shared += in_b;
        if (!in_b) r = i;
      }
      for (int i = 0; i < 3; ++i)
        if (b[i] != a[0] && b[i] != a[1] && b[i] != a[2]) s = b[i];
      if (shared == 2 && r >= 0 && s >= 0) {
        const int ir = a[r], ix = a[(r + 1) % 3], iy = a[(r + 2) % 3];
        const Vec3 vr = mesh.positions[ir], vx = mesh.positions[ix], vy = mesh.positions[iy];
        const Vec3 vs = mesh.positions[s];
        const Vec3 e1 = vx - vr, e2 = vy - vr;
        const double scale = glm::length(e1) + glm::length(e2);
        const Vec3 nb = glm::cross(mesh.positions[b[1]] - mesh.positions[b[0]],
                                   mesh.positions[b[2]] - mesh.positions[b[0]]);
        const Vec2 uv_miss = uv_of(s) - (uv_of(ix) + uv_of(iy) - uv_of(ir));
        if (glm::length(vs - (vx + vy - vr)) <= 1e-6 * scale &&
            glm::dot(glm::normalize(nb), cross / len) > 1.0 - 1e-9 &&
            glm::length(uv_miss) <= 1e-9 * (1.0 + glm::length(uv_of(s)))) {
          out.push_back({shape,
                         material,
                         {static_cast<int>(t), static_cast<int>(t + 1)},
                         false,
                         vr,
                         e1,
                         e2,
                         uv_of(ir),
                         uv_of(ix) - uv_of(ir),
                         uv_of(iy) - uv_of(ir),
                         sphere});
          ++t;
          continue;
        }
      }
    }
    out.push_back({shape,
                   material,
                   {static_cast<int>(t), -1},
                   true,
                   p0,
                   p1 - p0,
                   p2 - p0,
                   uv_of(a[0]),
                   uv_of(a[1]) - uv_of(a[0]),
                   uv_of(a[2]) - uv_of(a[0]),
                   sphere});
  }
}

// A UV sphere whose triangles have about `target` area, at least 16 rings of 32 segments (its
// faces then keep out of the ball of radius r cos(pi/16) = 0.98 r), with the texture
// coordinates of analytic spheres (geometry/accel.cpp).
TriangleMeshShape tessellate_sphere(const SphereShape& s, double target) {
  const double want = target > 0.0 ? s.radius * std::sqrt(kPi / target) : 16.0;
  const int rings = std::clamp(static_cast<int>(std::ceil(want)), 16, 512);
  const int segments = 2 * rings;
  TriangleMeshShape mesh;
  mesh.material = s.material;
  for (int k = 0; k <= rings; ++k)
    for (int l = 0; l <= segments; ++l) {
      const double theta = kPi * k / rings, u = static_cast<double>(l) / segments;
      const double alpha = 2.0 * kPi * u - kPi;  // u = (atan2(-n.z, n.x) + pi) / (2 pi)
      const Vec3 n(std::sin(theta) * std::cos(alpha), std::cos(theta),
                   -std::sin(theta) * std::sin(alpha));
      mesh.positions.push_back(s.center + s.radius * n);
      mesh.normals.push_back(n);
      mesh.uvs.push_back(Vec2(u, 1.0 - theta / kPi));
    }
  const auto id = [&](int k, int l) { return k * (segments + 1) + l; };
  const auto add = [&](int a, int b, int c) {
    const Vec3 centroid = (mesh.positions[a] + mesh.positions[b] + mesh.positions[c]) / 3.0;
    const Vec3 n =
        glm::cross(mesh.positions[b] - mesh.positions[a], mesh.positions[c] - mesh.positions[a]);
    if (glm::dot(n, centroid - s.center) < 0.0) std::swap(b, c);  // outward = front
    mesh.triangles.push_back(glm::ivec3(a, b, c));
  };
  for (int k = 0; k < rings; ++k)
    for (int l = 0; l < segments; ++l) {
      const int a = id(k, l), b = id(k + 1, l), c = id(k + 1, l + 1), d = id(k, l + 1);
      if (k == 0) {
        add(a, b, c);
      } else if (k == rings - 1) {
        add(a, b, d);
      } else {
        add(a, b, c);
        add(a, c, d);
      }
    }
  return mesh;
}

}  // namespace

// Builds the elements of one side of a primitive.
struct MeshBuilder {
  PatchMesh& mesh;
  const Scene& scene;

  int add_element(const Vec3& o, const Vec3& e1, const Vec3& e2, bool triangle, int surface,
                  int parent, int level) {
    Element e;
    e.origin = o;
    e.e1 = e1;
    e.e2 = e2;
    const Vec3 c = glm::cross(e1, e2);
    const double len = glm::length(c);
    e.normal = c / len;
    e.area = triangle ? 0.5 * len : len;
    e.centroid = o + (e1 + e2) * (triangle ? 1.0 / 3.0 : 0.5);
    e.surface = surface;
    e.parent = parent;
    e.level = level;
    e.triangle = triangle;
    mesh.elements_.push_back(e);
    return static_cast<int>(mesh.elements_.size()) - 1;
  }

  void subdivide(int id, int levels) {
    if (levels == 0) {
      mesh.elements_[id].leaf = static_cast<int>(mesh.leaves_.size());
      mesh.leaves_.push_back(id);
      return;
    }
    const Element e = mesh.elements_[id];
    const Vec3 h1 = 0.5 * e.e1, h2 = 0.5 * e.e2;
    const int first = static_cast<int>(mesh.elements_.size());
    const int level = e.level + 1;
    add_element(e.origin, h1, h2, e.triangle, e.surface, id, level);
    add_element(e.origin + h1, h1, h2, e.triangle, e.surface, id, level);
    add_element(e.origin + h2, h1, h2, e.triangle, e.surface, id, level);
    if (e.triangle)
      add_element(e.origin + h1 + h2, -h1, -h2, true, e.surface, id, level);
    else
      add_element(e.origin + h1 + h2, h1, h2, false, e.surface, id, level);
    mesh.elements_[id].first_child = first;
    for (int c = 0; c < 4; ++c) subdivide(first + c, levels - 1);
  }

  void add_surface(const Primitive& p, bool back, const Color& exitance, int max_grid) {
    Surface s;
    s.shape = p.shape;
    s.triangles = p.triangles;
    s.material = p.material;
    s.triangle = p.triangle;
    s.back = back;
    s.origin = p.origin;
    s.e1 = back ? p.e2 : p.e1;
    s.e2 = back ? p.e1 : p.e2;
    s.uv_origin = p.uv_origin;
    s.uv_e1 = back ? p.uv_e2 : p.uv_e1;
    s.uv_e2 = back ? p.uv_e1 : p.uv_e2;
    s.normal = glm::normalize(glm::cross(s.e1, s.e2));
    s.area = primitive_area(p);
    s.exitance = exitance;
    std::tie(s.grid, s.depth) = grid_and_depth(s.area, mesh.target_area_, max_grid);
    s.root_table = static_cast<int>(mesh.root_table_.size());
    const int id = static_cast<int>(mesh.surfaces_.size());
    mesh.surfaces_.push_back(s);
    const int m = s.grid;
    mesh.root_table_.resize(mesh.root_table_.size() + static_cast<size_t>(2 * m * m), -1);
    const Vec3 g1 = s.e1 / static_cast<double>(m), g2 = s.e2 / static_cast<double>(m);
    std::vector<int> roots;
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i) {
        int* slot = &mesh.root_table_[static_cast<size_t>(s.root_table + 2 * (j * m + i))];
        if (!s.triangle) {
          slot[0] =
              add_element(s.origin + double(i) * g1 + double(j) * g2, g1, g2, false, id, -1, 0);
          roots.push_back(slot[0]);
          continue;
        }
        if (i + j <= m - 1) {
          slot[0] =
              add_element(s.origin + double(i) * g1 + double(j) * g2, g1, g2, true, id, -1, 0);
          roots.push_back(slot[0]);
        }
        if (i + j <= m - 2) {
          slot[1] = add_element(s.origin + double(i + 1) * g1 + double(j + 1) * g2, -g1, -g2, true,
                                id, -1, 0);
          roots.push_back(slot[1]);
        }
      }
    for (int r : roots) {
      mesh.roots_.push_back(r);
      subdivide(r, s.depth);
    }
    const int side = mesh.side_offset_[static_cast<size_t>(p.shape)];
    for (int t : p.triangles)
      if (t >= 0) mesh.side_table_[static_cast<size_t>(side + 2 * t + (back ? 1 : 0))] = id;
  }
};

PatchMesh::PatchMesh(const Scene& scene, const MeshingOptions& options) : scene_(&scene) {
  patch_scene_ = std::make_unique<Scene>();
  patch_scene_->path = scene.path;
  patch_scene_->render.accel = scene.render.accel;  // its rays use the scene's structure
  patch_scene_->materials = scene.materials;
  patch_scene_->textures = scene.textures;
  patch_scene_->texture_images = scene.texture_images;

  // What could light a side: the bounding box of everything, lights from infinity.
  Vec3 lo(kInfinity), hi(-kInfinity);
  const auto extend = [&](const Vec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  };
  for (const Shape& shape : scene.shapes) {
    if (const auto* s = std::get_if<SphereShape>(&shape.geometry)) {
      extend(s->center - Vec3(s->radius));
      extend(s->center + Vec3(s->radius));
    } else {
      for (const Vec3& p : std::get<TriangleMeshShape>(shape.geometry).positions) extend(p);
    }
  }
  bool environment = false;
  std::vector<Vec3> directions, light_points;
  for (const Light& light : scene.lights) {
    if (const auto* p = std::get_if<PointLight>(&light)) light_points.push_back(p->position);
    if (const auto* s = std::get_if<SpotLight>(&light)) light_points.push_back(s->position);
    if (const auto* d = std::get_if<DirectionalLight>(&light)) directions.push_back(d->direction);
    if (const auto* e = std::get_if<EnvironmentLight>(&light))
      environment = environment || !is_black(e->radiance);
  }
  for (const Vec3& p : light_points) extend(p);
  const double diag = lo.x <= hi.x ? glm::length(hi - lo) : 0.0;
  const auto lit_side = [&](const Vec3& origin, const Vec3& n) {
    if (environment) return true;
    for (const Vec3& d : directions)
      if (glm::dot(n, d) < 0.0) return true;
    for (int c = 0; c < 8; ++c) {
      const Vec3 corner((c & 1) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y, (c & 4) ? hi.z : lo.z);
      if (glm::dot(n, corner - origin) > 1e-6 * diag) return true;
    }
    return false;
  };
  // A sphere's inside can be lit only by something inside it.
  const auto sphere_inside_lit = [&](int shape, const SphereShape& s) {
    for (const Vec3& p : light_points)
      if (glm::length(p - s.center) < s.radius) return true;
    for (size_t i = 0; i < scene.shapes.size(); ++i) {
      if (static_cast<int>(i) == shape) continue;
      Vec3 a(kInfinity), b(-kInfinity);
      if (const auto* o = std::get_if<SphereShape>(&scene.shapes[i].geometry)) {
        a = o->center - Vec3(o->radius);
        b = o->center + Vec3(o->radius);
      } else {
        for (const Vec3& p : std::get<TriangleMeshShape>(scene.shapes[i].geometry).positions) {
          a = glm::min(a, p);
          b = glm::max(b, p);
        }
      }
      const Vec3 closest = glm::clamp(s.center, a, b);  // box-ball overlap (Arvo 1990)
      if (glm::length(closest - s.center) < s.radius) return true;
    }
    return false;
  };
  const auto side_exitance = [&](int material, bool back) {
    const Material& m = scene.materials[static_cast<size_t>(material)];
    return (!back || m.two_sided) ? kPi * m.emission : Color(0.0);  // E = pi L_e (Lambert)
  };

  // Flat primitives of meshes; spheres are counted by their exact area for the patch size.
  std::vector<Primitive> primitives;
  std::vector<double> kept_areas;  // one entry per side that will be meshed (not spheres)
  double total_area = 0.0, sphere_area = 0.0;
  std::vector<char> sphere_back(scene.shapes.size(), 0);
  for (size_t i = 0; i < scene.shapes.size(); ++i) {
    const Shape& shape = scene.shapes[i];
    if (const auto* s = std::get_if<SphereShape>(&shape.geometry)) {
      const Material& m = scene.materials[static_cast<size_t>(s->material)];
      sphere_back[i] =
          (m.two_sided && !is_black(m.emission)) || sphere_inside_lit(static_cast<int>(i), *s);
      sphere_area += 4.0 * kPi * s->radius * s->radius * (sphere_back[i] ? 2.0 : 1.0);
      continue;
    }
    const size_t before = primitives.size();
    mesh_primitives(std::get<TriangleMeshShape>(shape.geometry), static_cast<int>(i), false,
                    primitives);
    for (size_t k = before; k < primitives.size(); ++k) {
      const Primitive& p = primitives[k];
      const Vec3 n = glm::normalize(glm::cross(p.e1, p.e2));
      for (bool back : {false, true})
        if (!is_black(side_exitance(p.material, back)) || lit_side(p.origin, back ? -n : n))
          kept_areas.push_back(primitive_area(p));
    }
  }
  for (double a : kept_areas) total_area += a;
  total_area += sphere_area;
  if (!std::isfinite(total_area))
    throw InputError(fmt::format(
        "{}: the surfaces' total area is {} (a shape too large): no patch size covers it",
        options.where, total_area));
  target_area_ = options.patch_area;
  if (!(target_area_ > 0.0)) {
    // `patches`: leaves per side are rounded up per surface, so total area / patches gives more
    // leaves than asked; a few secant steps on the area bring the count near it, preferring
    // at least as many as asked when that is within a quarter more.
    const double want = std::max(1, options.patches);
    const auto count = [&](double target) {
      return estimate_leaf_count(kept_areas, sphere_area, target, options.max_grid);
    };
    double target = total_area / want, best = target, best_error = kInfinity;
    double above = 0.0, above_n = kInfinity;
    for (int iter = 0; iter < 8; ++iter) {
      const double n = count(target);
      const double error = std::abs(std::log(n / want));
      if (error < best_error) {
        best_error = error;
        best = target;
      }
      if (n >= want && n < above_n) {
        above_n = n;
        above = target;
      }
      target *= n >= want ? n / want : 0.97 * n / want;
    }
    target_area_ = above_n <= 1.25 * want ? above : best;
  }
  // The memory of the patches before any is made (patch_lookup.cpp, mesh_bytes_per_leaf).
  const double leaves =
      estimate_leaf_count(kept_areas, sphere_area, target_area_, options.max_grid);
  require_memory(leaves * mesh_bytes_per_leaf(), options.where,
                 fmt::format("{:.3g} radiosity patches", leaves),
                 "lower radiosity.patches or raise radiosity.patch_area");

  // The patch scene: meshes as they are, spheres tessellated to about the patch size.
  side_offset_.assign(scene.shapes.size(), 0);
  for (size_t i = 0; i < scene.shapes.size(); ++i) {
    Shape shape;
    shape.type = scene.shapes[i].type;
    shape.pointer = scene.shapes[i].pointer;
    if (const auto* s = std::get_if<SphereShape>(&scene.shapes[i].geometry)) {
      shape.geometry = tessellate_sphere(*s, target_area_);
      mesh_primitives(std::get<TriangleMeshShape>(shape.geometry), static_cast<int>(i), true,
                      primitives);
    } else {
      shape.geometry = scene.shapes[i].geometry;
    }
    side_offset_[i] = static_cast<int>(side_table_.size());
    side_table_.resize(
        side_table_.size() + 2 * std::get<TriangleMeshShape>(shape.geometry).triangles.size(), -1);
    patch_scene_->shapes.push_back(std::move(shape));
  }

  MeshBuilder builder{*this, scene};
  for (const Primitive& p : primitives) {
    const Vec3 n = glm::normalize(glm::cross(p.e1, p.e2));
    for (bool back : {false, true}) {
      const Color e = side_exitance(p.material, back);
      const bool keep = p.sphere ? (!back || sphere_back[static_cast<size_t>(p.shape)])
                                 : !is_black(e) || lit_side(p.origin, back ? -n : n);
      if (keep) builder.add_surface(p, back, e, options.max_grid);
    }
  }

  // Reflectance k_d (DESIGN.md section 2's OpenGL column) at each leaf's centre; inner nodes
  // the area average below them. Exitance is uniform over a surface.
  reflectance_.assign(elements_.size(), Color(0.0));
  exitance_.assign(elements_.size(), Color(0.0));
  std::vector<char> non_diffuse(scene.materials.size(), 0);
  for (int leaf : leaves_) {
    const Element& e = elements_[static_cast<size_t>(leaf)];
    const Surface& s = surfaces_[static_cast<size_t>(e.surface)];
    const Material& m = scene.materials[static_cast<size_t>(s.material)];
    reflectance_[static_cast<size_t>(leaf)] =
        clamp01(opengl_coefficients(m, scene, surface_uv(e.surface, e.centroid), !s.back).diffuse);
    if (!std::holds_alternative<DiffuseMaterial>(m.model))
      non_diffuse[static_cast<size_t>(s.material)] = 1;
  }
  for (size_t i = elements_.size(); i-- > 0;) {  // children come after their parents
    Element& e = elements_[i];
    exitance_[i] = surfaces_[static_cast<size_t>(e.surface)].exitance;
    if (e.first_child < 0) continue;
    Color sum(0.0);
    for (int c = 0; c < 4; ++c) {
      const size_t k = static_cast<size_t>(e.first_child + c);
      sum += elements_[k].area * reflectance_[k];
    }
    reflectance_[i] = sum / e.area;
  }
  for (size_t i = 0; i < non_diffuse.size(); ++i)
    if (non_diffuse[i]) non_diffuse_.push_back(scene.materials[i].name);
  if (!non_diffuse_.empty())
    log_warning(
        "radiosity: non-diffuse material(s) {} are treated as diffuse with their diffuse "
        "coefficient k_d",
        fmt::join(non_diffuse_, ", "));
}

}  // namespace candela
