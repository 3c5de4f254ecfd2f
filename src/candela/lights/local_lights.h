// The lights that local illumination (the `local`, `whitted` and `gl` integrators) sees: every
// point, spot and directional light of the scene, plus one or more point-like lights per emissive
// shape (DESIGN.md section 3): a flat emitter of radiance L_e and area A becomes a spot light at
// its centroid with I(theta) = L_e A cos(theta) on its front side, i.e. cutoff 90 and spot
// exponent 1 (two spots back to back when the material is two-sided).
#pragma once

#include <vector>

#include "candela/scene/scene.h"

namespace candela {

struct LocalLight {
  enum class Kind { kPoint, kSpot, kDirectional };
  Kind kind = Kind::kPoint;
  Vec3 position{0.0};
  Vec3 direction{0.0, 0.0, -1.0};  // spot axis, or the direction a directional light travels
  Color diffuse{1.0};              // intensity (W/sr), or irradiance for directional
  Color ambient{0.0};
  Color specular{1.0};
  Vec3 attenuation{0.0, 0.0, 1.0};  // f(d) = 1/(a + b d + c d^2)
  double cutoff_deg = 180.0;
  double cos_cutoff = -1.0;
  double exponent = 0.0;
  int emitter_shape = -1;   // the emissive shape this light stands for, else -1
  int emitter_region = -1;  // which of that shape's emitter regions (EmitterRegions), else -1
};

std::vector<LocalLight> make_local_lights(const Scene& scene);

// The scene's own point, spot and directional lights alone (no emitter stand-ins): those that
// `radiosity` shoots directly (its emitters are patches).
std::vector<LocalLight> scene_local_lights(const Scene& scene);

// Where light i is seen from surface point p: unit direction to the light VP_pli, distance,
// attenuation att_i and spot factor spot_i (spec section 2.14.1; both from attenuation.h, the
// definitions the Monte Carlo point and spot lights use too).
struct LightGeometry {
  Vec3 to_light{0.0};
  double distance = kInfinity;
  double attenuation = 1.0;  // 1/(k0 + k1 d + k2 d^2) for positional lights, 1 for directional
  double spot = 1.0;         // (P_pliV . s_dli)^s_rli inside the cone, 0 outside, 1 if 180
};
LightGeometry light_geometry(const LocalLight& light, const Vec3& p);

// A flat Lambertian emitter of intensity I_0 = L_e A along `axis` seen as a point:
// I(theta) = I_0 cos(theta), i.e. a spot light with cutoff 90 and exponent 1.
LocalLight spot_emitter(const Vec3& position, const Vec3& axis, const Color& intensity, int shape,
                        int region);

// The emitter regions of the scene's shapes: the faces that a light standing for an emitter does
// not light. A region is one flat emitter of make_local_lights (the emissive triangles of a mesh
// that share a material and a plane; of one material for a curved emitter of more than 64
// planes), or a whole emissive sphere. Only its own region is left out: the other faces of the
// same mesh are lit by it (an OBJ Cornell box whose light is one object with the walls). Leaving
// out the region costs nothing physical: a flat emitter cannot light its own plane (cos = 0 on
// both sides) and a convex one cannot light itself.
class EmitterRegions {
 public:
  explicit EmitterRegions(const Scene& scene);
  // The region of triangle `primitive` of `shape` (0 for a sphere), -1 if it emits nothing.
  int region(int shape, int primitive) const;
  // True if `light` stands for the region that the hit (shape, primitive) lies in.
  bool is_own(const LocalLight& light, int shape, int primitive) const {
    return light.emitter_shape >= 0 && light.emitter_shape == shape &&
           light.emitter_region == region(shape, primitive);
  }

 private:
  std::vector<std::vector<int>> of_triangle_;  // per shape; empty if it has no emitter region
};

}  // namespace candela
