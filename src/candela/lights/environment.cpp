#include "candela/lights/environment.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "candela/core/error.h"
#include "candela/image/image_io.h"
#include "candela/scene/scene_limits.h"

namespace candela {

namespace {
// Issue 17: an environment map's texels, scaled by `radiance`, must be finite and within the
// radiance limit of the scene format (scene/scene_limits.h, docs/SCENE_FORMAT.md "Limits"), as
// image textures are (scene_json_textures.cpp): one NaN texel puts NaN in every pixel whose paths
// see it.
Image checked_map(Image image, const std::string& file, const Color& radiance) {
  if (const std::string bad = first_non_finite_texel(image); !bad.empty())
    throw InputError(
        fmt::format("environment map '{}': {} (an environment map must hold finite "
                    "values)",
                    file, bad));
  const double scale = std::max({radiance.r, radiance.g, radiance.b});
  for (std::size_t i = 0; i < image.rgb.size(); ++i)
    if (std::abs(image.rgb[i]) * scale > limits::kMaxRadiance)
      throw InputError(fmt::format(
          "environment map '{}': texel ({}, {}) channel {} is {} (x radiance {}), above the "
          "radiance limit {:g} (docs/SCENE_FORMAT.md \"Limits\")",
          file, (i / 3) % static_cast<std::size_t>(image.width),
          (i / 3) / static_cast<std::size_t>(image.width), i % 3, image.rgb[i], scale,
          limits::kMaxRadiance));
  return image;
}
}  // namespace

Environment::Environment(const Scene& scene) {
  for (const Light& light : scene.lights) {
    const auto* env = std::get_if<EnvironmentLight>(&light);
    if (!env) continue;
    if (env->file.empty())
      constant_ += env->radiance;
    else
      maps_.push_back(
          Map{checked_map(read_image(env->file), env->file, env->radiance), env->radiance});
  }
}

Vec2 direction_to_equirect(const Vec3& d) {
  double u = 0.5 + std::atan2(d.x, -d.z) / (2.0 * kPi);
  if (u >= 1.0) u -= 1.0;
  const double v = std::acos(std::clamp(d.y, -1.0, 1.0)) / kPi;
  return Vec2(u, v);
}

Vec3 equirect_to_direction(const Vec2& uv) {
  const double phi = (uv.x - 0.5) * 2.0 * kPi, theta = uv.y * kPi;
  return Vec3(std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi));
}

namespace {
// Bilinear lookup between pixel centres, wrapping in u and clamping in v.
Color bilinear(const Image& img, const Vec2& uv) {
  const double x = uv.x * img.width - 0.5, y = uv.y * img.height - 0.5;
  const double fx = std::floor(x), fy = std::floor(y);
  const double tx = x - fx, ty = y - fy;
  const auto px = [&](int i) { return ((i % img.width) + img.width) % img.width; };
  const auto py = [&](int j) { return std::clamp(j, 0, img.height - 1); };
  const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
  return (1 - ty) * ((1 - tx) * img.at(px(x0), py(y0)) + tx * img.at(px(x0 + 1), py(y0))) +
         ty * ((1 - tx) * img.at(px(x0), py(y0 + 1)) + tx * img.at(px(x0 + 1), py(y0 + 1)));
}
}  // namespace

Color Environment::radiance(const Vec3& direction) const {
  if (maps_.empty()) return constant_;
  return radiance_equirect(direction_to_equirect(direction));
}

Color Environment::radiance_equirect(const Vec2& uv) const {
  Color L = constant_;
  for (const Map& m : maps_) L += m.scale * bilinear(m.image, uv);
  return L;
}

int Environment::map_width() const {
  int w = 0;
  for (const Map& m : maps_) w = std::max(w, m.image.width);
  return w;
}

int Environment::map_height() const {
  int h = 0;
  for (const Map& m : maps_) h = std::max(h, m.image.height);
  return h;
}

}  // namespace candela
