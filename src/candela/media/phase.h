// The Henyey-Greenstein phase function (Henyey & Greenstein 1941; pbrt 4e section 11.3.1):
// p(cos theta) = (1 - g^2) / (4 pi (1 + g^2 - 2 g cos theta)^{3/2}), theta the SCATTERING angle
// (cos theta = 1: straight on), integral over the sphere 1, mean cosine g. Directions follow
// the BSDF convention: wo points back along the incoming ray (away from the point), wi away, so
// cos theta = dot(-wo, wi) (FORMULAS.md section 7: pbrt's HenyeyGreenstein(cos, g) takes
// dot(wo, wi) = -cos theta).
#pragma once

#include "candela/core/math.h"

namespace candela {

// p as a function of the cosine of the scattering angle; |g| < 1.
double henyey_greenstein(double cos_theta, double g);

struct PhaseSample {
  Vec3 wi;     // unit, away from the point
  double p;    // phase function value (1/sr); equal to the pdf
  double pdf;  // solid-angle pdf (perfect importance sampling)
};

struct HGPhase {
  double g = 0.0;
  double eval(const Vec3& wo, const Vec3& wi) const {
    return henyey_greenstein(-glm::dot(wo, wi), g);
  }
  double pdf(const Vec3& wo, const Vec3& wi) const { return eval(wo, wi); }
  // Inverts the CDF of cos theta exactly (pbrt 4e section 11.3.1, SampleHenyeyGreenstein):
  // cos theta = (1 + g^2 - ((1 - g^2) / (1 - g + 2 g u0))^2) / (2 g), phi = 2 pi u1.
  PhaseSample sample(const Vec3& wo, const Vec2& u) const;
};

}  // namespace candela
