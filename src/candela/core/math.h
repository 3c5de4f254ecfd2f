// Vector types and small numeric helpers shared by every module.
// candela's own code works in double precision (glm::dvec3); only the buffers handed to Embree are
// float. Double keeps the OpenGL equation reproducible to 1e-5 relative even for high shininess,
// where (n.h)^100 amplifies any error in the hit point a hundredfold.
#pragma once

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace candela {

using Vec2 = glm::dvec2;
using Vec3 = glm::dvec3;
using Vec4 = glm::dvec4;
using Mat4 = glm::dmat4;
using Mat3 = glm::dmat3;

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kInvPi = 1.0 / kPi;
inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

inline double radians(double degrees) {
  return degrees * (kPi / 180.0);
}
inline double degrees(double rad) {
  return rad * (180.0 / kPi);
}

inline double max_component(const Vec3& v) {
  return std::max(v.x, std::max(v.y, v.z));
}
inline double min_component(const Vec3& v) {
  return std::min(v.x, std::min(v.y, v.z));
}
inline bool is_finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Builds an orthonormal basis (s, t) around unit vector n (Duff et al. 2017, "Building an
// Orthonormal Basis, Revisited", JCGT 6(1)).
inline void orthonormal_basis(const Vec3& n, Vec3& s, Vec3& t) {
  const double sign = std::copysign(1.0, n.z);
  const double a = -1.0 / (sign + n.z);
  const double b = n.x * n.y * a;
  s = Vec3(1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x);
  t = Vec3(b, sign + n.y * n.y * a, -n.y);
}

// Mirror direction of w about n: w_s = 2 (w.n) n - w (the seed chapter, section 6.3.3).
inline Vec3 reflect_about(const Vec3& w, const Vec3& n) {
  return 2.0 * glm::dot(w, n) * n - w;
}

// x^e for the OpenGL spot exponent and shininess, x in [0, 1] (used by `local`'s OpenGL
// equation and by every integrator's spot lights, so that they agree bit for bit). 0 and 1 are
// common (the spot lights that stand for emitters have exponent 1, diffuse materials shininess 0)
// and OpenGL shininess is mostly a small integer (the spec clamps it to [0, 128]): std::pow costs
// 15-30 ns, repeated squaring a few multiplications (within a few ulps of pow).
inline double pow_exponent(double x, double e) {
  if (e == 0.0) return 1.0;  // 0^0 = 1 (spec section 2.14.1)
  if (e == 1.0) return x;
  if (e > 0.0 && e <= 128.0 && e == std::floor(e)) {
    auto n = static_cast<unsigned>(e);
    double result = 1.0;
    for (double base = x; n != 0; n >>= 1, base *= base)
      if (n & 1u) result *= base;
    return result;
  }
  return std::pow(x, e);
}

}  // namespace candela
