#include "candela/integrators/sppm_variance.h"

#include <algorithm>
#include <cmath>

namespace candela {

int sppm_correlation_half_width(const std::vector<Vec3>& points, const std::vector<char>& valid,
                                int width, int height, double initial_radius) {
  // f: the median over pixels of the distance to the right and lower neighbours' visible points.
  std::vector<double> spacing;
  const auto at = [&](int x, int y) { return static_cast<size_t>(y) * width + x; };
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      if (!valid[at(x, y)]) continue;
      if (x + 1 < width && valid[at(x + 1, y)])
        spacing.push_back(glm::length(points[at(x + 1, y)] - points[at(x, y)]));
      if (y + 1 < height && valid[at(x, y + 1)])
        spacing.push_back(glm::length(points[at(x, y + 1)] - points[at(x, y)]));
    }
  if (spacing.empty()) return 1;
  const auto mid = spacing.begin() + static_cast<std::ptrdiff_t>(spacing.size() / 2);
  std::nth_element(spacing.begin(), mid, spacing.end());
  if (!(*mid > 0.0)) return 32;
  return static_cast<int>(std::clamp(std::ceil(2.0 * initial_radius / *mid), 1.0, 32.0));
}

void SppmVariance::reset(int width, int height, int half_width) {
  width_ = width;
  height_ = height;
  half_width_ = half_width;
  passes_ = 0.0;
  const size_t n = static_cast<size_t>(width) * height;
  mean_x_.assign(n, Color(0.0));
  mean_w_.assign(n, Color(0.0));
  co_.assign(n, Color(0.0));
  table_.assign(static_cast<size_t>(width + 1) * (height + 1), Color(0.0));
  mean_s_ = m2_s_ = Color(0.0);
  scale_ = Color(1.0);
}

void SppmVariance::add_pass(const std::vector<Color>& x) {
  passes_ += 1.0;
  const size_t stride = static_cast<size_t>(width_) + 1;
  // Summed-area table (Crow 1984): the sum over any window in four look-ups.
  for (int y = 0; y < height_; ++y)
    for (int i = 0; i < width_; ++i)
      table_[(y + 1) * stride + i + 1] = x[static_cast<size_t>(y) * width_ + i] +
                                         table_[y * stride + i + 1] + table_[(y + 1) * stride + i] -
                                         table_[y * stride + i];
  const Color image_sum = table_[static_cast<size_t>(height_) * stride + width_];
  // Welford's co-moment of X_p and its window sum (Welford 1962; Knuth, TAOCP vol. 2, 4.2.2).
  const int w = half_width_;
  Color covariance_sum(0.0);
  for (int y = 0; y < height_; ++y)
    for (int i = 0; i < width_; ++i) {
      const size_t p = static_cast<size_t>(y) * width_ + i;
      const size_t x0 = std::max(i - w, 0), x1 = std::min(i + w + 1, width_);
      const size_t y0 = std::max(y - w, 0), y1 = std::min(y + w + 1, height_);
      const Color window = table_[y1 * stride + x1] - table_[y0 * stride + x1] -
                           table_[y1 * stride + x0] + table_[y0 * stride + x0];
      const Color dx = x[p] - mean_x_[p];
      mean_x_[p] += dx / passes_;
      mean_w_[p] += (window - mean_w_[p]) / passes_;
      co_[p] += dx * (window - mean_w_[p]);
      covariance_sum += glm::max(co_[p], Color(0.0));
    }
  const Color ds = image_sum - mean_s_;
  mean_s_ += ds / passes_;
  m2_s_ += ds * (image_sum - mean_s_);
  // Item 2 (sppm_variance.h): the image sum's variance over the sum of the pixels'.
  for (int c = 0; c < 3; ++c)
    scale_[c] = covariance_sum[c] > 0.0 ? std::max(1.0, m2_s_[c] / covariance_sum[c]) : 1.0;
}

Color SppmVariance::variance(size_t i) const {
  if (passes_ < 2.0) return Color(0.0);
  return glm::max(co_[i], Color(0.0)) * scale_ / (passes_ * (passes_ - 1.0));
}

}  // namespace candela
