#include "candela/radiosity/hemicube.h"

#include <algorithm>
#include <optional>

namespace candela {

Hemicube::Hemicube(int resolution) : n_(std::max(2, resolution + (resolution & 1))) {
  const int n = n_, half = n_ / 2;
  const double step = 2.0 / n, da = step * step;
  const size_t cells = static_cast<size_t>(n * n + 4 * n * half);
  point_.resize(cells);
  raw_.resize(cells);
  neighbours_.resize(cells);
  // Top face: cell i + n j at (x, y, 1).
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = -1.0 + (i + 0.5) * step, y = -1.0 + (j + 0.5) * step;
      const size_t c = static_cast<size_t>(i + n * j);
      point_[c] = Vec3(x, y, 1.0);
      const double q = x * x + y * y + 1.0;
      raw_[c] = da / (kPi * q * q);  // Cohen & Greenberg 1985, top face
      raw_top_ += raw_[c];
      neighbours_[c] = {i > 0 ? int(c) - 1 : -1, i < n - 1 ? int(c) + 1 : -1,
                        j > 0 ? int(c) - n : -1, j < n - 1 ? int(c) + n : -1};
    }
  // Sides +x, -x, +y, -y: cell base + a + n b, a along the face's horizontal axis, b up.
  for (int f = 0; f < 4; ++f) {
    const int base = n * n + f * n * half;
    for (int b = 0; b < half; ++b)
      for (int a = 0; a < n; ++a) {
        const double t = -1.0 + (a + 0.5) * step, z = (b + 0.5) * step;
        const size_t c = static_cast<size_t>(base + a + n * b);
        const double s = (f == 0 || f == 2) ? 1.0 : -1.0;
        point_[c] = f < 2 ? Vec3(s, t, z) : Vec3(t, s, z);
        const double q = t * t + z * z + 1.0;
        raw_[c] = z * da / (kPi * q * q);  // Cohen & Greenberg 1985, side faces
        if (f == 0) raw_side_ += raw_[c];
        neighbours_[c] = {a > 0 ? int(c) - 1 : -1, a < n - 1 ? int(c) + 1 : -1,
                          b > 0 ? int(c) - n : -1, b < half - 1 ? int(c) + n : -1};
      }
  }
  double total = 0.0;
  for (double d : raw_) total += d;
  delta_.resize(cells);
  for (size_t c = 0; c < cells; ++c) delta_[c] = raw_[c] / total;
  max_delta_ = da / (kPi * total);  // dF at the top centre (x = y = 0), normalised
}

uint64_t Hemicube::item_buffer(const Accel& accel, const PatchMesh& mesh, const Vec3& x,
                               const Vec3& n, std::vector<int>& items) const {
  Vec3 t1, t2;
  orthonormal_basis(n, t1, t2);
  const size_t cells = point_.size();
  uint64_t traced = cells;
  thread_local std::vector<Ray> rays;
  thread_local std::vector<std::optional<Hit>> hits;
  items.assign(cells, -1);
  constexpr size_t kBatch = 256;
  rays.resize(kBatch);
  hits.resize(kBatch);
  for (size_t start = 0; start < cells; start += kBatch) {
    const size_t count = std::min(kBatch, cells - start);
    for (size_t i = 0; i < count; ++i) {
      const Vec3& q = point_[start + i];
      rays[i] = spawn_ray(x, n, glm::normalize(q.x * t1 + q.y * t2 + q.z * n));
    }
    accel.intersect_coherent(std::span<const Ray>(rays.data(), count),
                             std::span<std::optional<Hit>>(hits.data(), count));
    for (size_t i = 0; i < count; ++i) {
      if (!hits[i]) {
        // A ray exactly through an edge shared by two surfaces can slip between them (Embree
        // is not watertight there, and hemicube cells of symmetric scenes do hit edges
        // exactly): such a miss is traced again, turned by 1e-7 radians.
        const Vec3 d = rays[i].direction + 1e-7 * (t1 + 0.61803 * t2);
        hits[i] = accel.intersect(spawn_ray(x, n, glm::normalize(d)));
        ++traced;
        if (!hits[i]) continue;
      }
      const PatchLocation loc = mesh.locate(*hits[i]);
      if (loc.element >= 0) items[start + i] = mesh.element(loc.element).leaf;
    }
  }
  return traced;
}

uint64_t Hemicube::accumulate(const Accel& accel, const PatchMesh& mesh, const Vec3& x,
                              const Vec3& n, double weight, std::span<double> row,
                              std::span<double> bound) const {
  thread_local std::vector<int> items;
  const uint64_t traced = item_buffer(accel, mesh, x, n, items);
  const size_t cells = point_.size();
  for (size_t c = 0; c < cells; ++c)
    if (items[c] >= 0) {
      row[static_cast<size_t>(items[c])] += weight * delta_[c];
      if (!bound.empty()) bound[static_cast<size_t>(items[c])] += 2e-5 * weight * delta_[c];
    }
  if (!bound.empty()) {
    for (size_t c = 0; c < cells; ++c) {
      int seen[5] = {items[c], -1, -1, -1, -1};
      int distinct = 1;
      for (int k : neighbours_[c]) {
        if (k < 0) continue;
        const int item = items[static_cast<size_t>(k)];
        if (std::find(seen, seen + distinct, item) == seen + distinct) seen[distinct++] = item;
      }
      if (distinct == 1) continue;  // inside one item: exact up to the midpoint rule
      for (int i = 0; i < distinct; ++i)
        if (seen[i] >= 0) bound[static_cast<size_t>(seen[i])] += 0.5 * weight * delta_[c];
    }
    // The corner allowance, once for every patch in sight.
    std::vector<char> in_sight(row.size(), 0);
    for (size_t c = 0; c < cells; ++c)
      if (items[c] >= 0) in_sight[static_cast<size_t>(items[c])] = 1;
    for (size_t k = 0; k < row.size(); ++k)
      if (in_sight[k])
        bound[k] += weight * 2.0 * mesh.element(mesh.leaves()[k]).corner_count() * max_delta_;
  }
  return traced;
}

}  // namespace candela
