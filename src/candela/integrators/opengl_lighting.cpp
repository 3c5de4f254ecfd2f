#include "candela/integrators/opengl_lighting.h"

#include <cmath>

namespace candela {

OpenGLLightParts opengl_light_parts(const OpenGLCoefficients& k, const LocalLight& light,
                                    const LightGeometry& g, const Vec3& n, const Vec3& v,
                                    bool lit) {
  OpenGLLightParts p;
  p.scale = g.attenuation * g.spot;
  if (p.scale == 0.0) return p;
  p.ambient = k.ambient * light.ambient;
  if (!lit) return p;
  const double n_dot_l = glm::dot(n, g.to_light);
  if (n_dot_l <= 0.0) return p;
  p.diffuse = n_dot_l * k.diffuse * light.diffuse;
  if (is_black(k.specular) || is_black(light.specular)) return p;
  const Vec3 half = g.to_light + v;
  const double len = glm::length(half);
  // 0^0 = 1 (spec section 2.14.1): shininess 0 gives the full specular colour. l + v = 0
  // (viewer exactly opposite the light) has no half vector and no highlight.
  if (len > 0.0)
    p.specular = pow_exponent(std::max(glm::dot(n, half / len), 0.0), k.shininess) * k.specular *
                 light.specular;
  return p;
}

Color opengl_light_term(const OpenGLCoefficients& k, const LocalLight& light,
                        const LightGeometry& g, const Vec3& n, const Vec3& v, bool lit) {
  const OpenGLLightParts p = opengl_light_parts(k, light, g, n, v, lit);
  if (p.scale == 0.0) return Color(0.0);
  return p.scale * (p.ambient + p.diffuse + p.specular);
}

}  // namespace candela
