// Tungsten "transform" values (src/core/io/JsonPtr.cpp, JsonPtr::get(Mat4f &)).
#include "candela/scene/importers/tungsten/tungsten_transform.h"

#include <cmath>

namespace candela::tungsten {

namespace {

// Tungsten's randomOrtho (JsonPtr.cpp): a unit vector orthogonal to a.
Vec3 random_ortho(const Vec3& a) {
  const Vec3 res = std::abs(a.x) > std::abs(a.y) ? Vec3(0, 1, 0) : Vec3(1, 0, 0);
  return glm::normalize(glm::cross(a, res));
}

// Tungsten's gramSchmidt(a, b, c) (JsonPtr.cpp), thresholds included.
void gram_schmidt(Vec3& a, Vec3& b, Vec3& c) {
  a = glm::normalize(a);
  b -= a * glm::dot(a, b);
  b = glm::dot(b, b) < 1e-5 ? random_ortho(a) : glm::normalize(b);
  c -= a * glm::dot(a, c);
  c -= b * glm::dot(b, c);
  c = glm::dot(c, c) < 1e-5 ? glm::cross(a, b) : glm::normalize(c);
}

Vec3 read_vec3_nonzero(const Node& node) {
  const Vec3 v = read_vec3_or_number(node);
  if (v == Vec3(0.0)) node.fail_expected("a non-zero direction");
  return v;
}

}  // namespace

Mat4 rotation_yxz(const Vec3& degrees) {
  // Mat4f::rotYXZ, entry by entry (src/core/math/Mat4f.cpp). It equals Ry(-ry) Rx(rx) Rz(rz) in
  // the right-handed convention: Tungsten's rotation about y turns +x towards +z.
  const Vec3 r = degrees * (kPi / 180.0);
  const double c0 = std::cos(r.x), c1 = std::cos(r.y), c2 = std::cos(r.z);
  const double s0 = std::sin(r.x), s1 = std::sin(r.y), s2 = std::sin(r.z);
  const double rows[3][3] = {{c1 * c2 - s1 * s0 * s2, -c1 * s2 - s1 * s0 * c2, -s1 * c0},
                             {c0 * s2, c0 * c2, -s0},
                             {s1 * c2 + c1 * s0 * s2, -s1 * s2 + c1 * s0 * c2, c1 * c0}};
  Mat4 m(1.0);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m[j][i] = rows[i][j];  // glm: m[column][row]
  return m;
}

Vec3 column_lengths(const Mat4& m) {
  return Vec3(glm::length(Vec3(m[0])), glm::length(Vec3(m[1])), glm::length(Vec3(m[2])));
}

Mat4 read_transform(const Node& node, Context& context) {
  if (node.json().is_array()) {
    if (node.json().size() != 16) node.fail_expected("a matrix of 16 numbers (row-major)");
    Mat4 m(1.0);
    for (int i = 0; i < 16; ++i) m[i % 4][i / 4] = node.at(static_cast<size_t>(i)).number();
    return m;
  }
  if (!node.json().is_object())
    node.fail_expected("a transform: an object (position, rotation, scale, ...) or 16 numbers");
  context.note_unknown_keys(
      node, {"position", "look_at", "up", "x_axis", "y_axis", "z_axis", "scale", "rotation"});
  Vec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  const Vec3 pos = node.has("position") ? read_vec3_or_number(node.child("position")) : Vec3(0.0);
  bool explicit_x = false, explicit_y = false, explicit_z = false;
  if (node.has("look_at")) {
    z = read_vec3_or_number(node.child("look_at")) - pos;
    if (z == Vec3(0.0)) node.child("look_at").fail("look_at equals position");
    explicit_z = true;
  }
  if (node.has("up")) y = read_vec3_nonzero(node.child("up")), explicit_y = true;
  if (node.has("x_axis")) x = read_vec3_nonzero(node.child("x_axis")), explicit_x = true;
  if (node.has("y_axis")) y = read_vec3_nonzero(node.child("y_axis")), explicit_y = true;
  if (node.has("z_axis")) z = read_vec3_nonzero(node.child("z_axis")), explicit_z = true;
  switch ((explicit_z ? 4 : 0) + (explicit_y ? 2 : 0) + (explicit_x ? 1 : 0)) {
    case 1:
      gram_schmidt(x, z, y);
      break;
    case 2:
      gram_schmidt(y, z, x);
      break;
    case 3:
      gram_schmidt(y, x, z);
      break;
    case 5:
      gram_schmidt(z, x, y);
      break;
    default:
      gram_schmidt(z, y, x);
      break;  // cases 0, 4, 6, 7
  }
  if (glm::dot(glm::cross(x, y), z) < 0.0) {
    if (!explicit_x)
      x = -x;
    else if (!explicit_y)
      y = -y;
    else
      z = -z;
  }
  if (node.has("scale")) {
    const Vec3 s = read_vec3_or_number(node.child("scale"));
    x *= s.x, y *= s.y, z *= s.z;
  }
  if (node.has("rotation")) {
    const Mat3 r(rotation_yxz(read_vec3_or_number(node.child("rotation"))));
    x = r * x, y = r * y, z = r * z;
  }
  Mat4 m(1.0);
  m[0] = Vec4(x, 0.0);
  m[1] = Vec4(y, 0.0);
  m[2] = Vec4(z, 0.0);
  m[3] = Vec4(pos, 1.0);
  return m;
}

}  // namespace candela::tungsten
