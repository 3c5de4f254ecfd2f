// A radiosity solution drawn by OpenGL, as the seed chapter's section 6.5.3 suggests ("render
// the scene using any renderer with flat shading"): every patch (leaf element) of the
// `radiosity` integrator's mesh becomes one or two triangles carrying its radiance
// L_e + (B - E) / pi (DESIGN.md section 3). Flat: one value per patch. Smooth: the vertex values
// of RadiosityDisplay (area-weighted means of the patches around each vertex, Gouraud shading of
// the solution, Cohen & Wallace 1993 section 9.2), interpolated in a fragment shader exactly as
// RadiosityDisplay::reflected_smooth does (barycentric in triangles, bilinear in
// parallelograms), so that the GL image and the CPU display agree per pixel.
#pragma once

#include <memory>

#include "candela/gl/gl_camera.h"
#include "candela/gl/gl_program.h"
#include "candela/integrators/radiosity.h"

namespace candela {

class GlRadiosityGeometry {
 public:
  // Needs a current context; `radiosity` must be prepared and outlive this.
  GlRadiosityGeometry(const RadiosityIntegrator& radiosity, bool smooth);
  ~GlRadiosityGeometry();
  GlRadiosityGeometry(const GlRadiosityGeometry&) = delete;
  GlRadiosityGeometry& operator=(const GlRadiosityGeometry&) = delete;
  // Draws linear radiance (unclamped: use a float framebuffer), no lighting, back faces culled.
  void draw(const GlView& view) const;

 private:
  unsigned list_ = 0;
  std::unique_ptr<GlProgram> program_;
};

}  // namespace candela
