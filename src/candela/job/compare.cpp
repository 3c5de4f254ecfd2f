#include "candela/job/compare.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "candela/core/error.h"
#include "candela/film/film_stats.h"
#include "candela/image/false_colour.h"

namespace candela {

FilmComparison compare_films(const Film& a, const Film& b, const CompareOptions& o) {
  CANDELA_CHECK(a.width() == b.width() && a.height() == b.height() && o.grid > 0);
  FilmComparison r;
  const RegionStats ia = region_stats(a, 0, 0, a.width(), a.height());
  const RegionStats ib = region_stats(b, 0, 0, b.width(), b.height());
  r.mean_a = ia.mean;
  r.mean_b = ib.mean;
  r.se_a = ia.standard_error;
  r.se_b = ib.standard_error;
  for (int c = 0; c < 3; ++c) {
    const double d = ia.mean[c] - ib.mean[c];
    r.relative_difference[c] = ib.mean[c] != 0.0 ? d / std::abs(ib.mean[c]) : 0.0;
    const double bound = o.mean_tolerance * std::abs(ib.mean[c]) +
                         o.sigmas * std::hypot(ia.standard_error[c], ib.standard_error[c]);
    if (std::abs(d) > bound && std::abs(d) > 1e-12) r.mean_agrees = false;
  }
  const int grid_x = std::min(o.grid, a.width()), grid_y = std::min(o.grid, a.height());
  for (int gy = 0; gy < grid_y; ++gy)
    for (int gx = 0; gx < grid_x; ++gx) {
      const int x0 = gx * a.width() / grid_x, x1 = (gx + 1) * a.width() / grid_x;
      const int y0 = gy * a.height() / grid_y, y1 = (gy + 1) * a.height() / grid_y;
      const RegionStats ba = region_stats(a, x0, y0, x1, y1);
      const RegionStats bb = region_stats(b, x0, y0, x1, y1);
      bool outside = false;
      for (int c = 0; c < 3; ++c) {
        const double d = std::abs(ba.mean[c] - bb.mean[c]);
        const double bound = o.block_tolerance * std::abs(bb.mean[c]) +
                             o.sigmas * std::hypot(ba.standard_error[c], bb.standard_error[c]);
        if (d <= 1e-12) continue;
        const double ratio = bound > 0.0 ? d / bound : kInfinity;
        if (ratio > r.worst_block_ratio) {
          r.worst_block_ratio = ratio;
          r.worst_block_x = gx;
          r.worst_block_y = gy;
        }
        outside = outside || ratio > 1.0;
      }
      ++r.blocks;
      if (outside) ++r.blocks_outside;
    }
  return r;
}

namespace {

// luminance(a) - luminance(b) per pixel, row by row.
std::vector<double> luminance_differences(const Film& a, const Film& b) {
  CANDELA_CHECK(a.width() == b.width() && a.height() == b.height());
  std::vector<double> d(static_cast<size_t>(a.width()) * a.height());
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x)
      d[static_cast<size_t>(y) * a.width() + x] =
          luminance(a.pixel(x, y)) - luminance(b.pixel(x, y));
  return d;
}

double largest_magnitude(const std::vector<double>& d) {
  double largest = 0.0;
  for (const double v : d) largest = std::max(largest, std::abs(v));
  return largest > 0.0 ? largest : 1.0;
}

}  // namespace

double difference_scale(const Film& a, const Film& b) {
  return largest_magnitude(luminance_differences(a, b));
}

Image difference_image(const Film& a, const Film& b, double scale) {
  const std::vector<double> d = luminance_differences(a, b);
  if (!(scale > 0.0)) scale = largest_magnitude(d);
  Image img(a.width(), a.height());
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x)
      img.set(x, y, signed_false_colour(d[static_cast<size_t>(y) * a.width() + x] / scale));
  return img;
}

}  // namespace candela
