// Point location in the patch quadtrees: a hit on the patch scene -> its surface (by shape,
// triangle and side) -> the root of the surface's grid at the point's (u, v) -> down the tree by
// (u, v) alone (patch_mesh.h explains why that needs no geometry). And the grid of a surface.
#include <algorithm>
#include <cmath>
#include <vector>

#include "candela/radiosity/patch_mesh.h"

namespace candela {

Vec2 frame_coordinates(const Vec3& origin, const Vec3& e1, const Vec3& e2, const Vec3& p) {
  // Normal equations of p - origin = u e1 + v e2.
  const Vec3 d = p - origin;
  const double a = glm::dot(e1, e1), b = glm::dot(e1, e2), c = glm::dot(e2, e2);
  const double r1 = glm::dot(e1, d), r2 = glm::dot(e2, d);
  const double det = a * c - b * b;
  if (det <= 0.0) return Vec2(0.0);
  return Vec2((c * r1 - b * r2) / det, (a * r2 - b * r1) / det);
}

std::pair<int, int> grid_and_depth(double area, double target, int max_grid) {
  const double want = target > 0.0 ? std::ceil(std::sqrt(area / target) - 1e-9) : 1.0;
  const long n_target = std::max(1L, static_cast<long>(std::min(want, 1e6)));
  long best_n = -1;
  int best_m = 1, best_d = 0;
  // Every (m, d) with m 2^d >= n_target: the smallest n, then among n within 1/8 of it the
  // deepest tree (fewest roots: hierarchical linking starts between roots).
  struct Candidate {
    long n;
    int m, d;
  };
  std::vector<Candidate> candidates;
  for (int d = 0; d < 24; ++d) {
    const long step = 1L << d;
    const long m = (n_target + step - 1) / step;
    if (m <= max_grid) candidates.push_back({m * step, static_cast<int>(m), d});
    if (m == 1) break;
  }
  for (const Candidate& c : candidates)
    if (best_n < 0 || c.n < best_n) best_n = c.n;
  for (const Candidate& c : candidates)
    if (8 * c.n <= 9 * best_n && c.d >= best_d) {
      best_m = c.m;
      best_d = c.d;
    }
  return {best_m, best_d};
}

int PatchMesh::surface_of(int shape, int triangle, bool front_face) const {
  if (shape < 0 || static_cast<size_t>(shape) >= side_offset_.size() || triangle < 0) return -1;
  const size_t i = static_cast<size_t>(side_offset_[static_cast<size_t>(shape)] + 2 * triangle +
                                       (front_face ? 0 : 1));
  return i < side_table_.size() ? side_table_[i] : -1;
}

PatchLocation PatchMesh::locate_root(int surface, double u, double v) const {
  const Surface& s = surfaces_[static_cast<size_t>(surface)];
  const int m = s.grid;
  u = std::clamp(u, 0.0, 1.0);
  v = std::clamp(v, 0.0, 1.0);
  if (s.triangle && u + v > 1.0) {
    const double scale = 1.0 / (u + v);
    u *= scale;
    v *= scale;
  }
  const double U = u * m, V = v * m;
  int i = std::min(static_cast<int>(U), m - 1), j = std::min(static_cast<int>(V), m - 1);
  double fu = U - i, fv = V - j;
  const int* table = &root_table_[static_cast<size_t>(s.root_table)];
  if (!s.triangle) return {table[2 * (j * m + i)], fu, fv};
  // Up triangle (i, j) has corners at grid points (i, j), (i+1, j), (i, j+1); the down triangle
  // (i, j) at (i+1, j+1), (i, j+1), (i+1, j) with the edges reversed.
  while (i + j > m - 1) {  // only on the hypotenuse, by rounding
    if (i > 0) {
      --i;
      fu += 1.0;
    } else {
      --j;
      fv += 1.0;
    }
  }
  if (fu + fv > 1.0 && i + j <= m - 2) return {table[2 * (j * m + i) + 1], 1.0 - fu, 1.0 - fv};
  return {table[2 * (j * m + i)], fu, fv};
}

PatchLocation PatchMesh::descend(int e, double u, double v) const {
  for (;;) {
    const Element& el = elements_[static_cast<size_t>(e)];
    if (el.first_child < 0) return {e, u, v};
    if (!el.triangle) {
      const int bu = u >= 0.5, bv = v >= 0.5;
      e = el.first_child + bu + 2 * bv;
      u = 2.0 * u - bu;
      v = 2.0 * v - bv;
    } else if (u >= 0.5) {
      e = el.first_child + 1;
      u = 2.0 * u - 1.0;
      v = 2.0 * v;
    } else if (v >= 0.5) {
      e = el.first_child + 2;
      u = 2.0 * u;
      v = 2.0 * v - 1.0;
    } else if (u + v < 0.5) {
      e = el.first_child;
      u = 2.0 * u;
      v = 2.0 * v;
    } else {
      e = el.first_child + 3;  // the inverted middle triangle
      u = 1.0 - 2.0 * u;
      v = 1.0 - 2.0 * v;
    }
  }
}

PatchLocation PatchMesh::locate(int surface, const Vec3& p) const {
  const Surface& s = surfaces_[static_cast<size_t>(surface)];
  const Vec2 uv = frame_coordinates(s.origin, s.e1, s.e2, p);
  const PatchLocation root = locate_root(surface, uv.x, uv.y);
  return descend(root.element, root.u, root.v);
}

PatchLocation PatchMesh::locate(const Hit& hit) const {
  const int s = surface_of(hit.shape, hit.primitive, hit.front_face);
  if (s < 0) return {};
  return locate(s, hit.p);
}

Vec2 PatchMesh::surface_uv(int surface, const Vec3& p) const {
  const Surface& s = surfaces_[static_cast<size_t>(surface)];
  const Vec2 uv = frame_coordinates(s.origin, s.e1, s.e2, p);
  return s.uv_origin + uv.x * s.uv_e1 + uv.y * s.uv_e2;
}

}  // namespace candela

namespace candela {

double estimate_leaf_count(std::span<const double> surface_areas, double sphere_area, double target,
                           int max_grid) {
  double n = sphere_area / target;
  for (double a : surface_areas) {
    const auto [m, d] = grid_and_depth(a, target, max_grid);
    const double side = static_cast<double>(m) * static_cast<double>(1L << d);
    n += side * side;
  }
  return n;
}

double mesh_bytes_per_leaf() {
  // A complete quadtree over the leaves has 4/3 as many elements, each with its reflectance and
  // exitance; the leaf index; and the integrator's per-patch vectors (reflectance, emission,
  // area, direct irradiance, coverage, the solution and the solvers' work vectors: about ten
  // colours, integrators/radiosity.cpp, radiosity/solvers.cpp).
  return 4.0 / 3.0 * (sizeof(Element) + 2.0 * sizeof(Color)) + sizeof(int) + 10.0 * sizeof(Color);
}

}  // namespace candela
