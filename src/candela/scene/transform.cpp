#include "candela/scene/transform.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "candela/core/error.h"
#include "candela/scene/scene_limits.h"

namespace candela {

Transform make_transform(const Mat4& matrix) {
  const Mat3 linear(matrix);
  CANDELA_CHECK(glm::determinant(linear) != 0.0);
  Transform t;
  t.matrix = matrix;
  t.normal_matrix = glm::transpose(glm::inverse(linear));
  return t;
}

std::string transform_problem(const Mat4& matrix) {
  double largest = 0.0;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(matrix[c][r]))
        return fmt::format("expected a transform of finite numbers, found {} in row {}, column {}",
                           matrix[c][r], r, c);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) largest = std::max(largest, std::abs(matrix[c][r]));
  if (!(largest >= limits::kMinTransformScale && largest <= limits::kMaxTransformScale))
    return fmt::format(
        "expected a transform whose largest scale/rotation entry is in [{:g}, {:g}] "
        "(docs/SCENE_FORMAT.md \"Limits\"), found {:g}",
        limits::kMinTransformScale, limits::kMaxTransformScale, largest);
  const Mat3 normalised = Mat3(matrix) / largest;
  const double det = glm::determinant(normalised);
  if (!(std::abs(det) > limits::kMinRelativeDeterminant))
    return fmt::format(
        "expected a non-singular transform (|det| of its 3x3 part / its largest entry^3 > {:g}), "
        "found {:.3g}: it flattens shapes onto a plane, a line or a point",
        limits::kMinRelativeDeterminant, det);
  const Vec3 t(matrix[3]);
  if (!limits::representable_point(t))
    return fmt::format("expected a translation within +-{:g} scene units, found [{:g}, {:g}, {:g}]",
                       limits::kMaxCoordinate, t.x, t.y, t.z);
  return {};
}

Mat4 scale_matrix(const Vec3& s) {
  Mat4 m(1.0);
  m[0][0] = s.x;
  m[1][1] = s.y;
  m[2][2] = s.z;
  return m;
}

Mat4 rotation_matrix(const Vec3& axis, double degrees) {
  const Vec3 a = glm::normalize(axis);
  const double c = std::cos(radians(degrees)), s = std::sin(radians(degrees)), k = 1.0 - c;
  // glRotate, OpenGL 2.1 section 2.11.2, written row by row; glm stores columns: m[col][row].
  const double rows[4][4] = {
      {a.x * a.x * k + c, a.x * a.y * k - a.z * s, a.x * a.z * k + a.y * s, 0.0},
      {a.y * a.x * k + a.z * s, a.y * a.y * k + c, a.y * a.z * k - a.x * s, 0.0},
      {a.x * a.z * k - a.y * s, a.y * a.z * k + a.x * s, a.z * a.z * k + c, 0.0},
      {0.0, 0.0, 0.0, 1.0}};
  return matrix_from_rows(rows);
}

Mat4 translation_matrix(const Vec3& t) {
  Mat4 m(1.0);
  m[3] = Vec4(t, 1.0);
  return m;
}

Mat4 compose_srt(const Vec3& scale, const Vec3& axis, double degrees, const Vec3& translate) {
  return translation_matrix(translate) * rotation_matrix(axis, degrees) * scale_matrix(scale);
}

Mat4 matrix_from_rows(const double rows[4][4]) {
  Mat4 m(0.0);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m[c][r] = rows[r][c];
  return m;
}

std::optional<double> similarity_scale(const Mat4& matrix, double tolerance) {
  // A = s Q with Q orthogonal  <=>  A^T A = s^2 I.
  const Mat3 a(matrix);
  const Mat3 ata = glm::transpose(a) * a;
  const double s2 = (ata[0][0] + ata[1][1] + ata[2][2]) / 3.0;
  if (!(s2 > 0.0)) return std::nullopt;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      if (std::abs(ata[c][r] - (r == c ? s2 : 0.0)) > tolerance * s2) return std::nullopt;
  return std::sqrt(s2);
}

void transform_mesh(TriangleMeshShape& mesh, const Transform& t) {
  for (Vec3& p : mesh.positions) p = t.point(p);
  for (Vec3& n : mesh.normals) n = t.normal(n);
  if (t.swaps_handedness())
    for (glm::ivec3& tri : mesh.triangles) std::swap(tri.y, tri.z);
}

}  // namespace candela
