#include "candela/gl/gl_camera.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <array>
#include <cmath>

#include "candela/gl/gl_api.h"

namespace candela {

namespace {

// Near and far distances along the view axis that enclose the scene's box (with a margin), near
// no closer than far / 2^16 so that a 24-bit depth buffer keeps about 8 bits of resolution.
std::pair<double, double> depth_range(const glm::dmat4& view, const Bounds3& bounds) {
  if (bounds.empty()) return {0.01, 100.0};
  double z_near = kInfinity, z_far = 0.0;
  for (int i = 0; i < 8; ++i) {
    const Vec3 corner((i & 1) ? bounds.hi.x : bounds.lo.x, (i & 2) ? bounds.hi.y : bounds.lo.y,
                      (i & 4) ? bounds.hi.z : bounds.lo.z);
    const double depth = -(view * glm::dvec4(corner, 1.0)).z;  // eye space looks down -z
    z_near = std::min(z_near, depth);
    z_far = std::max(z_far, depth);
  }
  const double extent = glm::length(bounds.hi - bounds.lo);
  z_far = std::max(z_far, 0.0) + 0.01 * extent + 1e-6;
  z_near = std::max(z_near - 0.01 * extent, z_far / 65536.0);
  return {z_near, z_far};
}

}  // namespace

GlView make_gl_view(const CameraDesc& camera, const Bounds3& bounds, const Vec2& offset) {
  GlView v;
  v.view = glm::lookAt(camera.position, camera.look_at, camera.up);
  const auto [z_near, z_far] = depth_range(v.view, bounds);
  const double aspect = static_cast<double>(camera.width) / camera.height;
  if (camera.type == CameraDesc::Type::kOrthographic) {
    const double h = camera.ortho_height * 0.5;
    v.projection = glm::ortho(-h * aspect, h * aspect, -h, h, z_near, z_far);
  } else {
    v.projection = glm::perspective(radians(camera.fov_deg), aspect, z_near, z_far);
  }
  // A sample at `offset` in the pixel instead of its centre: shift the image by
  // (0.5 - offset) pixels, in NDC 2/W per pixel (y grows upward in NDC, downward in the film).
  const glm::dvec3 shift((0.5 - offset.x) * 2.0 / camera.width,
                         -(0.5 - offset.y) * 2.0 / camera.height, 0.0);
  v.projection = glm::translate(glm::dmat4(1.0), shift) * v.projection;
  return v;
}

void load_gl_view(const GlView& view) {
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(glm::value_ptr(view.projection));
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(glm::value_ptr(view.view));
}

}  // namespace candela
