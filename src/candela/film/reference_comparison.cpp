#include "candela/film/reference_comparison.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "candela/core/error.h"
#include "candela/image/image_io.h"

namespace candela {

namespace {

// Area-weighted mean (power 1) of the source pixels under each output pixel, or (power 2) the
// variance of that mean for independent pixels: sum w_i^2 var_i / (sum w_i)^2.
Image downsample(const Image& source, int width, int height, int power) {
  Image out(width, height);
  const double sx = static_cast<double>(source.width) / width;
  const double sy = static_cast<double>(source.height) / height;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const double x0 = x * sx, x1 = (x + 1) * sx, y0 = y * sy, y1 = (y + 1) * sy;
      Color sum(0.0);
      double weight = 0.0;
      for (int j = static_cast<int>(std::floor(y0));
           j < std::min<double>(std::ceil(y1), source.height); ++j)
        for (int i = static_cast<int>(std::floor(x0));
             i < std::min<double>(std::ceil(x1), source.width); ++i) {
          const double w = (std::min(x1, i + 1.0) - std::max(x0, static_cast<double>(i))) *
                           (std::min(y1, j + 1.0) - std::max(y0, static_cast<double>(j)));
          if (w <= 0.0) continue;
          sum += (power == 2 ? w * w : w) * source.at(i, j);
          weight += w;
        }
      out.set(x, y, sum / (power == 2 ? weight * weight : weight));
    }
  return out;
}

}  // namespace

Image box_downsample(const Image& source, int width, int height) {
  return downsample(source, width, height, 1);
}

Image load_reference(const std::string& path, int width, int height) {
  const Image full = read_image(path);
  if (full.width < width || full.height < height)
    throw InputError(fmt::format("{}: the reference is {}x{}, smaller than the render's {}x{}",
                                 path, full.width, full.height, width, height));
  const double aspect = static_cast<double>(full.width) / full.height;
  const double render_aspect = static_cast<double>(width) / height;
  if (std::abs(aspect / render_aspect - 1.0) > 0.01)
    throw InputError(
        fmt::format("{}: the reference is {}x{}, not the aspect ratio of the {}x{} "
                    "render",
                    path, full.width, full.height, width, height));
  return box_downsample(full, width, height);
}

ReferenceImage load_reference_with_variance(const std::string& path, int width, int height) {
  ReferenceImage r;
  r.image = load_reference(path, width, height);
  if (std::optional<Image> variance = read_image_layer(path, "variance"))
    r.variance = downsample(*variance, width, height, 2);
  return r;
}

RegionError region_error(const Film& film, const Image& reference, int x0, int y0, int size_x,
                         int size_y, int channel, const Image* reference_variance) {
  RegionError r;
  r.x0 = x0, r.y0 = y0, r.size = std::max(size_x, size_y), r.channel = channel;
  double variance = 0.0;
  int n = 0;
  for (int y = y0; y < std::min(y0 + size_y, film.height()); ++y)
    for (int x = x0; x < std::min(x0 + size_x, film.width()); ++x) {
      r.render += film.pixel(x, y)[channel];
      r.reference += reference.at(x, y)[channel];
      variance += film.pixel_variance(x, y)[channel];
      if (reference_variance) variance += reference_variance->at(x, y)[channel];
      ++n;
    }
  r.render /= n;
  r.reference /= n;
  r.standard_error = std::sqrt(variance) / n;
  return r;
}

ReferenceComparison compare_to_reference(const Film& film, const Image& reference,
                                         const MeanTolerance& mean_tolerance,
                                         const std::vector<BlockTolerance>& blocks,
                                         const Image* reference_variance) {
  if (film.width() != reference.width || film.height() != reference.height)
    throw InputError("compare_to_reference: the reference is not the render's size");
  ReferenceComparison c;
  c.mean_tolerance = mean_tolerance;
  for (int ch = 0; ch < 3; ++ch) {
    c.mean[ch] =
        region_error(film, reference, 0, 0, film.width(), film.height(), ch, reference_variance);
    if (c.mean[ch].excess(mean_tolerance.relative, mean_tolerance.se_factor) > 0.0)
      c.mean_ok = false;
  }
  for (const BlockTolerance& t : blocks) {
    BlockResult b;
    b.tolerance = t;
    for (int y = 0; y < film.height(); y += t.size)
      for (int x = 0; x < film.width(); x += t.size) {
        ++b.blocks;
        for (int ch = 0; ch < 3; ++ch) {
          const RegionError e =
              region_error(film, reference, x, y, t.size, t.size, ch, reference_variance);
          if (e.relative_error() > b.worst.relative_error()) b.worst = e;
          if (e.excess(t.relative, t.se_factor) > 0.0) {
            ++b.failures;
            b.failed.push_back(e);
          }
        }
      }
    c.blocks.push_back(b);
  }
  return c;
}

std::string describe_comparison(const ReferenceComparison& c, const std::string& what) {
  static const char* kChannels[3] = {"R", "G", "B"};
  std::string out;
  for (int ch = 0; ch < 3; ++ch) {
    const RegionError& m = c.mean[ch];
    out += fmt::format(
        "{}: image mean {} {:.5f} vs reference {:.5f}: error {:.3f} % (SE {:.3f} %)\n", what,
        kChannels[ch], m.render, m.reference, 100 * m.relative_error(), 100 * m.relative_se());
  }
  for (const BlockResult& b : c.blocks) {
    const RegionError& w = b.worst;
    out += fmt::format(
        "{}: {}x{} blocks: {} of {} channel-blocks outside {:.0f} % + {:.0f} SE; largest error "
        "{:.2f} % (SE {:.2f} %) at block ({}, {}) {}: {:.5f} vs {:.5f}\n",
        what, b.tolerance.size, b.tolerance.size, b.failures, 3 * b.blocks,
        100 * b.tolerance.relative, b.tolerance.se_factor, 100 * w.relative_error(),
        100 * w.relative_se(), w.x0, w.y0, kChannels[w.channel], w.render, w.reference);
  }
  return out;
}

}  // namespace candela
