#include "candela/gl/gl_program.h"

#include <fmt/format.h>

#include <vector>

#include "candela/core/error.h"
#include "candela/gl/gl_api.h"

namespace candela {

namespace {

GLuint compile(GLenum type, const std::string& source) {
  const GLuint shader = glCreateShader(type);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<size_t>(std::max(length, 1)));
    glGetShaderInfoLog(shader, length, nullptr, log.data());
    glDeleteShader(shader);
    throw InputError(fmt::format("gl: the {} shader does not compile: {}",
                                 type == GL_VERTEX_SHADER ? "vertex" : "fragment", log.data()));
  }
  return shader;
}

}  // namespace

GlProgram::GlProgram(const std::string& vertex_source, const std::string& fragment_source) {
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex_source);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment_source);
  program_ = glCreateProgram();
  glAttachShader(program_, vs);
  glAttachShader(program_, fs);
  const std::pair<GlAttribute, const char*> names[] = {{kAttrAmbient, "a_ambient"},
                                                       {kAttrDiffuse, "a_diffuse"},
                                                       {kAttrSpecular, "a_specular"},
                                                       {kAttrEmissionFront, "a_emission_front"},
                                                       {kAttrEmissionBack, "a_emission_back"},
                                                       {kAttrSkipLights, "a_skip_lights"},
                                                       {kAttrCorner0, "a_corner0"},
                                                       {kAttrCorner1, "a_corner1"},
                                                       {kAttrCorner2, "a_corner2"},
                                                       {kAttrCorner3, "a_corner3"},
                                                       {kAttrPatchUv, "a_patch_uv"}};
  for (const auto& [location, name] : names) glBindAttribLocation(program_, location, name);
  glLinkProgram(program_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    glGetProgramiv(program_, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<size_t>(std::max(length, 1)));
    glGetProgramInfoLog(program_, length, nullptr, log.data());
    glDeleteProgram(program_);
    throw InputError(fmt::format("gl: the GLSL program does not link: {}", log.data()));
  }
}

GlProgram::~GlProgram() {
  if (program_) glDeleteProgram(program_);
}

void GlProgram::set_int(const char* name, int value) const {
  glUniform1i(glGetUniformLocation(program_, name), value);
}

}  // namespace candela
