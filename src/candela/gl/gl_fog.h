// OpenGL 2.1 fog (specification section 3.10) in the `gl` backend: the fixed-function state
// (glFog*, glEnable(GL_FOG)) and the same formula in the per-fragment shader, both with the fog
// distance candela's ray tracers use (integrators/opengl_fog.h): the Euclidean eye distance.
#pragma once

#include <optional>
#include <string>

#include "candela/scene/scene.h"

namespace candela {

// Sets GL_FOG_MODE, GL_FOG_COLOR, GL_FOG_DENSITY, GL_FOG_START, GL_FOG_END and enables GL_FOG
// (disables it for no fog). The fog coordinate is the radial eye distance through
// GL_NV_fog_distance (GL_EYE_RADIAL_NV); without that extension GL_FRAGMENT_DEPTH's |z_e| is
// all fixed-function OpenGL offers, and a warning says so once. The per-fragment program reads
// the same state from gl_Fog.
void load_gl_fog(const std::optional<Fog>& fog);
void unload_gl_fog(const std::optional<Fog>& fog);

// GLSL 1.20: `vec3 fogged(vec3 c)` for the per-fragment program, with `v_position` (eye space) in
// scope; it returns c unchanged when `fog` is empty.
std::string fog_glsl(const std::optional<Fog>& fog);

}  // namespace candela
