// pbrt-v4's transforms (src/pbrt/util/transform.cpp) as glm matrices (column-major, p' = M p).
#pragma once

#include <optional>
#include <vector>

#include "candela/core/math.h"

namespace candela::pbrt {

// Translate and Scale are scene/transform.h's translation_matrix and scale_matrix.
// pbrt-v4 Rotate(theta, axis): right-handed rotation by `degrees` about the normalised axis
// (Rodrigues' formula, transform.cpp Rotate(sinTheta, cosTheta, axis)).
Mat4 rotate_matrix(double degrees, const Vec3& axis);
// pbrt-v4 LookAt(pos, look, up): camera-from-world, where world-from-camera has the columns
// right = normalize(cross(normalize(up), dir)), newUp = cross(dir, right), dir, pos.
// nullopt if up is parallel to dir or pos == look.
std::optional<Mat4> look_at_matrix(const Vec3& pos, const Vec3& look, const Vec3& up);
// The 16 numbers of "Transform" / "ConcatTransform": pbrt-v4 reads them row by row and then
// transposes (scene.cpp, Transpose(Transform(SquareMatrix<4>(tr)))), so they are the matrix's
// columns: m[c][r] = v[4c + r], which is glm's own column-major layout.
Mat4 matrix_from_pbrt(const std::vector<double>& v);

}  // namespace candela::pbrt
