// DensityGrid: pbrt-v4's SampledGrid (util/containers.h, SampledGrid::Lookup and MaxValue) over
// the box [lo, hi] in medium space.
#include "candela/scene/density_grid.h"

#include <algorithm>
#include <cmath>

namespace candela {
namespace {

// p in the grid's sample coordinates: sample (i, j, k) sits at (i, j, k); cell centres of the
// lattice over [lo, hi] (pbrt-v4 SampledGrid::Lookup, p * n - 0.5 in [0,1]^3 coordinates).
Vec3 to_sample_coords(const DensityGrid& g, const Vec3& p) {
  const Vec3 u = (p - g.lo) / (g.hi - g.lo);
  return {u.x * g.nx - 0.5, u.y * g.ny - 0.5, u.z * g.nz - 0.5};
}

double lerp(double t, double a, double b) {
  return (1.0 - t) * a + t * b;
}

}  // namespace

float DensityGrid::at(int x, int y, int z) const {
  if (x < 0 || y < 0 || z < 0 || x >= nx || y >= ny || z >= nz) return 0.0f;
  return values[(static_cast<size_t>(z) * ny + y) * nx + x];
}

double DensityGrid::lookup(const Vec3& p) const {
  if (empty()) return 0.0;
  // 0 outside [lo, hi]: pbrt-v4's GridMedium only looks the grid up inside its bounds (it clips
  // every ray to them), so the density steps from half the boundary sample to 0 at the bounds.
  if (!(p.x >= lo.x && p.y >= lo.y && p.z >= lo.z && p.x <= hi.x && p.y <= hi.y && p.z <= hi.z))
    return 0.0;
  const Vec3 s = to_sample_coords(*this, p);
  const int x = static_cast<int>(std::floor(s.x));
  const int y = static_cast<int>(std::floor(s.y));
  const int z = static_cast<int>(std::floor(s.z));
  const double dx = s.x - x, dy = s.y - y, dz = s.z - z;
  // Trilinear interpolation (pbrt 4e section 11.4.1, SampledGrid::Lookup).
  const double d00 = lerp(dx, at(x, y, z), at(x + 1, y, z));
  const double d10 = lerp(dx, at(x, y + 1, z), at(x + 1, y + 1, z));
  const double d01 = lerp(dx, at(x, y, z + 1), at(x + 1, y, z + 1));
  const double d11 = lerp(dx, at(x, y + 1, z + 1), at(x + 1, y + 1, z + 1));
  return lerp(dz, lerp(dy, d00, d10), lerp(dy, d01, d11));
}

double DensityGrid::max_value() const {
  if (empty()) return 0.0;
  return *std::max_element(values.begin(), values.end());
}

double DensityGrid::max_in_box(const Vec3& a, const Vec3& b) const {
  if (empty()) return 0.0;
  // Sample i has weight > 0 in lookup() only for sample coordinates s in (i - 1, i + 1), so a
  // box [sa, sb] meets the samples floor(sa) .. ceil(sb) (pbrt-v4 SampledGrid::MaxValue takes
  // floor(sb) + 1, one more when sb is an integer). The same to_sample_coords as lookup() keeps
  // the bound exact under rounding: the map is monotonic in p.
  const Vec3 sa = to_sample_coords(*this, glm::min(a, b));
  const Vec3 sb = to_sample_coords(*this, glm::max(a, b));
  auto first = [](double s) { return std::isfinite(s) ? std::floor(s) : (s < 0 ? -1e9 : 1e9); };
  auto last = [](double s) { return std::isfinite(s) ? std::ceil(s) : (s < 0 ? -1e9 : 1e9); };
  const int x0 = static_cast<int>(std::clamp(first(sa.x), -1.0, double(nx)));
  const int y0 = static_cast<int>(std::clamp(first(sa.y), -1.0, double(ny)));
  const int z0 = static_cast<int>(std::clamp(first(sa.z), -1.0, double(nz)));
  const int x1 = static_cast<int>(std::clamp(last(sb.x), -1.0, double(nx)));
  const int y1 = static_cast<int>(std::clamp(last(sb.y), -1.0, double(ny)));
  const int z1 = static_cast<int>(std::clamp(last(sb.z), -1.0, double(nz)));
  float m = 0.0f;
  for (int z = std::max(z0, 0); z <= std::min(z1, nz - 1); ++z)
    for (int y = std::max(y0, 0); y <= std::min(y1, ny - 1); ++y)
      for (int x = std::max(x0, 0); x <= std::min(x1, nx - 1); ++x) m = std::max(m, at(x, y, z));
  return m;
}

}  // namespace candela
