// Piecewise-constant 1-D and 2-D distributions for importance sampling tabulated functions
// (pbrt 4e section A.4.2 / 7.1 PiecewiseConstant1D / 2D): environment maps, light selection by
// power.
#pragma once

#include <span>
#include <vector>

#include "candela/core/math.h"

namespace candela {

// f >= 0 on n equal cells of [0, 1). A function that is 0 everywhere becomes uniform. Entries that
// are negative, NaN or infinite count as 0. The probability of cell i is defined as the width of
// its cdf interval, cdf[i+1] - cdf[i] (= f_i / sum f up to rounding), and every query (sample,
// pmf, pdf) uses that same number, so sample() and pdf() agree exactly and a cell whose interval
// is empty (f_i = 0) is never sampled.
class Distribution1D {
 public:
  Distribution1D() = default;
  explicit Distribution1D(std::span<const double> f);

  size_t size() const { return func_.size(); }
  double integral() const { return integral_; }  // of f over [0,1) before any uniform fallback
  // Continuous sample x in [0,1) with density pdf(x) = f(cell)/integral; *cell = its cell.
  double sample_continuous(double u, double* pdf, size_t* cell = nullptr) const;
  // Discrete sample: cell i with probability f_i / sum f; *pmf = that probability;
  // *u_remapped = u rescaled to [0,1) within the chosen cell (for reuse).
  size_t sample_discrete(double u, double* pmf = nullptr, double* u_remapped = nullptr) const;
  double pmf(size_t cell) const;
  double pdf(double x) const;  // the continuous density at x in [0,1)
  // The cell holding x in [0,1) (clamped to [0, size()-1]); sample_continuous returns an x whose
  // cell() is the cell it sampled.
  size_t cell(double x) const;

 private:
  std::vector<double> func_, cdf_;  // func_: f, or all 1 for an all-zero f; cdf_: size n + 1
  double integral_ = 0.0;
};

// f >= 0 on nu x nv cells of [0,1)^2, row-major with v the row (f[v * nu + u]): sampled as a
// marginal in v (of the rows' integrals) and a conditional in u (pbrt 4e section A.4.2's
// PiecewiseConstant2D). A row that is 0 everywhere is never sampled; an f that is 0 everywhere
// becomes uniform. Throws std::invalid_argument if f.size() != nu * nv or nu, nv < 1.
class Distribution2D {
 public:
  Distribution2D() = default;
  Distribution2D(std::span<const double> f, int nu, int nv);
  Vec2 sample_continuous(const Vec2& u, double* pdf) const;  // pdf with respect to area in uv
  double pdf(const Vec2& uv) const;
  int nu() const { return marginal_.size() == 0 ? 0 : static_cast<int>(conditional_[0].size()); }
  int nv() const { return static_cast<int>(marginal_.size()); }

 private:
  std::vector<Distribution1D> conditional_;
  Distribution1D marginal_;
};

}  // namespace candela
