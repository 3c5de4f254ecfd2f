// Light that does not come from patches: point, spot and directional lights (DESIGN.md section
// 2) and the environment shoot their direct illumination onto the patches before the solve
// (their irradiance times rho joins the patches' emission), and emissive surfaces are sampled
// directly by the final gather.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "candela/geometry/accel.h"
#include "candela/lights/environment.h"
#include "candela/lights/local_lights.h"
#include "candela/radiosity/patch_mesh.h"

namespace candela {

// The scene's point, spot, directional and environment lights as seen from a surface point.
class DirectLights {
 public:
  explicit DirectLights(const Scene& scene);
  bool empty() const { return lights_.empty() && environment_.empty(); }
  bool has_environment() const { return !environment_.empty(); }

  // Irradiance (W/m^2) at x on the side of unit normal n from the point, spot and directional
  // lights, one shadow ray each through `accel`: E = I f(d) spot cos(theta) with
  // f(d) = 1/(a + b d + c d^2) and spot = (cos alpha)^exponent inside the cutoff (light_geometry,
  // hence lights/attenuation.h, as `local` and the Monte Carlo lights; OpenGL 2.1 section
  // 2.14.1), E = E_dir cos(theta) for directional lights.
  Color irradiance(const Accel& accel, const Vec3& x, const Vec3& n, uint64_t* rays) const;
  // Environment radiance seen along unit direction d.
  Color environment(const Vec3& d) const { return environment_.radiance(d); }

 private:
  std::vector<LocalLight> lights_;  // the scene's point, spot and directional lights
  Environment environment_;
};

// Per leaf: the area average of the direct irradiance above, by `samples` stratified points
// (correlated multi-jitter), plus the environment's, pi times the mean radiance of `samples`
// (at least 16) cosine-distributed rays that escape.
std::vector<Color> leaf_direct_irradiance(const PatchMesh& mesh, const Accel& accel,
                                          const DirectLights& lights, int samples, uint64_t seed,
                                          uint64_t* rays);

// The emissive surfaces, for next-event estimation in the final gather: one picked in proportion
// to its power pi L_e A (luminance), then a point uniformly by area.
class EmitterSampler {
 public:
  explicit EmitterSampler(const PatchMesh& mesh);
  bool empty() const { return surfaces_.empty(); }
  struct Sample {
    Vec3 p, n;
    Color radiance;   // L_e = E / pi
    double pdf_area;  // picking probability / area
  };
  std::optional<Sample> sample(double u_pick, const Vec2& u) const;

 private:
  const PatchMesh& mesh_;
  std::vector<int> surfaces_;
  std::vector<double> cdf_;
};

// Irradiance at p (unit normal n) from the point, spot and directional lights (exactly, one shadow
// ray each) plus one next-event sample of the emitters (picked by power, then uniformly by area,
// from u_pick and u_point): E = L_e cos_x cos_y / (d^2 pdf_area) (Shirley, Wang & Zimmerman 1996).
Color direct_irradiance_at(const Accel& accel, const DirectLights& lights,
                           const EmitterSampler& emitters, const Vec3& p, const Vec3& n,
                           double u_pick, const Vec2& u_point, uint64_t* rays);

}  // namespace candela
