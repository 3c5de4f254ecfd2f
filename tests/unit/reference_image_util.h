// Comparing a candela render with another renderer's reference image (an EXR of linear
// radiance, e.g. Bitterli's Tungsten renders): load the reference, box-downsample it to the
// render's size, and compare the image mean and every N x N block, each within a relative
// tolerance plus k standard errors of the render (from its per-pixel sample variances,
// Film::pixel_variance; the reference's own noise is taken as negligible after downsampling).
//
//   const Image ref = load_reference(".../cornell-box_TungstenRender.exr", 32, 32);
//   const ReferenceComparison c = compare_to_reference(film, ref, {0.01, 5.0}, {{8, 0.03, 5.0}});
//   print_comparison(c, "tungsten cornell");
//   EXPECT_TRUE(c.passed());
//
// Header-only so that any test target can include it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "candela/core/error.h"
#include "candela/film/film.h"
#include "candela/image/image.h"
#include "candela/image/image_io.h"

namespace candela::test {

// The mean of `source` over the footprint of each output pixel (exact area weights, so any
// size works; an integer ratio such as 1024 -> 32 averages whole 32 x 32 squares).
inline Image box_downsample(const Image& source, int width, int height) {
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
          sum += w * source.at(i, j);
          weight += w;
        }
      out.set(x, y, sum / weight);
    }
  return out;
}

// Reads an image (EXR, PFM, HDR: linear values) and box-downsamples it to width x height.
inline Image load_reference(const std::string& path, int width, int height) {
  const Image full = read_image(path);
  if (full.width < width || full.height < height)
    throw InputError(path + ": the reference is smaller than the render");
  return box_downsample(full, width, height);
}

struct MeanTolerance {
  double relative = 0.01;  // |render - reference| <= relative * reference + se_factor * SE
  double se_factor = 5.0;
};
struct BlockTolerance {
  int size = 8;  // blocks of size x size pixels (the last row/column may be smaller)
  double relative = 0.03;
  double se_factor = 5.0;
};

// One channel of one region: the render's mean and standard error, the reference's mean.
struct RegionError {
  int x0 = 0, y0 = 0, size = 0, channel = 0;
  double render = 0.0, reference = 0.0, standard_error = 0.0;
  double relative_error() const {
    return reference > 0.0 ? std::abs(render - reference) / reference : 0.0;
  }
  double relative_se() const { return reference > 0.0 ? standard_error / reference : 0.0; }
  // How far outside the tolerance |d| <= rel * ref + k * SE it lies (<= 0: inside).
  double excess(double relative, double se_factor) const {
    return std::abs(render - reference) - (relative * reference + se_factor * standard_error);
  }
};

struct BlockResult {
  BlockTolerance tolerance;
  int blocks = 0;
  int failures = 0;                 // channel-blocks outside the tolerance
  RegionError worst;                // the largest relative error
  std::vector<RegionError> failed;  // every channel-block outside the tolerance
};

struct ReferenceComparison {
  MeanTolerance mean_tolerance;
  RegionError mean[3];  // per channel, the whole image
  bool mean_ok = true;
  std::vector<BlockResult> blocks;
  bool passed() const {
    if (!mean_ok) return false;
    for (const BlockResult& b : blocks)
      if (b.failures > 0) return false;
    return true;
  }
};

inline RegionError region_error(const Film& film, const Image& reference, int x0, int y0,
                                int size_x, int size_y, int channel) {
  RegionError r;
  r.x0 = x0, r.y0 = y0, r.size = std::max(size_x, size_y), r.channel = channel;
  double variance = 0.0;
  int n = 0;
  for (int y = y0; y < std::min(y0 + size_y, film.height()); ++y)
    for (int x = x0; x < std::min(x0 + size_x, film.width()); ++x) {
      r.render += film.pixel(x, y)[channel];
      r.reference += reference.at(x, y)[channel];
      variance += film.pixel_variance(x, y)[channel];
      ++n;
    }
  r.render /= n;
  r.reference /= n;
  r.standard_error = std::sqrt(variance) / n;
  return r;
}

inline ReferenceComparison compare_to_reference(const Film& film, const Image& reference,
                                                const MeanTolerance& mean_tolerance = {},
                                                const std::vector<BlockTolerance>& blocks = {
                                                    {8, 0.03, 5.0}, {4, 0.03, 5.0}}) {
  if (film.width() != reference.width || film.height() != reference.height)
    throw InputError("compare_to_reference: the reference is not the render's size");
  ReferenceComparison c;
  c.mean_tolerance = mean_tolerance;
  for (int ch = 0; ch < 3; ++ch) {
    c.mean[ch] = region_error(film, reference, 0, 0, film.width(), film.height(), ch);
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
          const RegionError e = region_error(film, reference, x, y, t.size, t.size, ch);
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

inline void print_comparison(const ReferenceComparison& c, const std::string& what) {
  static const char* kChannels[3] = {"R", "G", "B"};
  for (int ch = 0; ch < 3; ++ch) {
    const RegionError& m = c.mean[ch];
    std::printf("%s: image mean %s %.5f vs reference %.5f: error %.3f %% (SE %.3f %%)\n",
                what.c_str(), kChannels[ch], m.render, m.reference, 100 * m.relative_error(),
                100 * m.relative_se());
  }
  for (const BlockResult& b : c.blocks) {
    const RegionError& w = b.worst;
    std::printf(
        "%s: %dx%d blocks: %d of %d channel-blocks outside %.0f %% + %.0f SE; largest "
        "error %.2f %% (SE %.2f %%) at block (%d, %d) %s: %.5f vs %.5f\n",
        what.c_str(), b.tolerance.size, b.tolerance.size, b.failures, 3 * b.blocks,
        100 * b.tolerance.relative, b.tolerance.se_factor, 100 * w.relative_error(),
        100 * w.relative_se(), w.x0, w.y0, kChannels[w.channel], w.render, w.reference);
  }
}

}  // namespace candela::test
