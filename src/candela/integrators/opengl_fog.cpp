#include "candela/integrators/opengl_fog.h"

#include <algorithm>
#include <cmath>

#include "candela/core/log.h"

namespace candela {

double fog_factor(const Fog& fog, double z) {
  // OpenGL 2.1 section 3.10, equations 3.16 (linear), 3.17 (exp) and 3.18 (exp2); "the result
  // is clamped to [0, 1]".
  double f = 1.0;
  switch (fog.mode) {
    case Fog::Mode::kLinear:
      f = (fog.end - z) / (fog.end - fog.start);
      break;
    case Fog::Mode::kExp:
      f = std::exp(-fog.density * z);
      break;
    case Fog::Mode::kExp2: {
      const double dz = fog.density * z;
      f = std::exp(-dz * dz);
      break;
    }
  }
  return std::clamp(f, 0.0, 1.0);
}

Color apply_fog(const Fog& fog, const Color& c, double z) {
  const double f = fog_factor(fog, z);
  return f * c + (1.0 - f) * fog.color;
}

double fog_distance(const CameraDesc& camera, const Vec3& p) {
  return glm::length(p - camera.position);
}

void note_fog_ignored(const Scene& scene, std::string_view integrator) {
  if (scene.fog)
    log_info(
        "{}: `fog` is OpenGL's fog (local, whitted and gl with model opengl) and is ignored here; "
        "a physical medium is `medium`/`media`",
        integrator);
}

}  // namespace candela
