// OpenGL 2.1 fog factors (spec section 3.10), written out for the tests independently of
// src/candela/integrators/opengl_fog.cpp: linear (end - z)/(end - start), exp exp(-density z),
// exp2 exp(-(density z)^2), clamped to [0, 1].
#pragma once

#include <algorithm>
#include <cmath>
#include <string>

namespace candela::test {

inline double closed_form_fog_factor(const std::string& mode, double density, double start,
                                     double end, double z) {
  const double f = mode == "linear" ? (end - z) / (end - start)
                   : mode == "exp"  ? std::exp(-density * z)
                                    : std::exp(-std::pow(density * z, 2.0));
  return std::clamp(f, 0.0, 1.0);
}

}  // namespace candela::test
