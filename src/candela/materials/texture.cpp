#include "candela/materials/texture.h"

#include <cmath>

#include "candela/core/error.h"

namespace candela {

namespace {
// i mod n in [0, n), computed in double so that large coordinates cannot overflow an int before
// wrapping. m can round up to n for i just below a multiple of n; a NaN coordinate (which no
// shape produces) gives 0 rather than undefined behaviour.
int wrap(double i, int n) {
  const double m = i - n * std::floor(i / n);
  return m >= 0.0 && m < n ? static_cast<int>(m) : 0;
}
}  // namespace

Color eval_checker(const Texture& texture, const Vec2& st) {
  const double sum = std::floor(st.x) + std::floor(st.y);
  return std::fmod(sum, 2.0) == 0.0 ? texture.even : texture.odd;
}

Color eval_image(const Image& image, const Vec2& st) {
  // Continuous texel coordinates with texel centres at integers; image row 0 is at the top,
  // so the row grows as v falls.
  const double x = st.x * image.width - 0.5;
  const double y = (1.0 - st.y) * image.height - 0.5;
  const double fx = std::floor(x), fy = std::floor(y);
  const double tx = x - fx, ty = y - fy;
  const int x0 = wrap(fx, image.width), x1 = wrap(fx + 1.0, image.width);
  const int y0 = wrap(fy, image.height), y1 = wrap(fy + 1.0, image.height);
  return (1.0 - ty) * ((1.0 - tx) * image.at(x0, y0) + tx * image.at(x1, y0)) +
         ty * ((1.0 - tx) * image.at(x0, y1) + tx * image.at(x1, y1));
}

Color eval_texture(int index, const Scene& scene, const Vec2& uv) {
  CANDELA_CHECK(index >= 0 && index < static_cast<int>(scene.textures.size()));
  const Texture& texture = scene.textures[index];
  const Vec2 st = texture_coordinates(texture, uv);
  if (texture.type == Texture::Type::kChecker) return eval_checker(texture, st);
  CANDELA_CHECK(texture.image >= 0 &&
                texture.image < static_cast<int>(scene.texture_images.size()));
  return eval_image(scene.texture_images[texture.image], st);
}

}  // namespace candela
