#include "candela/radiosity/solvers.h"

#include <tbb/blocked_range.h>

#include <chrono>

#include "candela/core/error.h"
#include "candela/core/log.h"
#include "candela/core/tbb_loops.h"

namespace candela {

Color gather_row(const FormFactorMatrix& F, size_t i, std::span<const Color> B) {
  const float* row = &F.f[i * static_cast<size_t>(F.n)];
  double r = 0.0, g = 0.0, b = 0.0;
  for (size_t k = 0; k < B.size(); ++k) {
    const double f = row[k];
    r += f * B[k].r;
    g += f * B[k].g;
    b += f * B[k].b;
  }
  return Color(r, g, b);
}

double max_channel(std::span<const Color> v) {
  double m = 0.0;
  for (const Color& c : v) m = std::max(m, max_component(glm::abs(c)));
  return m;
}

namespace {

void transpose(FormFactorMatrix& F) {
  const size_t n = static_cast<size_t>(F.n);
  constexpr size_t kBlock = 64;
  tbb_parallel_for(size_t(0), (n + kBlock - 1) / kBlock, [&](size_t bi) {
    for (size_t bj = bi; bj < (n + kBlock - 1) / kBlock; ++bj)
      for (size_t i = bi * kBlock; i < std::min(n, (bi + 1) * kBlock); ++i)
        for (size_t k = std::max(bj * kBlock, i + 1); k < std::min(n, (bj + 1) * kBlock); ++k)
          std::swap(F.f[i * n + k], F.f[k * n + i]);
  });
}

// Stops a solve whose iterate is no longer finite or has grown past any bounded solution: with
// row sums <= 1 and rho <= 1 - r, |B| <= max E / r (Cohen & Wallace 1993 section 5.3, the
// convergence of Jacobi and Gauss-Seidel for a diagonally dominant system); 1e15 times the
// emission means that bound is gone (a row sum above 1, rho = 1 in a closed room).
void check_divergence(double max_b, double max_e, const char* solver, uint64_t step) {
  if (max_b <= 1e15 * std::max(max_e, 1e-300)) return;
  throw InputError(fmt::format(
      "radiosity: the {} solution diverges (radiosity {:.3g} after {} steps, emission at most "
      "{:.3g}): the form factors' rows or the reflectances make the system unsolvable",
      solver, max_b, step, max_e));
}

}  // namespace

double relative_residual(const FormFactorMatrix& F, std::span<const Color> E,
                         std::span<const Color> rho, std::span<const Color> B) {
  std::vector<double> worst(B.size(), 0.0);
  tbb_parallel_for(size_t(0), B.size(), [&](size_t i) {
    const Color r = E[i] + rho[i] * gather_row(F, i, B) - B[i];
    worst[i] = max_component(glm::abs(r));
  });
  double m = 0.0;
  for (double w : worst) m = std::max(m, w);
  const double scale = max_channel(B);
  return scale > 0.0 ? m / scale : m;
}

Color ambient_term(std::span<const Color> unshot, std::span<const Color> rho,
                   std::span<const double> area) {
  Color rho_area(0.0), unshot_area(0.0);
  double total = 0.0;
  for (size_t i = 0; i < unshot.size(); ++i) {
    rho_area += rho[i] * area[i];
    unshot_area += unshot[i] * area[i];
    total += area[i];
  }
  if (total <= 0.0) return Color(0.0);
  const Color rho_avg = rho_area / total;
  const Color reflection = 1.0 / glm::max(Color(1e-12), Color(1.0) - rho_avg);
  return reflection * unshot_area / total;
}

SolveResult solve_radiosity(FormFactorMatrix& F, std::span<const Color> E,
                            std::span<const Color> rho, std::span<const double> area,
                            const SolveOptions& options, std::vector<Color>& B) {
  const auto t0 = std::chrono::steady_clock::now();
  const size_t n = E.size();
  SolveResult result;
  B.assign(E.begin(), E.end());
  if (n == 0) {
    result.converged = true;
    return result;
  }
  const double tol = options.tolerance;
  const double max_e = max_channel(E);
  if (options.kind == SolverKind::kJacobi) {
    std::vector<Color> next(n);
    for (result.iterations = 1; result.iterations <= options.max_iterations; ++result.iterations) {
      tbb_parallel_for(size_t(0), n,
                       [&](size_t i) { next[i] = E[i] + rho[i] * gather_row(F, i, B); });
      double change = 0.0;
      for (size_t i = 0; i < n; ++i)
        change = std::max(change, max_component(glm::abs(next[i] - B[i])));
      B.swap(next);
      // next - B_old is the residual of B_old; report the residual of the new B below.
      const double scale = max_channel(B);
      check_divergence(scale, max_e, "jacobi", static_cast<uint64_t>(result.iterations));
      if (change <= tol * scale) break;
    }
    result.iterations = std::min(result.iterations, options.max_iterations);
  } else if (options.kind == SolverKind::kGaussSeidel) {
    for (result.iterations = 1; result.iterations <= options.max_iterations; ++result.iterations) {
      for (size_t i = 0; i < n; ++i) B[i] = E[i] + rho[i] * gather_row(F, i, B);
      check_divergence(max_channel(B), max_e, "gauss_seidel",
                       static_cast<uint64_t>(result.iterations));
      if (relative_residual(F, E, rho, B) <= tol) break;
    }
    result.iterations = std::min(result.iterations, options.max_iterations);
  } else {
    // Progressive refinement: shoot from the column F_ji = F^T row i.
    transpose(F);
    std::vector<Color> unshot(E.begin(), E.end());
    const uint64_t max_shots = options.max_shots > 0
                                   ? options.max_shots
                                   : static_cast<uint64_t>(options.max_iterations) * n;
    uint64_t shots = 0;
    for (;;) {
      size_t best = 0;
      double best_power = -1.0, worst = 0.0, scale = 0.0;
      for (size_t i = 0; i < n; ++i) {
        const double p = luminance(unshot[i]) * area[i];
        if (p > best_power) {
          best_power = p;
          best = i;
        }
        worst = std::max(worst, max_component(glm::abs(unshot[i])));
        scale = std::max(scale, max_component(B[i]));
      }
      check_divergence(std::max(scale, worst), max_e, "shooting", shots);
      if (worst <= tol * scale || shots >= max_shots || best_power <= 0.0) break;
      const Color shoot = unshot[best];
      unshot[best] = Color(0.0);
      const float* column = &F.f[best * n];
      for (size_t j = 0; j < n; ++j) {
        if (column[j] == 0.0f) continue;
        const Color d = rho[j] * (static_cast<double>(column[j]) * shoot);
        B[j] += d;
        unshot[j] += d;
      }
      ++shots;
    }
    transpose(F);
    result.iterations = static_cast<int>(std::min<uint64_t>(shots, 1u << 30));
    result.ambient = ambient_term(unshot, rho, area);
  }
  result.residual = relative_residual(F, E, rho, B);
  result.converged = result.residual <= tol * 1.001;  // float rounding of F
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

double EnergyBalance::imbalance() const {
  const double in = luminance(input);
  return in > 0.0 ? std::abs(in - luminance(absorbed) - luminance(escaped)) / in : 0.0;
}

std::string EnergyBalance::describe() const {
  return fmt::format(
      "input {:.6g} W, absorbed {:.6g} W, escaped {:.6g} W (luminance), imbalance {:.3g}",
      luminance(input), luminance(absorbed), luminance(escaped), imbalance());
}

EnergyBalance energy_balance(const FormFactorMatrix& F, std::span<const Color> emission,
                             std::span<const Color> direct_irradiance, std::span<const Color> rho,
                             std::span<const double> area, std::span<const Color> B) {
  EnergyBalance e;
  for (size_t i = 0; i < B.size(); ++i) {
    const Color h = direct_irradiance[i] + gather_row(F, i, B);
    e.input += area[i] * (emission[i] + direct_irradiance[i]);
    e.absorbed += area[i] * (Color(1.0) - rho[i]) * h;
    e.escaped += area[i] * B[i] * std::max(0.0, 1.0 - F.row_sum(static_cast<int>(i)));
  }
  return e;
}

}  // namespace candela
