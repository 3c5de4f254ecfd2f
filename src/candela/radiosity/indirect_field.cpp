#include "candela/radiosity/indirect_field.h"

#include <tbb/blocked_range.h>

#include <atomic>

#include "candela/core/render_control.h"
#include "candela/core/rng.h"
#include "candela/core/sampling.h"
#include "candela/core/tbb_loops.h"

namespace candela {

namespace {

// Calls visit(i, element, t1, t2, rays) for every leaf i, in parallel (each leaf's work reads only
// its own random streams, so the results do not depend on the thread count), with (t1, t2, normal)
// the element's frame; visit adds the rays it traces to `rays` and returns true when the leaf is
// wholly covered. Returns the rays traced and the covered leaves.
template <class Visit>
std::pair<uint64_t, int> for_each_leaf(const PatchMesh& mesh, const Visit& visit) {
  std::atomic<uint64_t> traced{0};
  std::atomic<int> covered{0};
  const size_t n = mesh.leaves().size();
  const std::atomic<bool>* stop = current_stop_flag();  // Ctrl-C or --time: the render won't run
  tbb_parallel_for(tbb::blocked_range<size_t>(0, n, 16), [&](const tbb::blocked_range<size_t>& r) {
    if (stop->load()) return;
    uint64_t local = 0;
    for (size_t i = r.begin(); i != r.end(); ++i) {
      const Element& e = mesh.element(mesh.leaves()[i]);
      Vec3 t1, t2;
      orthonormal_basis(e.normal, t1, t2);
      if (visit(i, e, t1, t2, local)) ++covered;
    }
    traced += local;
  });
  return {traced.load(), covered.load()};
}

// Ray k of `count` cosine-distributed rays from x on element e (frame t1, t2, e.normal), the
// directions an Owen-scrambled (0,2)-sequence with scramble `pattern`.
Ray cosine_ray(const Element& e, const Vec3& t1, const Vec3& t2, const Vec3& x, int k, int count,
               uint32_t pattern) {
  const Vec2 ud = cmj_sample(static_cast<uint32_t>(k), static_cast<uint32_t>(count), pattern);
  const Vec3 l = sample_cosine_hemisphere(ud);
  return spawn_ray(x, e.normal, l.x * t1 + l.y * t2 + l.z * e.normal);
}

}  // namespace

Coverage leaf_coverage(const PatchMesh& mesh, const Accel& accel, int points, int rays,
                       uint64_t seed) {
  const size_t n = mesh.leaves().size();
  Coverage out;
  out.uncovered.assign(n, 0.0);
  out.centre.assign(n, Vec3(0.0));
  const int side = std::max(1, points), count = std::max(1, rays);
  const auto [rays_traced, covered_leaves] = for_each_leaf(
      mesh, [&](size_t i, const Element& e, const Vec3& t1, const Vec3& t2, uint64_t& local) {
        Vec3 sum(0.0);
        int good = 0;
        for (int p = 0; p < side * side; ++p) {
          const Vec2 u((p % side + 0.5) / side, (p / side + 0.5) / side);
          const Vec3 x = e.sample(u);
          const auto pattern = static_cast<uint32_t>(hash_combine(seed, hash_combine(i, p)));
          int back = 0;
          for (int k = 0; k < count; ++k) {
            ++local;
            const std::optional<Hit> h =
                accel.intersect(cosine_ray(e, t1, t2, x, k, count, pattern));
            back += h && !h->front_face;
          }
          if (back <= kCoveredBackFraction * count) {
            sum += x;
            ++good;
          }
        }
        out.uncovered[i] = static_cast<double>(good) / (side * side);
        out.centre[i] = good > 0 ? sum / static_cast<double>(good) : e.centroid;
        return good == 0;
      });
  out.rays = rays_traced;
  out.covered_leaves = covered_leaves;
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
  const auto [rays_traced, covered_leaves] = for_each_leaf(
      mesh, [&](size_t i, const Element& e, const Vec3& t1, const Vec3& t2, uint64_t& local) {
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
            const Ray g = cosine_ray(e, t1, t2, x, k, count, pattern);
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
        return good == 0;
      });
  out.rays = rays_traced;
  out.covered_leaves = covered_leaves;
  return out;
}

}  // namespace candela
