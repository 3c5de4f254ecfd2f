#include "candela/gl/viewer/orbit_camera.h"

#include <algorithm>
#include <cmath>

namespace candela {

namespace {

// An orthonormal frame with `up` as its y axis: (x, up, z).
void up_frame(const Vec3& up, Vec3& x, Vec3& z) {
  const Vec3 a = std::abs(up.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 0, 1);
  z = glm::normalize(glm::cross(a, up));
  x = glm::cross(up, z);
}

}  // namespace

OrbitCamera::OrbitCamera(const CameraDesc& c)
    : start_(c), target_(c.look_at), world_up_(glm::normalize(c.up)) {
  const Vec3 offset = c.position - c.look_at;
  distance_ = glm::length(offset);
  Vec3 x, z;
  up_frame(world_up_, x, z);
  const Vec3 d = offset / distance_;
  pitch_ = std::asin(std::clamp(glm::dot(d, world_up_), -1.0, 1.0));
  yaw_ = std::atan2(glm::dot(d, x), glm::dot(d, z));
}

void OrbitCamera::orbit(double dx, double dy) {
  moved_ = true;
  yaw_ -= dx * 0.01;
  pitch_ = std::clamp(pitch_ + dy * 0.01, -1.55, 1.55);  // stay short of the poles
}

void OrbitCamera::pan(double dx, double dy, int height) {
  // One pixel moves the target by the size of a pixel at the target's distance.
  const double pixel = start_.type == CameraDesc::Type::kOrthographic
                           ? start_.ortho_height / height
                           : 2.0 * distance_ * std::tan(radians(start_.fov_deg) * 0.5) / height;
  moved_ = true;
  target_ += (-dx * pixel) * right() + (dy * pixel) * up();
}

void OrbitCamera::zoom(double steps) {
  moved_ = true;
  distance_ *= std::pow(0.9, steps);
}

CameraDesc OrbitCamera::camera(int width, int height) const {
  if (!moved_) {
    CameraDesc c = start_;
    c.width = width;
    c.height = height;
    return c;
  }
  Vec3 x, z;
  up_frame(world_up_, x, z);
  const Vec3 d =
      std::cos(pitch_) * (std::sin(yaw_) * x + std::cos(yaw_) * z) + std::sin(pitch_) * world_up_;
  CameraDesc c = start_;
  c.look_at = target_;
  c.position = target_ + distance_ * d;
  c.up = world_up_;
  c.width = width;
  c.height = height;
  return c;
}

Vec3 OrbitCamera::right() const {
  const CameraDesc c = camera(1, 1);
  return glm::normalize(glm::cross(c.look_at - c.position, world_up_));
}

Vec3 OrbitCamera::up() const {
  const CameraDesc c = camera(1, 1);
  return glm::normalize(glm::cross(right(), c.look_at - c.position));
}

}  // namespace candela
