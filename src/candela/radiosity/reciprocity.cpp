#include "candela/radiosity/reciprocity.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "candela/core/tbb_loops.h"

namespace candela {

double reciprocity_error(const FormFactorMatrix& F, std::span<const double> area) {
  const size_t n = static_cast<size_t>(F.n);
  std::vector<double> worst(n, 0.0), largest(n, 0.0);
  tbb_parallel_for(size_t(0), n, [&](size_t i) {
    for (size_t j = 0; j < n; ++j) {
      const double a = area[i] * F.f[i * n + j], b = area[j] * F.f[j * n + i];
      worst[i] = std::max(worst[i], std::abs(a - b));
      largest[i] = std::max(largest[i], a);
    }
  });
  const double w = n ? *std::max_element(worst.begin(), worst.end()) : 0.0;
  const double l = n ? *std::max_element(largest.begin(), largest.end()) : 0.0;
  return l > 0.0 ? w / l : 0.0;
}

ReciprocityResult enforce_reciprocity(FormFactorMatrix& F, std::span<const double> area,
                                      int max_iterations, double tolerance) {
  const auto t0 = std::chrono::steady_clock::now();
  ReciprocityResult result;
  const size_t n = static_cast<size_t>(F.n);
  // Targets t_i = min(row sum, 1), times A_i.
  std::vector<double> target(n);
  tbb_parallel_for(size_t(0), n, [&](size_t i) {
    target[i] = area[i] * std::min(1.0, F.row_sum(static_cast<int>(i)));
  });
  // 1. G = (A F + (A F)^T) / 2, in F's storage (upper and lower triangle at once), in 64 x 64
  // tiles for the transposed reads; the asymmetry before on the way.
  constexpr size_t kTile = 64;
  const size_t tiles = (n + kTile - 1) / kTile;
  std::vector<double> worst(tiles, 0.0), largest(tiles, 0.0);
  tbb_parallel_for(size_t(0), tiles, [&](size_t ti) {
    for (size_t tj = ti; tj < tiles; ++tj)
      for (size_t i = ti * kTile; i < std::min(n, (ti + 1) * kTile); ++i)
        for (size_t j = std::max(tj * kTile, i + 1); j < std::min(n, (tj + 1) * kTile); ++j) {
          const double a = area[i] * F.f[i * n + j], b = area[j] * F.f[j * n + i];
          worst[ti] = std::max(worst[ti], std::abs(a - b));
          largest[ti] = std::max(largest[ti], std::max(a, b));
          F.f[i * n + j] = F.f[j * n + i] = static_cast<float>(0.5 * (a + b));
        }
    for (size_t i = ti * kTile; i < std::min(n, (ti + 1) * kTile); ++i) F.f[i * n + i] = 0.0f;
  });
  const double l = tiles ? *std::max_element(largest.begin(), largest.end()) : 0.0;
  result.asymmetry_before = l > 0.0 ? *std::max_element(worst.begin(), worst.end()) / l : 0.0;
  // 2. Symmetric Sinkhorn scaling (Knight 2008, the symmetric case): d_i <- d_i sqrt(t_i / r_i).
  std::vector<double> d(n, 1.0), r(n);
  for (size_t i = 0; i < n; ++i)
    if (!(target[i] > 0.0)) d[i] = 0.0;  // a row of zeros stays zero, and so its column
  const auto row_sums = [&] {
    tbb_parallel_for(size_t(0), n, [&](size_t i) {
      const float* row = &F.f[i * n];
      double s = 0.0;
      for (size_t j = 0; j < n; ++j) s += row[j] * d[j];
      r[i] = d[i] * s;
    });
  };
  for (result.iterations = 0; result.iterations < max_iterations; ++result.iterations) {
    row_sums();
    double worst = 0.0;
    for (size_t i = 0; i < n; ++i) {
      if (!(r[i] > 0.0) || !(target[i] > 0.0)) continue;
      worst = std::max(worst, std::abs(r[i] / target[i] - 1.0));
    }
    if (worst <= tolerance) break;
    for (size_t i = 0; i < n; ++i)
      if (r[i] > 0.0 && target[i] > 0.0) d[i] *= std::sqrt(target[i] / r[i]);
  }
  // 3. F_ij = d_i G_ij d_j / A_i.
  tbb_parallel_for(size_t(0), n, [&](size_t i) {
    float* row = &F.f[i * n];
    const double s = area[i] > 0.0 ? d[i] / area[i] : 0.0;
    for (size_t j = 0; j < n; ++j) row[j] = static_cast<float>(s * row[j] * d[j]);
  });
  for (size_t i = 0; i < n; ++i)
    if (area[i] > 0.0)
      result.row_error = std::max(result.row_error,
                                  std::abs(F.row_sum(static_cast<int>(i)) - target[i] / area[i]));
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace candela

namespace candela {

RowNormalisation normalise_row_sums(FormFactorMatrix& F, double tolerance) {
  RowNormalisation r;
  const size_t n = static_cast<size_t>(F.n);
  for (size_t i = 0; i < n; ++i) {
    const double sum = F.row_sum(static_cast<int>(i));
    r.largest = std::max(r.largest, sum);
    if (!(sum > 1.0 + tolerance)) continue;
    ++r.rows;
    const float scale = static_cast<float>(1.0 / sum);
    for (size_t k = 0; k < n; ++k) F.f[i * n + k] *= scale;
  }
  return r;
}

}  // namespace candela
