// Affine transforms of shapes (DESIGN.md section 2, "transform"): `scale` (a number or
// [sx, sy, sz]) is applied first, then `rotate` ([axis_x, axis_y, axis_z, degrees], right-handed),
// then `translate`; i.e. p' = T R S p. The "matrix" form gives the 4x4 matrix row-major.
//
// Normals transform by the inverse transpose of the linear part (pbrt-v4, section 3.10.3).
//
// Mirroring transforms (negative determinant): the cross product of transformed edges picks up
// the sign of the determinant, (A e1) x (A e2) = det(A) A^-T (e1 x e2), so a counter-clockwise
// triangle would show its back side where the original showed its front. transform_mesh therefore
// reverses the winding of every triangle when det < 0: after any transform, a triangle's front
// side (the one from which it appears counter-clockwise) is the image of its original front side
// and agrees with its transformed shading normals. A closed mesh whose faces point outwards still
// points outwards after mirroring. (pbrt-v4 does the same through
// Transform::SwapsHandedness in its triangle intersection.)
#pragma once

#include <optional>
#include <string>

#include "candela/core/math.h"
#include "candela/scene/scene.h"

namespace candela {

struct Transform {
  Mat4 matrix{1.0};         // column-major (glm): p' = matrix * (p, 1)
  Mat3 normal_matrix{1.0};  // inverse transpose of the upper-left 3x3

  Vec3 point(const Vec3& p) const { return Vec3(matrix * Vec4(p, 1.0)); }
  Vec3 vector(const Vec3& v) const { return Mat3(matrix) * v; }
  Vec3 normal(const Vec3& n) const { return glm::normalize(normal_matrix * n); }
  double determinant() const { return glm::determinant(Mat3(matrix)); }
  bool swaps_handedness() const { return determinant() < 0.0; }
  bool is_identity() const { return matrix == Mat4(1.0); }
};

// The transform of an affine matrix, which must be invertible (CANDELA_CHECK; user input is
// checked first with transform_problem).
Transform make_transform(const Mat4& matrix);

// Empty when the affine `matrix` is usable; else what a user must be told, e.g. "expected a
// non-singular transform ...". The linear part is divided by its largest entry before its
// determinant is taken, so the test is relative to the scale (a uniform scale of 1e-100 is fine,
// [1, 1, 1e-300] is singular) and cannot underflow (docs/SCENE_FORMAT.md "Limits").
std::string transform_problem(const Mat4& matrix);

Mat4 scale_matrix(const Vec3& s);
// Rotation by `degrees` about `axis` (need not be unit, must be non-zero), counter-clockwise when
// looking from the tip of the axis towards the origin: the matrix of glRotate (OpenGL 2.1
// specification, section 2.11.2), i.e. Rodrigues' rotation formula.
Mat4 rotation_matrix(const Vec3& axis, double degrees);
Mat4 translation_matrix(const Vec3& t);
// T * R * S: scale first, then rotate, then translate.
Mat4 compose_srt(const Vec3& scale, const Vec3& axis, double degrees, const Vec3& translate);
// rows[i][j] is row i, column j.
Mat4 matrix_from_rows(const double rows[4][4]);

// If the linear part is s * Q with Q orthogonal (a similarity: uniform scale, rotation, maybe a
// mirror), returns s > 0; otherwise nullopt. `tolerance` is relative to s^2 and allows for
// matrices typed with a few digits.
std::optional<double> similarity_scale(const Mat4& matrix, double tolerance = 1e-5);

// Applies `t` to positions and normals; reverses the winding when t mirrors (see above).
void transform_mesh(TriangleMeshShape& mesh, const Transform& t);

}  // namespace candela
