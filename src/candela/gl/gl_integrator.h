// `gl`: the scene rendered by real OpenGL in a headless context (EGL surfaceless, Mesa): the
// fixed-function pipeline with GL_LIGHTING, one GL light per scene light, glMaterial from each
// material's OpenGL coefficients (the seed chapter's sections 6.1 and 6.3.4, OpenGL 2.1 section
// 2.14.1), or with `per_pixel` the same equation per fragment in GLSL; or a radiosity solution's
// patches drawn flat or smooth (`radiosity`). Pixels no surface covers show the environment, as
// in `local`.
//
// Settings (render.gl): per_pixel, tessellation, local_viewer, two_sided, radiosity.
// docs/INTEGRATORS.md documents them.
#pragma once

#include <memory>

#include "candela/gl/gl_renderer.h"
#include "candela/integrators/integrator.h"
#include "candela/integrators/radiosity.h"

namespace candela {

class GlIntegrator : public Integrator {
 public:
  GlIntegrator();
  ~GlIntegrator() override;
  void prepare(const Scene& scene) override;
  void render(Film& film, RenderControl& control) override;
  // OpenGL lighting writes clamped display colours; the radiosity display writes radiance.
  bool display_referred() const override { return settings_.radiosity == "off"; }

 private:
  const Scene* scene_ = nullptr;
  GlSettings settings_;
  std::unique_ptr<RadiosityIntegrator> radiosity_;
};

}  // namespace candela
