// The patches of `radiosity` (the seed chapter, section 6.5.3): every shape broken into small
// flat elements, kept in quadtrees so that hierarchical radiosity (Hanrahan, Salzman & Aupperle
// 1991) and the full-matrix method share one discretisation.
//
//   Surface  one flat input primitive seen from one side: a mesh triangle, or a parallelogram
//            where two consecutive triangles of a mesh form one (every quad, the Cornell walls).
//            Spheres are tessellated into triangles first. Each side that can receive light
//            (see meshing.cpp) is its own Surface, with its own normal and radiosity.
//   Element  a flat triangle or parallelogram origin + u e1 + v e2: a Surface is split into an
//            m x m grid of roots (m^2 sub-triangles for a triangle), each root a complete
//            quadtree of depth d, so that every leaf (a patch) has area <= the target
//            (`radiosity.patch_area`, or total area / `radiosity.patches`).
//
// Children of a parallelogram are its four half-size copies; children of a triangle are the
// three corner triangles and the inverted middle one, all with the parent's orientation, so a
// point's (u, v) in a parent gives the child and the (u, v) in it without any geometry.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "candela/core/spectrum.h"
#include "candela/geometry/ray.h"
#include "candela/scene/scene.h"

namespace candela {

struct Surface {
  int shape = -1;                      // index into Scene::shapes (and the patch scene's shapes)
  std::array<int, 2> triangles{};      // its triangles in that shape ([1] = -1 for a triangle)
  int material = -1;                   // index into Scene::materials
  bool triangle = true;                // false: a parallelogram
  bool back = false;                   // the back side of the primitive (normal flipped)
  Vec3 origin{0.0}, e1{0.0}, e2{0.0};  // corners as for Element, counter-clockwise from this side
  Vec3 normal{0.0};                    // unit, on this side
  double area = 0.0;
  Vec2 uv_origin{0.0}, uv_e1{0.0}, uv_e2{0.0};  // texture coordinates, affine over the surface
  Color exitance{0.0};  // emitted radiosity E = pi L_e from this side (W/m^2)
  int grid = 1;         // m: the roots form an m x m grid (parallelogram) or m^2 triangles
  int depth = 0;        // d: every root is a complete quadtree of this depth
  int root_table = 0;   // offset into PatchMesh::root_table (m*m*2 entries)
};

struct Element {
  Vec3 origin{0.0}, e1{0.0}, e2{0.0};  // points origin + u e1 + v e2
  Vec3 normal{0.0};                    // unit: normalize(e1 x e2), the surface side's normal
  Vec3 centroid{0.0};
  double area = 0.0;
  int surface = -1;
  int parent = -1;
  int first_child = -1;  // the four children are first_child .. first_child + 3; -1: a leaf
  int leaf = -1;         // index among the leaves (the patches), -1 for inner nodes
  int level = 0;         // 0 for roots
  bool triangle = true;

  Vec3 point(double u, double v) const { return origin + u * e1 + v * e2; }
  int corner_count() const { return triangle ? 3 : 4; }
  // Corners counter-clockwise seen from the element's side.
  std::array<Vec3, 4> corners() const {
    return triangle ? std::array<Vec3, 4>{origin, origin + e1, origin + e2, origin + e2}
                    : std::array<Vec3, 4>{origin, origin + e1, origin + e1 + e2, origin + e2};
  }
  // A point uniformly distributed over the element from u in [0,1)^2 (triangles by folding the
  // unit square along its diagonal, which keeps stratification of u).
  Vec3 sample(const Vec2& u) const {
    if (!triangle || u.x + u.y <= 1.0) return point(u.x, u.y);
    return point(1.0 - u.x, 1.0 - u.y);
  }
};

// Where a point lies: the leaf element containing it and its (u, v) there.
struct PatchLocation {
  int element = -1;
  double u = 0.0, v = 0.0;
};

struct MeshingOptions {
  double patch_area = 0.0;  // > 0: leaves at most this large
  int patches = 2000;       // else: about this many leaves over all surfaces
  int max_grid = 16;        // largest m of the root grid
  // The setting that sized the patches, for the memory check's message (core/memory_budget.h).
  std::string where = "/render/radiosity/patches";
};

class PatchMesh {
 public:
  // Meshes every shape of `scene` (which must outlive the mesh). Non-diffuse materials take their
  // OpenGL diffuse coefficient k_d as reflectance; their names are in non_diffuse_materials().
  PatchMesh(const Scene& scene, const MeshingOptions& options);
  PatchMesh(const PatchMesh&) = delete;
  PatchMesh& operator=(const PatchMesh&) = delete;

