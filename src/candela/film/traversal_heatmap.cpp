#include "candela/film/traversal_heatmap.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "candela/core/error.h"

namespace candela {

Color inferno(double t) {
  // matplotlib's _cm_listed.py "_inferno_data" (256 entries) at entries 0, 32, ..., 224 and 255.
  static constexpr std::array<int, 9> kEntry = {0, 32, 64, 96, 128, 160, 192, 224, 255};
  static constexpr std::array<std::array<double, 3>, 9> kStops = {{
      {0.001462, 0.000466, 0.013866},
      {0.129285, 0.047293, 0.290788},
      {0.341500, 0.062325, 0.429425},
      {0.540920, 0.134729, 0.415123},
      {0.735683, 0.215906, 0.330245},
      {0.894305, 0.353399, 0.193584},
      {0.978422, 0.557937, 0.034931},
      {0.974638, 0.797692, 0.206332},
      {0.988362, 0.998364, 0.644924},
  }};
  const double x = std::clamp(t, 0.0, 1.0) * 255.0;
  size_t i = 0;
  while (i + 2 < kEntry.size() && x > kEntry[i + 1]) ++i;
  const double f = (x - kEntry[i]) / (kEntry[i + 1] - kEntry[i]);
  const auto& a = kStops[i];
  const auto& b = kStops[i + 1];
  return Color(a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2]));
}

TraversalHeatmap traversal_heatmap(const Film& film) {
  CANDELA_CHECK(film.has_traversal());
  const int w = film.width(), h = film.height();
  std::vector<double> work(static_cast<size_t>(w) * h);
  TraversalHeatmap map;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double v = film.traversal_nodes(x, y) + film.traversal_primitives(x, y);
      work[static_cast<size_t>(y) * w + x] = v;
      map.mean += v;
      map.max = std::max(map.max, v);
    }
  map.mean /= static_cast<double>(work.size());
  std::vector<double> sorted = work;
  const size_t k = std::min(sorted.size() - 1, sorted.size() * 99 / 100);
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(k), sorted.end());
  map.scale = sorted[k] > 0.0 ? sorted[k] : std::max(map.max, 1.0);
  map.image = Image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      map.image.set(x, y, inferno(work[static_cast<size_t>(y) * w + x] / map.scale));
  return map;
}

}  // namespace candela
