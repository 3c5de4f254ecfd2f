// A false-colour picture of a film's traversal counts (--accel-heatmap; docs/ACCELERATION.md):
// per pixel the work of one camera sample's rays, nodes visited plus primitives tested, from 0
// (black) to `scale` (pale yellow) on matplotlib's "inferno" colour map (van der Walt & Smith
// 2015), which is perceptually uniform and reads in greyscale.
#pragma once

#include "candela/film/film.h"
#include "candela/image/image.h"

namespace candela {

struct TraversalHeatmap {
  Image image;         // display-referred colours: write them without the sRGB curve
  double scale = 0.0;  // the work shown white: the 99th percentile of the pixels
  double mean = 0.0;   // the image's mean work per sample
  double max = 0.0;
};

// Requires film.has_traversal().
TraversalHeatmap traversal_heatmap(const Film& film);

// The inferno colour at t in [0, 1] (clamped), interpolated linearly between 9 of its 256
// entries.
Color inferno(double t);

}  // namespace candela