  const Scene& scene() const { return *scene_; }
  // The geometry as triangle meshes only (spheres tessellated), one shape per scene shape with
  // the same index and the scene's materials: build an Accel on it for every ray the radiosity
  // code traces, so that rays and patches agree exactly.
  const Scene& patch_scene() const { return *patch_scene_; }

  const std::vector<Surface>& surfaces() const { return surfaces_; }
  const std::vector<Element>& elements() const { return elements_; }
  const Element& element(int i) const { return elements_[static_cast<size_t>(i)]; }
  const std::vector<int>& roots() const { return roots_; }
  // Element index of leaf (patch) i.
  const std::vector<int>& leaves() const { return leaves_; }
  int leaf_count() const { return static_cast<int>(leaves_.size()); }
  // Per element: reflectance (k_d, area-averaged over the leaves below) and exitance E.
  const std::vector<Color>& reflectance() const { return reflectance_; }
  const std::vector<Color>& exitance() const { return exitance_; }
  double target_patch_area() const { return target_area_; }
  const std::vector<std::string>& non_diffuse_materials() const { return non_diffuse_; }

  // The surface on the side a patch-scene hit came from, or -1 (a side that can receive no
  // light, or a degenerate triangle).
  int surface_of(int shape, int triangle, bool front_face) const;
  // The leaf containing point p of surface s (clamped into it).
  PatchLocation locate(int surface, const Vec3& p) const;
  // Same, for a hit of a ray traced against the patch scene; element -1 if the side has no
  // surface.
  PatchLocation locate(const Hit& hit) const;
  // The root element at (u, v) of surface s, and (u, v) within it.
  PatchLocation locate_root(int surface, double u, double v) const;
  // Descends from element `e` at local (u, v) to the leaf below.
  PatchLocation descend(int e, double u, double v) const;
  // Texture coordinates of a point of surface s, for evaluating textured albedo.
  Vec2 surface_uv(int surface, const Vec3& p) const;

 private:
  friend struct MeshBuilder;
  const Scene* scene_;
  std::unique_ptr<Scene> patch_scene_;
  std::vector<Surface> surfaces_;
  std::vector<Element> elements_;
  std::vector<int> roots_, leaves_, root_table_;
  std::vector<int> side_offset_;  // per shape: offset into side_table_ (2 entries per triangle)
  std::vector<int> side_table_;
  std::vector<Color> reflectance_, exitance_;
  std::vector<std::string> non_diffuse_;
  double target_area_ = 0.0;
};

// (u, v) of point p in the frame origin + u e1 + v e2 (least squares, so points slightly off
// the plane project onto it).
Vec2 frame_coordinates(const Vec3& origin, const Vec3& e1, const Vec3& e2, const Vec3& p);

// The grid m and depth d of a surface of `area` meshed to leaves of at most `target`: the leaf
// side count n = m 2^d is the smallest >= ceil(sqrt(area / target)) with m <= max_grid, unless a
// deeper tree (smaller m) costs at most 1/8 more leaves per side.
std::pair<int, int> grid_and_depth(double area, double target, int max_grid);
// The leaves PatchMesh makes of surfaces of these areas and spheres of this total area at a
// target patch area (as a double: it may be far more than an int holds).
double estimate_leaf_count(std::span<const double> surface_areas, double sphere_area, double target,
                           int max_grid);
// The bytes per leaf of a PatchMesh and the integrator's per-patch state (patch_lookup.cpp).
double mesh_bytes_per_leaf();

}  // namespace candela
