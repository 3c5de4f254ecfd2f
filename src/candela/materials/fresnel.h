// Fresnel reflectance (pbrt 4e section 9.3; Born & Wolf) and Schlick's approximation
// (Schlick 1994; the seed chapter's F = F0 + (1 - F0)(1 - cos theta)^5).
#pragma once

#include "candela/core/math.h"
#include "candela/core/spectrum.h"

namespace candela {

// Unpolarised reflectance of a smooth dielectric boundary. cos_theta_i is measured against the
// normal on the incident side's convention of pbrt-v4 FrDielectric: positive = arriving from the
// outside (eta = n_inside / n_outside), negative = from the inside (eta is inverted). 1 under
// total internal reflection.
double fresnel_dielectric(double cos_theta_i, double eta);

// Schlick's approximation with F0 = ((eta - 1)/(eta + 1))^2; from the dense side the cosine of
// the transmitted angle is used, and 1 under TIR (FORMULAS.md section 2).
double fresnel_schlick(double cos_theta_i, double eta);

// Refraction by Snell's law (pbrt 4e section 9.3, Refract): wi points away from the surface on
// the side of n, eta = n_t / n_i (the medium wt enters over the one wi is in). Returns false
// under total internal reflection; else *wt is the unit transmitted direction,
// wt = -wi/eta + (cos_i/eta - cos_t) n, which satisfies n_i sin_i = n_t sin_t and lies in the
// plane of wi and n.
bool refract(const Vec3& wi, const Vec3& n, double eta, Vec3* wt);

// Reflectance of a conductor with complex relative index eta + i k, per RGB channel
// (pbrt-v4 FrComplex). cos_theta_i in [0, 1].
Color fresnel_conductor(double cos_theta_i, const Color& eta, const Color& k);

}  // namespace candela
