// Every light of a scene as the Monte Carlo integrators sample it (pbrt 4e chapter 12):
// emissive shapes as area lights (triangles by area, spheres by the solid angle of their
// visible cap), point and spot lights with DESIGN.md's attenuation f(d) = 1/(a + b d + c d^2),
// directional lights, and the environment (constant, or equirectangular images importance
// sampled by a 2-D distribution of luminance x sin(theta)). One light is picked per sample in
// proportion to its power (luminance of its emitted flux), PowerLightSampler in pbrt-v4.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "candela/core/distribution.h"
#include "candela/geometry/accel.h"
#include "candela/geometry/ray.h"
#include "candela/lights/emitters.h"
#include "candela/lights/environment.h"
#include "candela/scene/scene.h"

namespace candela {

struct LightSample {
  Color li{0.0};          // radiance arriving at p along -wi (area, environment); for delta lights
                          // the intensity x f(d) (point, spot) or the irradiance (directional), so
                          // that the estimate is always f li |cos theta| / pdf
  Vec3 wi{0.0};           // unit, from p towards the light
  Vec3 p_light{0.0};      // the sampled point on the light (point/spot/area lights)
  Vec3 n_light{0.0};      // unit normal at p_light on the side facing p (area lights)
  bool infinite = false;  // directional or environment: the shadow ray is unbounded
  bool delta = false;     // point, spot, directional: not reachable by BSDF sampling
  double pdf = 0.0;       // solid-angle pdf at p, times the probability of picking this light;
                          // for delta lights the picking probability alone
  int light = -1;         // index of the light in the sampler
};

// A ray leaving a light, for photon tracing (pbrt 4e section 12.1-12.5, Light::SampleLe): the
// flux it carries is L_e |cos theta| / (pdf_position pdf_direction pick), so that its mean over
// samples is the lights' total emitted flux (W), sum over lights of the Phi of power().
struct EmissionSample {
  Ray ray;
  Color flux{0.0};
  // Point and spot lights: the photon's flux at its first hit, at distance d, is to be multiplied
  // by f(d) d^2 = d^2 / (a + b d + c d^2) (DESIGN.md's attenuation, `attenuation` = (a, b, c)):
  // the photons' own density already falls as 1/d^2, so the product gives the irradiance
  // I f(d) cos theta that `local` and `path` use. 1 for the default (0, 0, 1).
  bool attenuated = false;
  Vec3 attenuation{0.0, 0.0, 1.0};
  int light = -1;
};

// f(d) d^2 for an emission sample's attenuation (see EmissionSample).
double photon_attenuation(const EmissionSample& s, double distance);

class LightSampler {
 public:
  // `scene_bounds` sizes the directional and environment lights' power (pi r^2 of the bounding
  // sphere, pbrt 4e section 12.4-12.5). Environment images are loaded here (InputError if
  // unreadable).
  LightSampler(const Scene& scene, const Bounds3& scene_bounds);

  bool empty() const;
  int light_count() const;

  // A light picked by power with u_pick, and a point or direction on it with u, as seen from
  // reference point p. nullopt if the light sends nothing towards p (behind a one-sided area
  // light, outside a spot cone, zero pdf). `side` is, for a p on a surface, the unit normal
  // pointing to the side p is seen from (where the shadow rays leave), else 0: it decides
  // whether a p on an emissive sphere's own surface is inside or outside it (pbrt 4e section
  // 6.2.4 offsets the reference point likewise); every quantity is still computed from p.
  std::optional<LightSample> sample(const Vec3& p, double u_pick, const Vec2& u,
                                    const Vec3& side = Vec3(0.0)) const;

  // The pdf sample(p, ...) has of producing the direction from p to point p_light with front
  // normal n_light on emissive shape `shape` (picking probability included): for MIS weights
  // of BSDF-sampled rays that hit an emitter. 0 if the shape emits nothing.
  double pdf_shape(const Vec3& p, int shape, const Vec3& p_light, const Vec3& n_light,
                   const Vec3& side = Vec3(0.0)) const;
  // A photon: a light picked by power with u_pick, a point on it with u_position and a direction
  // with u_direction (light_emission.cpp gives each kind's densities). Directional lights and the
  // environment send their rays from a disk of the scene's bounding-sphere radius, outside the
  // scene. nullopt if the picked light sends nothing.
  std::optional<EmissionSample> sample_emission(double u_pick, const Vec2& u_position,
                                                const Vec2& u_direction) const;

  // Radiance of the environment along a ray leaving the scene in unit direction d, and the pdf
  // (picking included) with which sample() produces d.
  Color environment_radiance(const Vec3& d) const;
  double pdf_environment(const Vec3& d) const;
  bool has_environment() const;

  // Probability that sample() picks light i, and the power it was weighted by.
  double pick_probability(int light) const;

  // Added helpers. Light indices: first the scene's point, spot and directional lights in the
  // order of Scene::lights, then one light for the sum of all environment lights (if any
  // radiance is nonzero), then one area light per emissive shape in shape order.
  // power(i): the luminance of light i's emitted flux, which picking is proportional to (see
  // light_sampler.cpp for each kind's formula).
  double power(int light) const;
  int shape_light(int shape) const;  // the light index of emissive shape `shape`, else -1
  int environment_light() const;     // the light index of the environment, else -1

 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;
};

// The radiance an emissive surface sends along wo (unit, away from the surface) at a hit with
// front geometric normal n_geo: the material's emission on its front side, both sides if
// two_sided, else 0 (DESIGN.md section 2, orientation).
Color emitted_radiance(const Material& material, const Vec3& n_geo, const Vec3& wo);

}  // namespace candela
