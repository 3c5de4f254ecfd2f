#include "candela/gl/gl_lights.h"

#include <fmt/format.h>
#include <glm/gtc/type_ptr.hpp>

#include "candela/core/error.h"
#include "candela/gl/gl_api.h"

namespace candela {

std::string describe_local_light(const Scene& scene, const std::vector<LocalLight>& lights,
                                 size_t i) {
  if (lights[i].emitter_shape >= 0)
    return fmt::format("the light standing for the emissive shape {}",
                       scene.shapes[static_cast<size_t>(lights[i].emitter_shape)].pointer);
  // make_local_lights keeps the scene's lights in order, without environment lights.
  size_t k = 0;
  for (size_t j = 0; j < scene.lights.size(); ++j) {
    if (std::holds_alternative<EnvironmentLight>(scene.lights[j])) continue;
    if (k++ == i) return fmt::format("/lights/{}", j);
  }
  return fmt::format("light {}", i);
}

void check_gl_lights(const Scene& scene, const std::vector<LocalLight>& lights, int max_lights) {
  if (static_cast<int>(lights.size()) > max_lights) {
    std::string list;
    for (size_t i = 0; i < lights.size(); ++i)
      list += (i ? ", " : "") + describe_local_light(scene, lights, i);
    throw InputError(fmt::format(
        "{}: {} lights, but this OpenGL has GL_MAX_LIGHTS = {} (each emissive shape counts as "
        "one light, two if two-sided): {}; remove lights or render with -i local",
        scene.path, lights.size(), max_lights, list));
  }
  for (size_t i = 0; i < lights.size(); ++i)
    if (lights[i].kind == LocalLight::Kind::kSpot &&
        (lights[i].exponent < 0.0 || lights[i].exponent > 128.0))
      throw InputError(fmt::format(
          "{}: {}: spot exponent {} is outside OpenGL's range [0, 128] (GL_SPOT_EXPONENT, "
          "OpenGL 2.1 section 2.14.2); use -i local",
          scene.path, describe_local_light(scene, lights, i), lights[i].exponent));
}

void load_gl_lights(const std::vector<LocalLight>& lights, const glm::dmat4& view,
                    const GlLightModel& model) {
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(glm::value_ptr(view));
  const auto rgba = [](const Color& c) {
    return glm::vec4(static_cast<float>(c.r), static_cast<float>(c.g), static_cast<float>(c.b),
                     1.0f);
  };
  GLint max_lights = 8;
  glGetIntegerv(GL_MAX_LIGHTS, &max_lights);
  for (int i = 0; i < max_lights; ++i) {
    const GLenum id = GL_LIGHT0 + static_cast<GLenum>(i);
    if (i >= static_cast<int>(lights.size())) {
      glDisable(id);
      continue;
    }
    const LocalLight& l = lights[static_cast<size_t>(i)];
    glEnable(id);
    glLightfv(id, GL_AMBIENT, glm::value_ptr(rgba(l.ambient)));
    glLightfv(id, GL_DIFFUSE, glm::value_ptr(rgba(l.diffuse)));
    glLightfv(id, GL_SPECULAR, glm::value_ptr(rgba(l.specular)));
    // Directional: position (x, y, z, 0) with (x, y, z) = -direction (DESIGN.md section 2).
    const glm::vec4 position = l.kind == LocalLight::Kind::kDirectional
                                   ? glm::vec4(glm::vec3(-l.direction), 0.0f)
                                   : glm::vec4(glm::vec3(l.position), 1.0f);
    glLightfv(id, GL_POSITION, glm::value_ptr(position));
    glLightf(id, GL_CONSTANT_ATTENUATION, static_cast<float>(l.attenuation.x));
    glLightf(id, GL_LINEAR_ATTENUATION, static_cast<float>(l.attenuation.y));
    glLightf(id, GL_QUADRATIC_ATTENUATION, static_cast<float>(l.attenuation.z));
    const bool spot = l.kind == LocalLight::Kind::kSpot;
    const glm::vec3 direction(l.direction);
    glLightfv(id, GL_SPOT_DIRECTION, glm::value_ptr(direction));
    glLightf(id, GL_SPOT_CUTOFF, spot ? static_cast<float>(l.cutoff_deg) : 180.0f);
    glLightf(id, GL_SPOT_EXPONENT, spot ? static_cast<float>(l.exponent) : 0.0f);
  }
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, glm::value_ptr(rgba(model.ambient)));
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, model.local_viewer ? GL_TRUE : GL_FALSE);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, model.two_sided ? GL_TRUE : GL_FALSE);
}

}  // namespace candela
