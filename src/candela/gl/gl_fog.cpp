#include "candela/gl/gl_fog.h"

#include <string_view>

#include "candela/core/log.h"
#include "candela/gl/gl_api.h"

namespace candela {

namespace {

// The compatibility profile's space-separated GL_EXTENSIONS string (OpenGL 2.1 section 6.1.11).
bool has_extension(const char* name) {
  const auto* list = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
  if (!list) return false;
  const std::string_view all(list), word(name);
  for (size_t at = all.find(word); at != std::string_view::npos; at = all.find(word, at + 1)) {
    const size_t end = at + word.size();
    if ((at == 0 || all[at - 1] == ' ') && (end == all.size() || all[end] == ' ')) return true;
  }
  return false;
}

}  // namespace

void load_gl_fog(const std::optional<Fog>& fog) {
  if (!fog) {
    glDisable(GL_FOG);
    return;
  }
  const GLint mode = fog->mode == Fog::Mode::kLinear ? GL_LINEAR
                     : fog->mode == Fog::Mode::kExp  ? GL_EXP
                                                     : GL_EXP2;
  const GLfloat color[4] = {static_cast<GLfloat>(fog->color.r), static_cast<GLfloat>(fog->color.g),
                            static_cast<GLfloat>(fog->color.b), 1.0f};
  glFogi(GL_FOG_MODE, mode);
  glFogfv(GL_FOG_COLOR, color);
  glFogf(GL_FOG_DENSITY, static_cast<GLfloat>(fog->density));
  glFogf(GL_FOG_START, static_cast<GLfloat>(fog->start));
  glFogf(GL_FOG_END, static_cast<GLfloat>(fog->end));
  // The factor per fragment rather than per vertex (section 5.6, GL_FOG_HINT).
  glHint(GL_FOG_HINT, GL_NICEST);
  // GL_FOG_COORDINATE_SOURCE stays GL_FRAGMENT_DEPTH: the distance from the eye, which
  // GL_NV_fog_distance makes exact (radial) instead of the |z_e| approximation that section 3.10
  // allows and Mesa uses by default.
  static const bool radial = has_extension("GL_NV_fog_distance");
  if (radial) {
    glFogi(GL_FOG_DISTANCE_MODE_NV, GL_EYE_RADIAL_NV);
  } else {
    static bool warned = false;
    if (!warned)
      log_warning(
          "gl: GL_NV_fog_distance is missing, so fixed-function fog uses |z_eye| (OpenGL 2.1 "
          "section 3.10's approximation) where local uses the eye distance; --gl-per-pixel "
          "computes the eye distance");
    warned = true;
  }
  glEnable(GL_FOG);
}

void unload_gl_fog(const std::optional<Fog>& fog) {
  if (fog) glDisable(GL_FOG);
}

std::string fog_glsl(const std::optional<Fog>& fog) {
  if (!fog) return "vec3 fogged(vec3 c) { return c; }\n";
  // OpenGL 2.1 section 3.10, equations 3.16-3.18, clamped to [0, 1], then
  // C = f C_r + (1 - f) C_f. z is the eye distance, as `local` measures it.
  const char* factor =
      fog->mode == Fog::Mode::kLinear ? "(gl_Fog.end - z) / (gl_Fog.end - gl_Fog.start)"
      : fog->mode == Fog::Mode::kExp  ? "exp(-gl_Fog.density * z)"
                                      : "exp(-(gl_Fog.density * z) * (gl_Fog.density * z))";
  return std::string("vec3 fogged(vec3 c) {\n  float z = length(v_position);\n  float f = clamp(") +
         factor + ", 0.0, 1.0);\n  return mix(gl_Fog.color.rgb, c, f);\n}\n";
}

}  // namespace candela
