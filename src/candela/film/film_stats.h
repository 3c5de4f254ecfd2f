// The mean of a rectangle of pixels and its standard error, from each
// pixel's own sample variance (pixels are independent estimates: the variance of the mean is
// sum var_i / N^2). A deterministic render (variances 0) has standard error 0.
#pragma once

#include <cmath>
#include <functional>

#include "candela/film/film.h"

namespace candela {

struct RegionStats {
  Color mean{0.0};
  Color standard_error{0.0};
  int pixels = 0;
};

// Pixels [x0, x1) x [y0, y1), those for which `include` holds if it is given.
inline RegionStats region_stats(const Film& film, int x0, int y0, int x1, int y1,
                                const std::function<bool(int, int)>& include = nullptr) {
  RegionStats r;
  Color var_sum(0.0);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      if (include && !include(x, y)) continue;
      r.mean += film.pixel(x, y);
      var_sum += film.pixel_variance(x, y);
      ++r.pixels;
    }
  if (r.pixels == 0) return r;
  r.mean /= r.pixels;
  r.standard_error = glm::sqrt(var_sum) / static_cast<double>(r.pixels);
  return r;
}

}  // namespace candela
