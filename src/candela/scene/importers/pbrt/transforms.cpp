#include "candela/scene/importers/pbrt/transforms.h"

#include <cmath>

namespace candela::pbrt {

Mat4 rotate_matrix(double degrees, const Vec3& axis) {
  const Vec3 a = glm::normalize(axis);
  const double theta = degrees * kPi / 180.0;
  const double s = std::sin(theta), c = std::cos(theta);
  double r[3][3];  // r[row][col], pbrt-v4 transform.h Rotate(sinTheta, cosTheta, axis)
  r[0][0] = a.x * a.x + (1 - a.x * a.x) * c;
  r[0][1] = a.x * a.y * (1 - c) - a.z * s;
  r[0][2] = a.x * a.z * (1 - c) + a.y * s;
  r[1][0] = a.x * a.y * (1 - c) + a.z * s;
  r[1][1] = a.y * a.y + (1 - a.y * a.y) * c;
  r[1][2] = a.y * a.z * (1 - c) - a.x * s;
  r[2][0] = a.x * a.z * (1 - c) - a.y * s;
  r[2][1] = a.y * a.z * (1 - c) + a.x * s;
  r[2][2] = a.z * a.z + (1 - a.z * a.z) * c;
  Mat4 m(1.0);
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) m[col][row] = r[row][col];
  return m;
}

std::optional<Mat4> look_at_matrix(const Vec3& pos, const Vec3& look, const Vec3& up) {
  if (glm::length(look - pos) == 0.0 || glm::length(up) == 0.0) return std::nullopt;
  const Vec3 dir = glm::normalize(look - pos);
  const Vec3 c = glm::cross(glm::normalize(up), dir);
  if (glm::length(c) == 0.0) return std::nullopt;
  const Vec3 right = glm::normalize(c);
  const Vec3 new_up = glm::cross(dir, right);
  Mat4 world_from_camera(1.0);
  world_from_camera[0] = Vec4(right, 0.0);
  world_from_camera[1] = Vec4(new_up, 0.0);
  world_from_camera[2] = Vec4(dir, 0.0);
  world_from_camera[3] = Vec4(pos, 1.0);
  return glm::inverse(world_from_camera);
}

Mat4 matrix_from_pbrt(const std::vector<double>& v) {
  Mat4 m(1.0);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) m[c][r] = v[4 * c + r];
  return m;
}

}  // namespace candela::pbrt
