// Images as plain data: a linear float RGB picture and the extra layers an EXR file can carry
// beside it. The film (film/film.h) resolves into an Image; textures and environment maps are
// Images read from files (image_io.h).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "candela/core/spectrum.h"

namespace candela {

// A linear float RGB image, row 0 at the top; rgb.size() == 3 * width * height.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<float> rgb;

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgb(static_cast<size_t>(3) * w * h, 0.0f) {}
  Color at(int x, int y) const {
    const size_t i = 3 * (static_cast<size_t>(y) * width + x);
    return Color(rgb[i], rgb[i + 1], rgb[i + 2]);
  }
  void set(int x, int y, const Color& c) {
    const size_t i = 3 * (static_cast<size_t>(y) * width + x);
    rgb[i] = static_cast<float>(c.r);
    rgb[i + 1] = static_cast<float>(c.g);
    rgb[i + 2] = static_cast<float>(c.b);
  }
};

// An 8-bit RGB image: the codes a PNG file holds (after exposure, clamping and the sRGB curve:
// to_8bit, image_io.h), not linear values; row 0 at the top, rgb.size() == 3 * width * height.
struct Image8 {
  int width = 0;
  int height = 0;
  std::vector<unsigned char> rgb;

  Image8() = default;
  Image8(int w, int h) : width(w), height(h), rgb(static_cast<size_t>(3) * w * h, 0) {}
  const unsigned char* at(int x, int y) const {
    return &rgb[3 * (static_cast<size_t>(y) * width + x)];
  }
  unsigned char* at(int x, int y) { return &rgb[3 * (static_cast<size_t>(y) * width + x)]; }
};

// One extra layer of an EXR file beside the beauty image: `channels` names (e.g. {"R","G","B"}
// or {"Z"}) stored as "<name>.<channel>", interleaved float data, width x height pixels.
struct ImageLayer {
  std::string name;
  std::vector<std::string> channels;
  std::vector<float> data;
};

}  // namespace candela
