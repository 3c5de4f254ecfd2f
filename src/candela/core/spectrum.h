// Linear RGB colour. Radiance, irradiance and intensity are all carried as Color; the name of the
// variable says which quantity it holds.
#pragma once

#include "candela/core/math.h"

namespace candela {

using Color = glm::dvec3;

// Rec. 709 / sRGB luminance weights (ITU-R BT.709).
inline double luminance(const Color& c) {
  return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
}
inline bool is_black(const Color& c) {
  return c.r == 0.0 && c.g == 0.0 && c.b == 0.0;
}
inline Color clamp01(const Color& c) {
  return glm::clamp(c, Color(0.0), Color(1.0));
}

}  // namespace candela
