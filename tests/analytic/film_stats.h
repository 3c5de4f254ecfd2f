// Statistics of a rendered Film for Monte Carlo tests: the mean of a region of pixels and its
// standard error, from each pixel's own sample variance (pixels are independent estimates, so
// the variance of the region mean is sum var_i / N^2).
#pragma once

#include <cmath>
#include <functional>

#include "candela/film/film.h"

namespace candela::test {

struct RegionEstimate {
  Color mean{0.0};
  Color standard_error{0.0};
  int pixels = 0;
};

inline RegionEstimate region_estimate(const Film& film, int x0, int y0, int x1, int y1,
                                      const std::function<bool(int, int)>& include = nullptr) {
  RegionEstimate r;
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

inline RegionEstimate image_estimate(const Film& film) {
  return region_estimate(film, 0, 0, film.width(), film.height());
}

}  // namespace candela::test
