// The false colours of a signed difference: white at 0, towards red where it is positive and
// towards blue where it is negative, linearly in each channel, fully saturated at |t| = 1 (a
// diverging map, as in Moreland 2009, "Diverging Color Maps for Scientific Visualization", with
// white rather than grey at the centre so that agreement reads as blank paper). Used by
// difference_image (job/compare.h) and the colour bars of the contact sheet (contact_sheet.h), so
// that a bar shows exactly the colours of the images it explains.
#pragma once

#include <algorithm>

#include "candela/core/spectrum.h"

namespace candela {

// t is the difference over the scale shown at full saturation; clamped to [-1, 1]. Linear RGB
// meant to be written without the sRGB curve (WriteOptions::srgb = false).
inline Color signed_false_colour(double t) {
  t = std::clamp(t, -1.0, 1.0);
  return t >= 0.0 ? Color(1.0, 1.0 - t, 1.0 - t) : Color(1.0 + t, 1.0 + t, 1.0);
}

}  // namespace candela
