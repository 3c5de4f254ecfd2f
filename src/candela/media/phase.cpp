#include "candela/media/phase.h"

#include <algorithm>
#include <cmath>

namespace candela {

double henyey_greenstein(double cos_theta, double g) {
  // pbrt 4e eq. 11.12 with the scattering angle's cosine (FORMULAS.md section 7).
  const double denom = 1.0 + g * g - 2.0 * g * cos_theta;
  return (1.0 - g * g) / (4.0 * kPi * denom * std::sqrt(std::max(denom, 0.0)));
}

PhaseSample HGPhase::sample(const Vec3& wo, const Vec2& u) const {
  double cos_theta;
  if (std::abs(g) < 1e-3) {
    cos_theta = 1.0 - 2.0 * u.x;  // isotropic (the formula below divides by g)
  } else {
    const double s = (1.0 - g * g) / (1.0 - g + 2.0 * g * u.x);
    cos_theta = (1.0 + g * g - s * s) / (2.0 * g);
  }
  cos_theta = std::clamp(cos_theta, -1.0, 1.0);
  const double sin_theta = std::sqrt(std::max(0.0, 1.0 - cos_theta * cos_theta));
  const double phi = 2.0 * kPi * u.y;
  const Vec3 forward = -wo;
  Vec3 s, t;
  orthonormal_basis(forward, s, t);
  const Vec3 wi = glm::normalize(sin_theta * std::cos(phi) * s + sin_theta * std::sin(phi) * t +
                                 cos_theta * forward);
  const double p = henyey_greenstein(cos_theta, g);
  return {wi, p, p};
}

}  // namespace candela
