// `local`: OpenGL fixed-function lighting evaluated per pixel at the first hit (DESIGN.md
// section 3; the seed chapter sections 6.1 and 6.3). Light paths L D E and L S E (local
// highlight only).
//
// Settings (render.local): model opengl|brdf, local_viewer, two_sided, shadows, clamp.
// docs/INTEGRATORS.md documents them. With model opengl the scene's `fog` (OpenGL 2.1 section
// 3.10; integrators/opengl_fog.h) is applied to each camera sample's clamped colour at the
// distance from the eye to its hit; misses keep the background. Physical media are ignored.
#pragma once

#include <memory>
#include <vector>

#include "candela/camera/camera.h"
#include "candela/geometry/accel.h"
#include "candela/integrators/integrator.h"
#include "candela/integrators/local_shading.h"

namespace candela {

// The keys of `local`'s settings; `whitted` has the same ones plus its own.
std::vector<SettingSpec> local_settings_schema();

class LocalIntegrator : public Integrator {
 public:
  void prepare(const Scene& scene) override;
  void render(Film& film, RenderControl& control) override;
  bool display_referred() const override {
    return shader_->settings().model == LocalSettings::Model::kOpenGL;
  }

  // Radiance (brdf model) or OpenGL colour (opengl model, clamped if `clamp`) seen along a
  // camera ray. Public so that tests and benchmarks can evaluate single rays.
  Color shade(const Ray& ray, const std::optional<Hit>& hit, uint64_t* rays_traced) const;

 private:
  // The same before the clamp, which the pixel driver applies.
  Color unclamped(const Ray& ray, const std::optional<Hit>& hit, uint64_t* rays_traced) const;
  std::unique_ptr<Accel> accel_;
  std::unique_ptr<Camera> camera_;
  std::unique_ptr<LocalShader> shader_;
  uint64_t seed_ = 0;
  std::optional<Fog> fog_;  // the scene's fog with model opengl, else none
  CameraDesc camera_desc_;  // the eye the fog distance is measured from
};

}  // namespace candela
