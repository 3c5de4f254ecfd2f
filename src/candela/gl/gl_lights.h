// Scene lights as OpenGL lights: one GL light per local light (lights/local_lights.h: the
// scene's point, spot and directional lights and the spot lights that stand for emissive
// shapes), exactly as the seed chapter's Example 6.1 sets them (glLightfv GL_POSITION, GL_AMBIENT,
// GL_DIFFUSE, GL_SPECULAR, attenuation, GL_SPOT_*), and the light model (GL_LIGHT_MODEL_AMBIENT,
// LOCAL_VIEWER, TWO_SIDE).
#pragma once

#include <glm/mat4x4.hpp>

#include <string>
#include <vector>

#include "candela/lights/local_lights.h"
#include "candela/scene/scene.h"

namespace candela {

struct GlLightModel {
  Color ambient{0.2};  // GL_LIGHT_MODEL_AMBIENT (the scene's `ambient`)
  bool local_viewer = true;
  bool two_sided = true;
};

// Where local light i comes from, for messages: "/lights/2" or "the light standing for the
// emissive shape /shapes/5".
std::string describe_local_light(const Scene& scene, const std::vector<LocalLight>& lights,
                                 size_t i);

// Throws InputError if OpenGL cannot represent the lights: more than `max_lights` (GL_MAX_LIGHTS)
// or a spot exponent outside [0, 128] (OpenGL 2.1 section 2.14.2, table 2.11).
void check_gl_lights(const Scene& scene, const std::vector<LocalLight>& lights, int max_lights);

// Sets GL_LIGHT0.. from `lights` (positions and spot directions given in world space and
// transformed by `view`, as GL transforms them by the modelview in force), enables them, disables
// the rest up to GL_MAX_LIGHTS, and sets the light model. Leaves GL_MODELVIEW = view.
void load_gl_lights(const std::vector<LocalLight>& lights, const glm::dmat4& view,
                    const GlLightModel& model);

}  // namespace candela
