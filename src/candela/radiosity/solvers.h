// Solvers of the radiosity system of the full matrix (Cohen & Wallace 1993 chapter 5; the seed
// chapter section 6.5.3):  B_i = E_i + rho_i sum_k F_ik B_k,  F_ii = 0,
// per colour channel, E the emitted radiosity (plus rho times the irradiance that point, spot,
// directional and environment lights give directly, radiosity/direct_light.h).
//   jacobi        B <- E + rho (F B), all patches from the previous iterate
//   gauss_seidel  the same in place, each patch using the newest values
//   shooting      progressive refinement (Cohen, Chen, Wallace & Greenberg 1988): the patch
//                 with the most unshot power A_i dB_i shoots it, dB_j += rho_j F_ji dB_i for all
//                 j. That is Southwell relaxation of the same system, and the unshot dB is its
//                 residual. An ambient term (Cohen et al. 1988 section 4) estimates what the
//                 unshot power will still add, for display before convergence.
// All stop when the relative residual max_i,c |E + rho F B - B| / max_i,c B <= tolerance.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "candela/core/spectrum.h"
#include "candela/radiosity/full_matrix.h"

namespace candela {

enum class SolverKind { kJacobi, kGaussSeidel, kShooting };

struct SolveOptions {
  SolverKind kind = SolverKind::kGaussSeidel;
  double tolerance = 1e-4;
  int max_iterations = 1000;  // sweeps; shooting: max_iterations x N shots
  uint64_t max_shots = 0;     // shooting: if > 0, at most this many shots
};

struct SolveResult {
  int iterations = 0;   // sweeps (jacobi, gauss_seidel) or shots (shooting)
  double residual = 0;  // relative, as above, of the returned B
  bool converged = false;
  double seconds = 0.0;
  Color ambient{0.0};  // shooting: the ambient term for display (add rho_i * ambient)
};

// Solves in place: B is resized and overwritten. F is transposed and back during shooting.
SolveResult solve_radiosity(FormFactorMatrix& F, std::span<const Color> E,
                            std::span<const Color> rho, std::span<const double> area,
                            const SolveOptions& options, std::vector<Color>& B);

// (F B)_i, and max_i,c |v_i,c|.
Color gather_row(const FormFactorMatrix& F, size_t i, std::span<const Color> B);
double max_channel(std::span<const Color> v);

// max_i,c |E + rho F B - B| / max_i,c B.
double relative_residual(const FormFactorMatrix& F, std::span<const Color> E,
                         std::span<const Color> rho, std::span<const Color> B);

// Cohen et al. 1988 eq. 8-9: rho_avg = sum rho A / sum A, R = 1 / (1 - rho_avg),
// ambient = R sum dB_i A_i / sum A_i (per channel).
Color ambient_term(std::span<const Color> unshot, std::span<const Color> rho,
                   std::span<const double> area);

// Power bookkeeping (watts, per channel): what enters (emission and direct light), what the
// patches absorb, (1 - rho) times their total irradiance, and what escapes, B A (1 - row sum).
// With reciprocity, input = absorbed + escaped for the exact solution.
struct EnergyBalance {
  Color input{0.0}, absorbed{0.0}, escaped{0.0};
  double imbalance() const;  // |input - absorbed - escaped| / input, by luminance
  std::string describe() const;
};
EnergyBalance energy_balance(const FormFactorMatrix& F, std::span<const Color> emission,
                             std::span<const Color> direct_irradiance, std::span<const Color> rho,
                             std::span<const double> area, std::span<const Color> B);

}  // namespace candela
