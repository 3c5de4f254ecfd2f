// sppm's per-pixel variance: the image after K passes is the mean of the passes' estimates X_k
// (sppm.h), so its variance is estimated from their spread over passes (batch means with one
// pass per batch, K - 1 degrees of freedom). Two corrections make the standard error of a region
// mean, sqrt(sum of the pixels' variances) / n as film_stats.h computes it, honest:
//
// 1. Pixels are not independent: one photon lands in the discs of every pixel whose visible
//    point lies within its radius, so neighbours share photons. Each pixel's variance is
//    therefore its covariance with the sum of the pixels in a window around it,
//    Cov(X_p, sum_{q in W(p)} X_q) / K (a row sum of the covariance matrix): summed over any
//    region it counts every pair of the region closer than the window, and the pairs across
//    the region's border, which errs on the safe side. W(p) is the square of half-width
//    ceil(2 R_0 / f) pixels, f the typical distance between neighbouring visible points of the
//    first pass and R_0 the initial radius (two discs share photons only within R_p + R_q <= 2
//    R_0; the radii only shrink).
// 2. Photons that bounce many times (Russian roulette) add to distant pixels too; this couples
//    the whole image weakly. The image mean's variance is estimated directly from the spread
//    of the passes' image sums; where it exceeds the sum of the pixel variances, every pixel's
//    variance is scaled by the ratio, so the image mean's standard error is exact and blocks
//    err on the safe side.
//
// Why passes are the right batches: pass k's estimate uses the radius R_k, which depends on the
// photons of passes < k, so the X_k are not independent. Their expectations E[X_k | passes < k]
// differ from the pixel's value only by the smoothing bias, O(R_k^2) (Knaus & Zwicker 2011,
// "Progressive photon mapping: a probabilistic approach", ACM TOG 30(3), who analyse the
// progressive estimate as the mean of per-pass estimates whose variance grows and whose bias
// shrinks with R_k), so X_k - E[X_k | passes < k] are martingale differences: uncorrelated with
// every earlier pass, the variance of their mean is the mean of their conditional variances, and
// the sample variance estimates it without bias; the spread of the biases over passes only adds
// to it (conservative). Hachisuka, Jarosz & Jensen 2010 ("A progressive error estimation
// framework for photon density estimation") estimate the noise of progressive photon mapping in
// the same way, from the sample variance of the per-pass estimates. The camera samples' pixel
// positions are stratified over passes (Owen-scrambled (0,2) sequence, render/pixel_driver.h),
// which the spread of passes does not see: at edges and at the light the SE errs on the safe
// side, as for every integrator's s^2 / n (Film::pixel_variance).
#pragma once

#include <cstddef>
#include <vector>

#include "candela/core/math.h"
#include "candela/core/spectrum.h"

namespace candela {

// The window half-width of item 1 above: points[i] and valid[i] are the visible points of the
// first pass (row-major, width x height), initial_radius is R_0. At least 1, at most 32.
int sppm_correlation_half_width(const std::vector<Vec3>& points, const std::vector<char>& valid,
                                int width, int height, double initial_radius);

class SppmVariance {
 public:
  void reset(int width, int height, int half_width);
  // The per-pixel estimates of one more pass (row-major).
  void add_pass(const std::vector<Color>& x);
  // After add_pass: the variance of pixel i's mean over the passes, per channel (0 before the
  // second pass).
  Color variance(size_t i) const;
  int half_width() const { return half_width_; }

 private:
  int width_ = 0, height_ = 0, half_width_ = 1;
  double passes_ = 0.0;
  std::vector<Color> mean_x_, mean_w_, co_;  // per pixel: Welford means and co-moment
  std::vector<Color> table_;                 // summed-area table of one pass, (w + 1) x (h + 1)
  Color mean_s_{0.0}, m2_s_{0.0};            // the image sum of each pass: Welford
  Color scale_{1.0};                         // item 2's ratio, per channel
};

}  // namespace candela
