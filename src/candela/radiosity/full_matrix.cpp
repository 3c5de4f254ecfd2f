#include "candela/radiosity/full_matrix.h"

#include <tbb/blocked_range.h>

#include <chrono>

#include "candela/core/render_control.h"
#include "candela/core/rng.h"
#include "candela/core/tbb_loops.h"
#include "candela/radiosity/hemicube.h"
#include "candela/radiosity/polygon_form_factor.h"
#include "candela/radiosity/raycast_form_factor.h"

namespace candela {

double FormFactorMatrix::row_sum(int i) const {
  double s = 0.0;
  for (int k = 0; k < n; ++k) s += at(i, k);
  return s;
}

std::vector<std::pair<Vec3, double>> hemicube_placements(const Element& e, int points) {
  if (points <= 1) return {{e.centroid, 1.0}};  // Cohen & Greenberg 1985: one, at the centre
  std::vector<std::pair<Vec3, double>> out;
  for (const WeightedPoint& q : element_quadrature(e, points)) out.push_back({q.p, q.w});
  return out;
}

FormFactorMatrix compute_form_factor_matrix(const PatchMesh& mesh, const Accel& accel,
                                            const FormFactorOptions& options,
                                            const std::atomic<bool>* cancel) {
  if (!cancel) cancel = current_stop_flag();  // Ctrl-C or --time (core/render_control.h)
  const auto t0 = std::chrono::steady_clock::now();
  FormFactorMatrix m;
  m.n = mesh.leaf_count();
  const size_t n = static_cast<size_t>(m.n);
  m.f.assign(n * n, 0.0f);
  std::atomic<uint64_t> rays{0}, evaluations{0};
  const std::vector<int>& leaves = mesh.leaves();
  std::unique_ptr<Hemicube> hemicube;
  if (options.method == FormFactorMethod::kHemicube)
    hemicube = std::make_unique<Hemicube>(options.hemicube_res);

  tbb_parallel_for(tbb::blocked_range<size_t>(0, n, 1), [&](const tbb::blocked_range<size_t>& r) {
    std::vector<double> row(n);
    uint64_t local_rays = 0, local_evals = 0;
    for (size_t i = r.begin(); i != r.end(); ++i) {
      if (cancel && cancel->load()) return;
      const Element& ej = mesh.element(leaves[i]);
      std::fill(row.begin(), row.end(), 0.0);
      if (hemicube) {
        auto placements = hemicube_placements(ej, options.hemicube_points);
        if (options.hemicube_points <= 1 && i < options.hemicube_at.size())
          placements[0].first = options.hemicube_at[i];
        for (const auto& [x, w] : placements)
          local_rays += hemicube->accumulate(accel, mesh, x, ej.normal, w, row, {});
        local_evals += n;
      } else {
        for (size_t k = 0; k < n; ++k) {
          if (k == i) continue;
          const Element& ek = mesh.element(leaves[k]);
          if (options.method == FormFactorMethod::kAnalytic) {
            row[k] = analytic_form_factor(ej, ek, options.analytic_order);
          } else {
            const FormFactorEstimate e = raycast_form_factor(
                accel, ej, ek, options.raycast_samples, options.raycast_samples,
                hash_combine(options.seed, i), hash_combine(options.seed, hash_combine(i, k)));
            row[k] = e.value;
            local_rays += e.rays;
          }
          ++local_evals;
        }
      }
      row[i] = 0.0;  // F_ii = 0 for flat patches
      float* out = &m.f[i * n];
      for (size_t k = 0; k < n; ++k) out[k] = static_cast<float>(row[k]);
    }
    rays += local_rays;
    evaluations += local_evals;
  });
  m.rays = rays.load();
  m.evaluations = evaluations.load();
  m.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return m;
}

}  // namespace candela
