// Shape transforms (DESIGN.md section 2): p' = T R S p, glRotate's right-handed rotation, the
// row-major matrix form, inverse-transpose normals, and mirrored meshes keeping their front side.
#include "candela/scene/transform.h"

#include <gtest/gtest.h>

#include <cmath>

namespace candela {
namespace {

void expect_near(const Vec3& a, const Vec3& b, double tol = 1e-12) {
  EXPECT_NEAR(glm::length(a - b), 0.0, tol) << "(" << a.x << ", " << a.y << ", " << a.z << ") vs ("
                                            << b.x << ", " << b.y << ", " << b.z << ")";
}

TEST(Transform, ScaleThenRotateThenTranslate) {
  // (1,2,3) -> scale 2 -> (2,4,6) -> 90 degrees about +z: (x, y) -> (-y, x) -> (-4,2,6) ->
  // +(1,1,1).
  const Transform t = make_transform(compose_srt(Vec3(2), Vec3(0, 0, 1), 90, Vec3(1, 1, 1)));
  expect_near(t.point(Vec3(1, 2, 3)), Vec3(-3, 3, 7));
  // Non-uniform: (1,1,1) -> (1,2,3) -> 90 degrees about +x: (y, z) -> (-z, y) -> (1,-3,2) -> +z 10.
  const Transform u = make_transform(compose_srt(Vec3(1, 2, 3), Vec3(1, 0, 0), 90, Vec3(0, 0, 10)));
  expect_near(u.point(Vec3(1, 1, 1)), Vec3(1, -3, 12));
  // Vectors ignore the translation.
  expect_near(u.vector(Vec3(1, 1, 1)), Vec3(1, -3, 2));
}

TEST(Transform, RotationIsRightHanded) {
  expect_near(Vec3(rotation_matrix(Vec3(0, 0, 1), 90) * Vec4(1, 0, 0, 1)), Vec3(0, 1, 0));
  expect_near(Vec3(rotation_matrix(Vec3(1, 0, 0), 90) * Vec4(0, 1, 0, 1)), Vec3(0, 0, 1));
  expect_near(Vec3(rotation_matrix(Vec3(0, 1, 0), 90) * Vec4(0, 0, 1, 1)), Vec3(1, 0, 0));
  // The axis need not be unit length.
  expect_near(Vec3(rotation_matrix(Vec3(0, 0, 5), 30) * Vec4(1, 0, 0, 1)),
              Vec3(std::cos(radians(30)), std::sin(radians(30)), 0));
  // 120 degrees about (1,1,1) permutes the axes: x -> y -> z -> x.
  expect_near(Vec3(rotation_matrix(Vec3(1, 1, 1), 120) * Vec4(1, 0, 0, 1)), Vec3(0, 1, 0), 1e-12);
}

TEST(Transform, MatrixIsRowMajor) {
  const double translate[4][4] = {{1, 0, 0, 5}, {0, 1, 0, 6}, {0, 0, 1, 7}, {0, 0, 0, 1}};
  expect_near(make_transform(matrix_from_rows(translate)).point(Vec3(1, 1, 1)), Vec3(6, 7, 8));
  const double rotate[4][4] = {{0, -1, 0, 0}, {1, 0, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
  expect_near(make_transform(matrix_from_rows(rotate)).point(Vec3(1, 0, 0)), Vec3(0, 1, 0));
  // The same matrix as compose_srt builds.
  const Mat4 srt = compose_srt(Vec3(2, 3, 4), Vec3(1, 2, 3), 40, Vec3(-1, 0, 2));
  double rows[4][4];
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) rows[r][c] = srt[c][r];
  EXPECT_EQ(matrix_from_rows(rows), srt);
}

TEST(Transform, NormalsUseTheInverseTranspose) {
  // The plane x + y = 0 stretched 2x in y: tangents (1,-1,0) and (0,0,1) stay perpendicular to
  // the transformed normal, which the plain matrix would not give.
  const Transform t = make_transform(compose_srt(Vec3(1, 2, 1), Vec3(0, 0, 1), 25, Vec3(3)));
  const Vec3 n = t.normal(glm::normalize(Vec3(1, 1, 0)));
  EXPECT_NEAR(glm::length(n), 1.0, 1e-12);
  EXPECT_NEAR(glm::dot(n, t.vector(Vec3(1, -1, 0))), 0.0, 1e-12);
  EXPECT_NEAR(glm::dot(n, t.vector(Vec3(0, 0, 1))), 0.0, 1e-12);
}

TEST(Transform, SimilarityScale) {
  EXPECT_NEAR(*similarity_scale(compose_srt(Vec3(2), Vec3(1, 2, 3), 33, Vec3(5))), 2.0, 1e-12);
  EXPECT_NEAR(*similarity_scale(scale_matrix(Vec3(-3, 3, 3))), 3.0, 1e-12);  // a mirror too
  EXPECT_FALSE(similarity_scale(scale_matrix(Vec3(1, 2, 1))).has_value());
  EXPECT_FALSE(
      similarity_scale(compose_srt(Vec3(1, 1, 1.01), Vec3(1, 0, 0), 45, Vec3(0))).has_value());
}

TEST(Transform, MirroredMeshKeepsItsFrontSide) {
  // A tetrahedron with counter-clockwise faces seen from outside (outward geometric normals).
  TriangleMeshShape mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  mesh.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  mesh.normals = {glm::normalize(Vec3(-1, -1, -1)), {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const Transform mirror = make_transform(compose_srt(Vec3(-1, 2, 1), Vec3(0, 1, 0), 10, Vec3(4)));
  ASSERT_TRUE(mirror.swaps_handedness());
  transform_mesh(mesh, mirror);
  Vec3 centre(0.0);
  for (const Vec3& p : mesh.positions) centre += p / 4.0;
  for (const glm::ivec3& t : mesh.triangles) {
    const Vec3 &a = mesh.positions[t.x], &b = mesh.positions[t.y], &c = mesh.positions[t.z];
    EXPECT_GT(glm::dot(glm::cross(b - a, c - a), (a + b + c) / 3.0 - centre), 0.0);  // outward
  }
  // Shading normals: transformed by the inverse transpose, still outward at each vertex.
  expect_near(mesh.normals[1], mirror.normal(Vec3(1, 0, 0)));
  EXPECT_GT(glm::dot(mesh.normals[1], mesh.positions[1] - centre), 0.0);
}

TEST(Transform, NonMirroringTransformKeepsTheWinding) {
  TriangleMeshShape mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.triangles = {{0, 1, 2}};
  transform_mesh(mesh, make_transform(compose_srt(Vec3(2), Vec3(1, 0, 0), 90, Vec3(0))));
  EXPECT_EQ(mesh.triangles[0], glm::ivec3(0, 1, 2));
  // +z rotated 90 degrees about +x is -y.
  const Vec3 n =
      glm::cross(mesh.positions[1] - mesh.positions[0], mesh.positions[2] - mesh.positions[0]);
  expect_near(glm::normalize(n), Vec3(0, -1, 0));
}

}  // namespace
}  // namespace candela
