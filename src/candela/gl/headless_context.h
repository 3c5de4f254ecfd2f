// A headless OpenGL context for offline renders: EGL on Mesa's surfaceless platform
// (eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA), which needs no X server or display),
// a compatibility-profile context (fixed-function lighting needs it; ../shared/notes/opengl.md:
// never ask for 3.1, it gives a core profile) and a framebuffer object of the image's size.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace candela {

class HeadlessGlContext {
 public:
  enum class Format { kRgba8, kRgba32f };
  // Creates the context, makes it current on this thread and binds a width x height FBO with a
  // 24-bit depth buffer. Throws InputError saying which EGL/GL step failed if no context can be
  // made.
  HeadlessGlContext(int width, int height, Format format);
  ~HeadlessGlContext();
  HeadlessGlContext(const HeadlessGlContext&) = delete;
  HeadlessGlContext& operator=(const HeadlessGlContext&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  // The FBO as RGBA floats in [0,1] (8-bit: byte / 255), rows top to bottom (row 0 = the top of
  // the image, as candela's films), 4 floats per pixel.
  std::vector<float> read_rgba() const;

 private:
  struct Egl;
  std::unique_ptr<Egl> egl_;
  int width_, height_;
  unsigned fbo_ = 0, color_ = 0, depth_ = 0;
};

// The GL_VERSION / GL_RENDERER strings of the current context, for logs.
std::string current_gl_description();

// Throws InputError naming `what` and the GL error code if glGetError reports one.
void check_gl_error(const char* what);

}  // namespace candela
