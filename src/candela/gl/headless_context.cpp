#include "candela/gl/headless_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <fmt/format.h>

#include <cstring>

#include "candela/core/error.h"
#include "candela/gl/gl_api.h"

namespace candela {

struct HeadlessGlContext::Egl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
};

namespace {

[[noreturn]] void egl_failed(const char* step) {
  throw InputError(fmt::format(
      "gl: no OpenGL context: {} failed (EGL error 0x{:04x}); the gl integrator needs Mesa's "
      "EGL with the surfaceless platform (packages libegl-mesa0 and libgl1-mesa-dri, see "
      "scripts/setup.sh)",
      step, eglGetError()));
}

bool has_extension(const char* list, const char* name) {
  if (!list) return false;
  const size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n)
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

}  // namespace

HeadlessGlContext::HeadlessGlContext(int width, int height, Format format)
    : egl_(std::make_unique<Egl>()), width_(width), height_(height) {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!has_extension(client, "EGL_MESA_platform_surfaceless"))
    throw InputError(
        "gl: no OpenGL context: EGL has no EGL_MESA_platform_surfaceless (install Mesa's EGL: "
        "libegl-mesa0, libgl1-mesa-dri)");
  const auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!get_platform_display) egl_failed("eglGetProcAddress(eglGetPlatformDisplayEXT)");
  egl_->display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (egl_->display == EGL_NO_DISPLAY) egl_failed("eglGetPlatformDisplayEXT(SURFACELESS_MESA)");
  EGLint major = 0, minor = 0;
  if (!eglInitialize(egl_->display, &major, &minor)) egl_failed("eglInitialize");
  if (!eglBindAPI(EGL_OPENGL_API)) egl_failed("eglBindAPI(EGL_OPENGL_API)");
  // The surfaceless configs are pbuffer-only and list 10-10-10-2 first: render into our own
  // RGBA8 / RGBA32F FBO instead, with no surface at all (EGL_KHR_no_config_context).
  const EGLint config_attribs[] = {EGL_SURFACE_TYPE,
                                   EGL_PBUFFER_BIT,
                                   EGL_RENDERABLE_TYPE,
                                   EGL_OPENGL_BIT,
                                   EGL_RED_SIZE,
                                   8,
                                   EGL_ALPHA_SIZE,
                                   8,
                                   EGL_NONE};
  EGLConfig config = nullptr;
  EGLint configs = 0;
  if (!eglChooseConfig(egl_->display, config_attribs, &config, 1, &configs) || configs < 1)
    egl_failed("eglChooseConfig(OpenGL, pbuffer)");
  // 2.1 gives the newest compatibility profile (Mesa: 4.5 compatibility).
  const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 2, EGL_CONTEXT_MINOR_VERSION, 1,
                                    EGL_NONE};
  egl_->context = eglCreateContext(egl_->display, config, EGL_NO_CONTEXT, context_attribs);
  if (egl_->context == EGL_NO_CONTEXT) egl_failed("eglCreateContext(OpenGL 2.1)");
  if (!eglMakeCurrent(egl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, egl_->context))
    egl_failed("eglMakeCurrent(EGL_NO_SURFACE)");

  GLint profile = 0;
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  if (profile & GL_CONTEXT_CORE_PROFILE_BIT)
    throw InputError(
        fmt::format("gl: the context is a core profile ({}); fixed-function "
                    "lighting needs a compatibility profile",
                    current_gl_description()));
  glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glGenRenderbuffers(1, &color_);
  glBindRenderbuffer(GL_RENDERBUFFER, color_);
  glRenderbufferStorage(GL_RENDERBUFFER, format == Format::kRgba8 ? GL_RGBA8 : GL_RGBA32F, width,
                        height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
  glGenRenderbuffers(1, &depth_);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth_);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw InputError(fmt::format("gl: a {}x{} framebuffer object is incomplete (status 0x{:04x})",
                                 width, height, status));
  glViewport(0, 0, width, height);
  check_gl_error("creating the framebuffer");
}

HeadlessGlContext::~HeadlessGlContext() {
  if (fbo_) {
    glDeleteFramebuffers(1, &fbo_);
    glDeleteRenderbuffers(1, &color_);
    glDeleteRenderbuffers(1, &depth_);
  }
  if (egl_->display != EGL_NO_DISPLAY) {
    eglMakeCurrent(egl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (egl_->context != EGL_NO_CONTEXT) eglDestroyContext(egl_->display, egl_->context);
    eglTerminate(egl_->display);
  }
}

std::vector<float> HeadlessGlContext::read_rgba() const {
  std::vector<float> bottom_up(static_cast<size_t>(4) * width_ * height_);
  glFinish();
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, bottom_up.data());
  check_gl_error("glReadPixels");
  // GL rows run bottom-up; a film's row 0 is the top.
  std::vector<float> rows(bottom_up.size());
  const size_t row = static_cast<size_t>(4) * width_;
  for (int y = 0; y < height_; ++y)
    std::memcpy(&rows[row * y], &bottom_up[row * (height_ - 1 - y)], row * sizeof(float));
  return rows;
}

std::string current_gl_description() {
  const auto str = [](GLenum name) {
    const auto* s = reinterpret_cast<const char*>(glGetString(name));
    return s ? std::string(s) : std::string("?");
  };
  return fmt::format("OpenGL {}, {}", str(GL_VERSION), str(GL_RENDERER));
}

void check_gl_error(const char* what) {
  const GLenum e = glGetError();
  if (e != GL_NO_ERROR)
    throw InputError(fmt::format("gl: OpenGL error 0x{:04x} while {}", e, what));
}

}  // namespace candela
