// Statistics of a rendered Film for Monte Carlo tests: the library's region_stats
// (candela/film/film_stats.h) under the names the tests use.
#pragma once

#include "candela/film/film_stats.h"

namespace candela::test {

using RegionEstimate = RegionStats;

inline RegionEstimate region_estimate(const Film& film, int x0, int y0, int x1, int y1,
                                      const std::function<bool(int, int)>& include = nullptr) {
  return region_stats(film, x0, y0, x1, y1, include);
}

inline RegionEstimate image_estimate(const Film& film) {
  return region_stats(film, 0, 0, film.width(), film.height());
}

}  // namespace candela::test
