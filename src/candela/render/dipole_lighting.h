// The light that leaves translucent surfaces by the dipole (`subsurface` with method `dipole`;
// Jensen, Marschner, Levoy & Hanrahan 2001, rendered as Jensen & Buhler 2002): in `prepare`,
// irradiance samples spread uniformly over the dipole materials' surfaces
// (geometry/surface_points.h), each with the irradiance transmitted into the surface,
//   E_t(x) = int (1 - F_r(cos theta_i)) L_i(x, w_i) cos theta_i dw_i,
// estimated as direct light (light samples with a shadow ray each) plus indirect light
// (cosine-weighted rays whose radiance the integrator computes, less the emission they see
// first, which light sampling counts); then the octree of materials/subsurface_octree.h, and at
// render time, where a ray meets such a surface, the radiance leaving it,
//   L_o(x, w_o) = (1 - F_r(cos theta_o)) / (c pi) M_o(x)   (materials/dipole.h).
// plus, unless DipoleOptions::single is off, one estimate of Jensen et al. 2001's single-
// scattering term (render/dipole_single_scattering.h), which needs the accel and the lights
// given to prepare (they must outlive this object) and an rng.
// The surface itself reflects by Fresnel only (its refracted part is this term). The samples'
// irradiance is that of the scene without the dipole's own light (one pass: light leaving a
// translucent object and coming back to it is missing) and without participating media outside
// it.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "candela/core/rng.h"
#include "candela/geometry/accel.h"
#include "candela/lights/light_sampler.h"
#include "candela/materials/dipole.h"
#include "candela/materials/subsurface_octree.h"
#include "candela/render/dipole_single_scattering.h"
#include "candela/render/exitance_cache.h"
#include "candela/render/surface_interaction.h"
#include "candela/scene/scene.h"

namespace candela {

struct DipoleOptions {
  double spacing = 0.0;    // between irradiance samples; 0: automatic (see dipole_lighting.cpp)
  int light_samples = 16;  // per irradiance sample
  int indirect_rays = 16;  // per irradiance sample; 0: direct light only
  double max_solid_angle = 0.05;  // Jensen & Buhler's Delta omega
  uint64_t seed = 0;
  bool single = true;  // add the single-scattering term (Jensen et al. 2001 section 2.3)
  bool cache = true;   // interpolate M_o from its values at the samples (render/exitance_cache.h)
  std::string spacing_where = "dipole_spacing";  // the setting, for the memory check's message
};

class DipoleLighting {
 public:
  // The radiance arriving along a ray (the integrator's own estimate) without the emission of
  // what the ray meets first (direct light, which the light samples count): indirect light.
  using Radiance = std::function<Color(const Ray& ray, Pcg32& rng)>;

  // Every `subsurface` material with method `dipole` (closed shapes). indirect may be empty.
  void prepare(const Scene& scene, const Accel& accel, const LightSampler& lights,
               const DipoleOptions& options, const Radiance& indirect);
  bool empty() const { return materials_.empty(); }
  bool is_dipole(int material) const;
  size_t samples() const { return samples_; }
  // The light leaving si towards si.wo by the dipole (0 if si's material is not a dipole one):
  // multiple scattering plus one single-scattering estimate (rng) when options.single.
  Color exit_radiance(const SurfaceInteraction& si, Pcg32& rng) const;

 private:
  struct PerMaterial {
    int material = -1;
    Dipole dipole;
    SubsurfaceOctree octree;
    DipoleSingleScattering single;
    ExitanceCache cache;  // empty without options.cache
  };
  std::vector<PerMaterial> materials_;
  const Accel* accel_ = nullptr;
  const LightSampler* lights_ = nullptr;
  bool single_ = true;
  double max_solid_angle_ = 0.05;
  size_t samples_ = 0;
};

}  // namespace candela
