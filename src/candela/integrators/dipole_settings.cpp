#include "candela/integrators/dipole_settings.h"

namespace candela {

std::vector<SettingSpec> dipole_settings_schema() {
  return {
      number_setting("dipole_spacing", 0, 0, kInfinity,
                     "subsurface dipole: distance between irradiance samples in scene units; 0: "
                     "half the smallest mean free path, within 20 000 to 400 000 samples per "
                     "material"),
      number_setting("dipole_error", 0.05, 0, 10,
                     "subsurface dipole: Jensen & Buhler 2002's error bound, the largest solid "
                     "angle A / d^2 of an octree node taken as one sample (0: every sample)"),
      bool_setting("dipole_single", true,
                   "subsurface dipole: add Jensen et al. 2001's single-scattering term (one "
                   "estimate per hit) to the multiple-scattering dipole"),
      bool_setting("dipole_cache", true,
                   "subsurface dipole: compute the exitance once at each irradiance sample and "
                   "interpolate it where rays meet the surface (false, or dipole_error 0: sum "
                   "the octree at every hit)"),
  };
}

DipoleOptions dipole_options(const Scene& scene, const std::string& integrator) {
  DipoleOptions o;
  o.spacing = setting_number(scene, integrator, "dipole_spacing");
  o.spacing_where = setting_location(scene, integrator, "dipole_spacing");
  o.max_solid_angle = setting_number(scene, integrator, "dipole_error");
  o.single = setting_bool(scene, integrator, "dipole_single");
  o.cache = setting_bool(scene, integrator, "dipole_cache");
  o.seed = scene.render.seed;
  return o;
}

}  // namespace candela
