// The OpenGL 2.1 lighting equation (OpenGL 2.1 specification section 2.14.1) and its physical
// counterpart, evaluated at one surface point for the lights of local_lights.h. Shared by the
// `local` and `whitted` integrators.
#pragma once

#include <span>

#include "candela/lights/local_lights.h"
#include "candela/materials/opengl_coefficients.h"

namespace candela {

// One light's term of the OpenGL equation at p with unit normal n and unit viewer direction v
// (VP_e for a local viewer, (0,0,1) in eye space for the infinite viewer):
//   att spot [a_cm a_cl + (n.l)+ d_cm d_cl + f (n.h)+^s_rm s_cm s_cl],  h = normalize(l + v),
// f = 1 if n.l > 0 else 0. With `lit` false (a shadow ray was blocked) only the ambient part
// remains.
Color opengl_light_term(const OpenGLCoefficients& k, const LocalLight& light,
                        const LightGeometry& g, const Vec3& n, const Vec3& v, bool lit);

// The same term by part, for light path expressions (docs/LPE.md, "whitted"): the ambient,
// diffuse and specular products before the factor att spot. opengl_light_term is
// scale (ambient + diffuse + specular), summed in that order.
struct OpenGLLightParts {
  Color ambient{0.0}, diffuse{0.0}, specular{0.0};
  double scale = 0.0;  // att spot
};
OpenGLLightParts opengl_light_parts(const OpenGLCoefficients& k, const LocalLight& light,
                                    const LightGeometry& g, const Vec3& n, const Vec3& v, bool lit);

// The whole equation without the light terms: e_cm + a_cm a_cs.
inline Color opengl_base_term(const OpenGLCoefficients& k, const Color& global_ambient) {
  return k.emission + k.ambient * global_ambient;
}

}  // namespace candela
