#include "candela/radiosity/indirect_field.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <atomic>

#include "candela/core/rng.h"
#include "candela/core/sampling.h"

namespace candela {

Coverage leaf_coverage(const PatchMesh& mesh, const Accel& accel, int points, int rays,
                       uint64_t seed) {
  const size_t n = mesh.leaves().size();
  Coverage out;
  out.uncovered.assign(n, 0.0);
  out.centre.assign(n, Vec3(0.0));
  const int side = std::max(1, points), count = std::max(1, rays);
  std::atomic<uint64_t> traced{0};
  std::atomic<int> covered{0};
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 16), [&](const tbb::blocked_range<size_t>& r) {
    uint64_t local = 0;
    for (size_t i = r.begin(); i != r.end(); ++i) {
      const Element& e = mesh.element(mesh.leaves()[i]);
      Vec3 t1, t2;
      orthonormal_basis(e.normal, t1, t2);
      Vec3 sum(0.0);
      int good = 0;
      for (int p = 0; p < side * side; ++p) {
        const Vec2 u((p % side + 0.5) / side, (p / side + 0.5) / side);
        const Vec3 x = e.sample(u);
        const auto pattern = static_cast<uint32_t>(hash_combine(seed, hash_combine(i, p)));
        int back = 0;
        for (int k = 0; k < count; ++k) {
          const Vec2 ud =
              cmj_sample(static_cast<uint32_t>(k), static_cast<uint32_t>(count), pattern);
          const Vec3 l = sample_cosine_hemisphere(ud);
          ++local;
          const std::optional<Hit> h =
              accel.intersect(spawn_ray(x, e.normal, l.x * t1 + l.y * t2 + l.z * e.normal));
          back += h && !h->front_face;
        }
        if (back <= kCoveredBackFraction * count) {
          sum += x;
          ++good;
        }
      }
      out.uncovered[i] = static_cast<double>(good) / (side * side);
      out.centre[i] = good > 0 ? sum / static_cast<double>(good) : e.centroid;
      if (good == 0) ++covered;
    }
    traced += local;
  });
  out.rays = traced.load();
  out.covered_leaves = covered.load();
  // Scenes whose closed objects face inwards would look covered everywhere: then nothing is.
  if (2 * out.covered_leaves > static_cast<int>(n)) {
    for (size_t i = 0; i < n; ++i) {
      out.uncovered[i] = 1.0;
      out.centre[i] = mesh.element(mesh.leaves()[i]).centroid;
    }
    out.covered_leaves = 0;
  }
  return out;
}

IndirectField gather_indirect_field(const PatchMesh& mesh, const Accel& accel,
                                    const DirectLights& lights, const EmitterSampler& emitters,
                                    std::span<const Color> reflected,
                                    std::span<const Color> first_bounce, int rays, uint64_t seed) {
  const size_t n = mesh.leaves().size();
  IndirectField out;
  out.from_patches.assign(4 * n, Color(0.0));
  out.environment.assign(4 * n, Color(0.0));
  out.uncovered.assign(4 * n, 0.0);
  const int count = std::max(1, rays);
  std::atomic<uint64_t> traced{0};
  std::atomic<int> covered{0};
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 16), [&](const tbb::blocked_range<size_t>& r) {
    uint64_t local = 0;
    for (size_t i = r.begin(); i != r.end(); ++i) {
      const Element& e = mesh.element(mesh.leaves()[i]);
      Vec3 t1, t2;
      orthonormal_basis(e.normal, t1, t2);
      const auto corners = e.corners();
      int good = 0;
      for (int p = 0; p < e.corner_count(); ++p) {
        // Near corner p, kCornerInset of the way to the centroid.
        const Vec3 x = corners[static_cast<size_t>(p)] +
                       kCornerInset * (e.centroid - corners[static_cast<size_t>(p)]);
        const auto pattern = static_cast<uint32_t>(hash_combine(seed, hash_combine(i, p)));
        Color hp(0.0), he(0.0);
        int back = 0;
        for (int k = 0; k < count; ++k) {
          const Vec2 ud =
              cmj_sample(static_cast<uint32_t>(k), static_cast<uint32_t>(count), pattern);
          const Vec3 l = sample_cosine_hemisphere(ud);
          const Ray g = spawn_ray(x, e.normal, l.x * t1 + l.y * t2 + l.z * e.normal);
          ++local;
          const std::optional<Hit> h = accel.intersect(g);
          if (!h) {
            he += lights.environment(g.direction);
            continue;
          }
          back += !h->front_face;
          const PatchLocation loc = mesh.locate(*h);
          if (loc.element < 0) continue;
          const size_t leaf = static_cast<size_t>(mesh.element(loc.element).leaf);
          if (first_bounce.empty()) {
            hp += reflected[leaf];
            continue;
          }
          const Color rho = mesh.reflectance()[static_cast<size_t>(loc.element)];
          const Vec2 un = cmj_sample(static_cast<uint32_t>(k), static_cast<uint32_t>(count),
                                     pattern ^ 0x9e3779b9u);
          const double u_pick = static_cast<double>(hash_combine(pattern, k) >> 11) * 0x1.0p-53;
          const Vec3 n2 = mesh.element(loc.element).normal;
          hp += glm::max(Color(0.0), reflected[leaf] - first_bounce[leaf]) +
                rho * direct_irradiance_at(accel, lights, emitters, h->p, n2, u_pick, un, &local);
        }
        // Cosine sampling: H = pi E[L]; L = (B - E) / pi at patches.
        const size_t slot = 4 * i + static_cast<size_t>(p);
        out.from_patches[slot] = hp / static_cast<double>(count);
        out.environment[slot] = he * (kPi / static_cast<double>(count));
        const bool ok = back <= kCoveredBackFraction * count;
        out.uncovered[slot] = ok ? 1.0 : 0.0;
        good += ok;
      }
      if (good == 0) ++covered;
    }
    traced += local;
  });
  out.rays = traced.load();
  out.covered_leaves = covered.load();
  return out;
}

}  // namespace candela
