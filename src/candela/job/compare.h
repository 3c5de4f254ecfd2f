// Comparing two renders of one scene (`candela compare`, docs/INTEGRATORS.md "compare"): image
// means, per-channel relative differences, a grid of block means with the Monte Carlo standard
// error of each side (from the films' per-pixel variances), a verdict, and a false-colour image
// of the difference. Two renders agree when every difference is explained by a systematic
// tolerance plus 5 standard errors: |a - b| <= tol |b| + 5 sqrt(se_a^2 + se_b^2), with tol 1 %
// for the image mean and 3 % for each block (the agreement criteria of the issues: radiosity,
// photon mapping and path tracing of one diffuse scene agree to 1 % in the mean and 3 % in 8x8
// blocks).
#pragma once

#include <string>
#include <vector>

#include "candela/film/film.h"

namespace candela {

struct CompareOptions {
  int grid = 8;  // grid x grid blocks over the image
  double mean_tolerance = 0.01;
  double block_tolerance = 0.03;
  double sigmas = 5.0;
};

struct FilmComparison {
  Color mean_a{0.0}, mean_b{0.0};
  Color se_a{0.0}, se_b{0.0};      // standard errors of the image means
  Color relative_difference{0.0};  // (mean_a - mean_b) / |mean_b| per channel (0 where b is 0)
  bool mean_agrees = true;
  int blocks = 0;
  int blocks_outside = 0;          // blocks whose mean differs beyond the bound in a channel
  double worst_block_ratio = 0.0;  // largest |difference| / bound over blocks and channels
  int worst_block_x = 0, worst_block_y = 0;
  bool agree() const { return mean_agrees && blocks_outside == 0; }
};

FilmComparison compare_films(const Film& a, const Film& b, const CompareOptions& options = {});

// Luminance of a - b per pixel in false colour (signed_false_colour, image/false_colour.h): blue
// where a is darker, red where it is brighter, white where equal; full saturation at `scale`
// (<= 0: difference_scale(a, b)).
Image difference_image(const Film& a, const Film& b, double scale = 0.0);
// The scale difference_image takes when given none: the largest |luminance(a) - luminance(b)|
// over the pixels, or 1 where the films are equal.
double difference_scale(const Film& a, const Film& b);

}  // namespace candela
