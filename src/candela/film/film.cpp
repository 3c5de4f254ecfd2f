#include "candela/film/film.h"

#include "candela/core/error.h"

namespace candela {

Film::Film(int width, int height)
    : width_(width), height_(height), pixels_(static_cast<size_t>(width) * height) {
  CANDELA_CHECK(width > 0 && height > 0);
}

Color Film::pixel(int x, int y) const {
  const Pixel& p = pixels_[static_cast<size_t>(y) * width_ + x];
  return p.count ? p.sum / static_cast<double>(p.count) : Color(0.0);
}

uint64_t Film::total_samples() const {
  uint64_t n = 0;
  for (const Pixel& p : pixels_) n += p.count;
  return n;
}

Image Film::resolve() const {
  Image img(width_, height_);
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) img.set(x, y, pixel(x, y));
  return img;
}

}  // namespace candela
