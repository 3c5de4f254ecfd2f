// OpenGL 2.1 fog (specification section 3.10, GL_FOG) as `local`, `whitted` (model opengl) and
// `gl` apply it: the same factor, the same blend and the same distance in all three.
//
//   f = (end - z) / (end - start)   GL_LINEAR
//   f = exp(-density z)             GL_EXP
//   f = exp(-(density z)^2)         GL_EXP2
// clamped to [0, 1], and C = f C_r + (1 - f) C_f (section 3.10, equation 3.18 and the blend
// after it), C_r the fragment's colour after lighting (and texturing), C_f the fog colour.
//
// z: section 3.10 defines it as the eye-coordinate distance from the eye to the fragment centre
// and lets an implementation approximate it by |z_e|. candela uses the exact Euclidean distance
// |p_eye| = |p - camera position| (the modelview is rigid), in every camera type: `gl` asks for
// it with GL_NV_fog_distance's GL_EYE_RADIAL_NV (fixed function) and computes length(v_position)
// in the per-fragment shader (gl/per_fragment_shader.cpp).
#pragma once

#include <string_view>

#include "candela/core/spectrum.h"
#include "candela/scene/scene.h"

namespace candela {

// The fog factor f(z) in [0, 1]: 1 leaves the colour as it is, 0 is all fog colour.
double fog_factor(const Fog& fog, double z);

// f C_r + (1 - f) C_f with f = fog_factor(fog, z).
Color apply_fog(const Fog& fog, const Color& c, double z);

// The distance fog uses for a point seen by the camera: |p - eye| (see above).
double fog_distance(const CameraDesc& camera, const Vec3& p);

// For the integrators that do not compute OpenGL fog (`path`, `photon`, `sppm`, `radiosity`, and
// `local`/`whitted` with model brdf): one info line saying that the scene's `fog` is ignored and
// why; nothing when the scene has no fog.
void note_fog_ignored(const Scene& scene, std::string_view integrator);

}  // namespace candela
