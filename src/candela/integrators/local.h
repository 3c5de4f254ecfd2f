// `local`: OpenGL fixed-function lighting evaluated per pixel at the first hit (DESIGN.md
// section 3; the seed chapter sections 6.1 and 6.3). Light paths L D E and L S E (local
// highlight only).
//
// Settings (render.local): model opengl|brdf, local_viewer, two_sided, shadows, clamp.
// docs/INTEGRATORS.md documents them.
#pragma once

#include <memory>
#include <vector>

#include "candela/camera/camera.h"
#include "candela/geometry/accel.h"
#include "candela/integrators/integrator.h"
#include "candela/lights/environment.h"
#include "candela/lights/local_lights.h"

namespace candela {

struct LocalSettings {
  enum class Model { kOpenGL, kBrdf };
  Model model = Model::kOpenGL;
  bool local_viewer = true;
  bool two_sided = true;
  bool shadows = false;
  bool clamp = true;
};

std::vector<SettingSpec> local_settings_schema();
LocalSettings read_local_settings(const Scene& scene);

class LocalIntegrator : public Integrator {
 public:
  void prepare(const Scene& scene) override;
  void render(Film& film, RenderControl& control) override;
  bool display_referred() const override {
    return settings_.model == LocalSettings::Model::kOpenGL;
  }

  // Radiance (brdf model) or OpenGL colour (opengl model) seen along a camera ray. Public so
  // that tests can evaluate single rays.
  Color shade(const Ray& ray, const std::optional<Hit>& hit, uint64_t* rays_traced) const;

 private:
  const Scene* scene_ = nullptr;
  LocalSettings settings_;
  std::unique_ptr<Accel> accel_;
  std::unique_ptr<Camera> camera_;
  std::vector<LocalLight> lights_;
  Environment environment_;
};

}  // namespace candela
