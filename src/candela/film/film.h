// The accumulation film: per pixel the sum of radiance samples and their count (box filter).
// Tiles write disjoint pixels, so add_sample needs no locking.
#pragma once

#include <cstdint>
#include <vector>

#include "candela/core/large_buffer.h"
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

class Film {
 public:
  Film(int width, int height);

  int width() const { return width_; }
  int height() const { return height_; }

  void add_sample(int x, int y, const Color& radiance) {
    Pixel& p = pixels_[static_cast<size_t>(y) * width_ + x];
    p.sum += radiance;
    p.count += 1;
  }
  uint32_t sample_count(int x, int y) const {
    return pixels_[static_cast<size_t>(y) * width_ + x].count;
  }
  // Mean of the samples so far; black for a pixel with none (an interrupted render).
  Color pixel(int x, int y) const;
  uint64_t total_samples() const;

  Image resolve() const;

 private:
  struct Pixel {  // all-zero bytes = no samples (LargeBuffer)
    Color sum;
    uint32_t count;
  };
  int width_;
  int height_;
  LargeBuffer<Pixel> pixels_;
};

}  // namespace candela
