#include "candela/core/distribution.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace candela {

// pbrt 4e section A.4.2 (PiecewiseConstant1D): cdf_i = sum_{j<i} f_j / sum f, an all-zero f
// replaced by a constant. Sampling inverts the cdf: the cell is the last i with cdf_i <= u, and
// x = (i + (u - cdf_i) / (cdf_{i+1} - cdf_i)) / n.
Distribution1D::Distribution1D(std::span<const double> f) : func_(f.size()), cdf_(f.size() + 1) {
  const size_t n = f.size();
  if (n == 0) return;
  double sum = 0.0;
  for (size_t i = 0; i < n; ++i) {
    func_[i] = std::isfinite(f[i]) && f[i] > 0.0 ? f[i] : 0.0;
    sum += func_[i];
  }
  integral_ = sum / static_cast<double>(n);
  if (!(sum > 0.0)) {
    std::fill(func_.begin(), func_.end(), 1.0);
    sum = static_cast<double>(n);
  }
  cdf_[0] = 0.0;
  double running = 0.0;
  for (size_t i = 0; i < n; ++i) {
    running += func_[i];
    cdf_[i + 1] = running / sum;  // division by a positive constant keeps cdf_ monotonic
  }
  cdf_[n] = 1.0;
}

size_t Distribution1D::cell(double x) const {
  const size_t n = func_.size();
  if (n == 0 || !(x > 0.0)) return 0;
  const double scaled = x * static_cast<double>(n);
  if (!(scaled < static_cast<double>(n))) return n - 1;
  return std::min(static_cast<size_t>(scaled), n - 1);
}

double Distribution1D::pmf(size_t cell) const {
  return cell < func_.size() ? cdf_[cell + 1] - cdf_[cell] : 0.0;
}

double Distribution1D::pdf(double x) const {
  if (func_.empty() || !(x >= 0.0 && x <= 1.0)) return 0.0;
  return pmf(cell(x)) * static_cast<double>(func_.size());
}

namespace {
// u clamped to [0, 1): NaN and negative values become 0, 1 and above the largest double below 1.
constexpr double kOneMinusUlp = 0x1.fffffffffffffp-1;  // the largest double below 1
double clamp_unit(double u) {
  if (!(u > 0.0)) return 0.0;
  return std::min(u, kOneMinusUlp);
}
}  // namespace

size_t Distribution1D::sample_discrete(double u, double* pmf_out, double* u_remapped) const {
  const size_t n = func_.size();
  if (n == 0) {
    if (pmf_out) *pmf_out = 0.0;
    if (u_remapped) *u_remapped = 0.0;
    return 0;
  }
  u = clamp_unit(u);
  // The last i in [0, n) with cdf_i <= u: cdf_0 = 0 <= u and cdf_n = 1 > u, so
  // cdf_i <= u < cdf_{i+1} and the cell's interval is never empty.
  const auto first_above = std::upper_bound(cdf_.begin(), cdf_.begin() + n, u);
  const size_t i = static_cast<size_t>(first_above - cdf_.begin()) - 1;
  const double width = cdf_[i + 1] - cdf_[i];
  if (pmf_out) *pmf_out = width;
  if (u_remapped) *u_remapped = clamp_unit((u - cdf_[i]) / width);
  return i;
}

double Distribution1D::sample_continuous(double u, double* pdf_out, size_t* cell_out) const {
  const size_t n = func_.size();
  if (n == 0) {
    if (pdf_out) *pdf_out = 0.0;
    if (cell_out) *cell_out = 0;
    return 0.0;
  }
  double width = 0.0, du = 0.0;
  const size_t i = sample_discrete(u, &width, &du);
  double x = (static_cast<double>(i) + du) / static_cast<double>(n);
  // Rounding may give x = 1 or put x in a neighbouring cell; nudge it back so that x < 1 and
  // pdf(x) is this sample's pdf.
  x = std::min(x, kOneMinusUlp);
  while (cell(x) < i) x = std::nextafter(x, 1.0);
  while (cell(x) > i) x = std::nextafter(x, 0.0);
  if (pdf_out) *pdf_out = width * static_cast<double>(n);
  if (cell_out) *cell_out = i;
  return x;
}

// pbrt 4e section A.4.2 (PiecewiseConstant2D): p(u, v) = p(v) p(u | v) with p(v) the marginal
// density of the rows' integrals and p(u | v) the row's own 1-D distribution.
Distribution2D::Distribution2D(std::span<const double> f, int nu, int nv) {
  if (nu < 1 || nv < 1 || f.size() != static_cast<size_t>(nu) * static_cast<size_t>(nv))
    throw std::invalid_argument("Distribution2D: f must hold nu * nv >= 1 values");
  conditional_.reserve(nv);
  std::vector<double> rows(nv);
  for (int v = 0; v < nv; ++v) {
    conditional_.emplace_back(f.subspan(static_cast<size_t>(v) * nu, nu));
    rows[v] = conditional_.back().integral();
  }
  marginal_ = Distribution1D(rows);
}

Vec2 Distribution2D::sample_continuous(const Vec2& u, double* pdf_out) const {
  if (conditional_.empty()) {
    if (pdf_out) *pdf_out = 0.0;
    return Vec2(0.0);
  }
  double pdf_v = 0.0, pdf_u = 0.0;
  size_t row = 0;
  const double v = marginal_.sample_continuous(u.y, &pdf_v, &row);
  const double x = conditional_[row].sample_continuous(u.x, &pdf_u);
  if (pdf_out) *pdf_out = pdf_v * pdf_u;
  return Vec2(x, v);
}

double Distribution2D::pdf(const Vec2& uv) const {
  if (conditional_.empty()) return 0.0;
  const double pdf_v = marginal_.pdf(uv.y);
  if (pdf_v == 0.0) return 0.0;
  return pdf_v * conditional_[marginal_.cell(uv.y)].pdf(uv.x);
}

}  // namespace candela
