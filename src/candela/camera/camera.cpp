#include "candela/camera/camera.h"

#include <cmath>

#include "candela/core/sampling.h"

namespace candela {

Camera::Camera(const CameraDesc& desc) : desc_(desc) {
  forward_ = glm::normalize(desc.look_at - desc.position);
  right_ = glm::normalize(glm::cross(forward_, desc.up));
  up_ = glm::cross(right_, forward_);
  aspect_ = static_cast<double>(desc.width) / desc.height;
  half_height_ = desc.type == CameraDesc::Type::kPerspective ? std::tan(radians(desc.fov_deg) * 0.5)
                                                             : desc.ortho_height * 0.5;
  focus_distance_ =
      desc.focus_distance > 0.0 ? desc.focus_distance : glm::length(desc.look_at - desc.position);
}

Ray Camera::generate_ray(double px, double py, const Vec2& lens) const {
  // NDC per DESIGN.md section 2: x right in [-1, 1], y up in [-1, 1].
  const double ndc_x = px / desc_.width * 2.0 - 1.0;
  const double ndc_y = 1.0 - py / desc_.height * 2.0;
  const Vec3 offset = (ndc_x * half_height_ * aspect_) * right_ + (ndc_y * half_height_) * up_;
  if (desc_.type == CameraDesc::Type::kOrthographic)
    return Ray{desc_.position + offset, forward_, 0.0, kInfinity};
  const Vec3 dir = glm::normalize(forward_ + offset);
  if (desc_.lens_radius <= 0.0) return Ray{desc_.position, dir, 0.0, kInfinity};
  // Thin lens (pbrt 4e section 5.2.3): the ray through the lens point passes through the point
  // where the pinhole ray meets the plane of focus.
  const Vec2 d = desc_.lens_radius * sample_disk_concentric(lens);
  const Vec3 origin = desc_.position + d.x * right_ + d.y * up_;
  const Vec3 focus = desc_.position + dir * (focus_distance_ / glm::dot(dir, forward_));
  return Ray{origin, glm::normalize(focus - origin), 0.0, kInfinity};
}

}  // namespace candela
