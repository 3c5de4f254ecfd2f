// Images from a radiosity solution (the seed chapter, section 6.5.3: "render with flat
// shading"). A diffuse patch of radiosity B has radiance B / pi (DESIGN.md section 3); emitters
// seen directly show their L_e.
//   flat          one shade per patch: L_e + (B - E) / pi
//   smooth        (B - E) interpolated from vertex values, each the area-weighted mean of the
//                 patches around the vertex on the same shape and side whose normals are within
//                 45 degrees (Gouraud shading of the solution, Cohen & Wallace 1993 section 9.2)
//   final_gather  one bounce from the solution at each visible point (Reichert 1992; Cohen &
//                 Wallace section 9.3.3): direct light from emitters by next-event estimation and
//                 from point/spot/directional lights exactly, plus rho times the mean over N
//                 cosine-distributed rays of the reflected radiance (B - E) / pi at their hits,
//                 so meshing artefacts of the first bounce disappear.
//   two_pass      (the default) direct light per pixel as in final_gather (one next-event sample
//                 of the emitters per camera sample, point/spot/directional lights exactly), plus
//                 rho/pi times the INDIRECT irradiance interpolated from vertex values as in
//                 smooth, each patch's gathered at its uncovered points (indirect_field.h; Chen,
//                 Rushmeier, Miller & Turner 1991): shadows and contact edges are as
//                 sharp as the pixel samples, and only the smooth indirect part is meshed.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "candela/core/rng.h"
#include "candela/geometry/accel.h"
#include "candela/radiosity/direct_light.h"
#include "candela/radiosity/indirect_field.h"
#include "candela/radiosity/patch_mesh.h"

namespace candela {

enum class DisplayMode { kFlat, kSmooth, kFinalGather, kTwoPass };

class RadiosityDisplay {
 public:
  // leaf_radiosity: B per leaf. All references must outlive the display.
  RadiosityDisplay(const PatchMesh& mesh, const Accel& accel, std::span<const Color> leaf_radiosity,
                   const DirectLights& lights, const EmitterSampler& emitters);

  // Gathers the indirect field for two_pass display (indirect_field.h): `rays` rays near each
  // corner of each patch; first_bounce: rho times the direct irradiance per leaf where the leaf
  // values include it (else empty). Returns the rays traced.
  uint64_t prepare_two_pass(int rays, uint64_t seed, std::span<const Color> first_bounce);
  const IndirectField& indirect_field() const { return field_; }

  // The radiance of a camera ray by the number k of diffuse reflections of its paths L D^k E
  // (light path expressions, docs/LPE.md "radiosity"): `emitted` is k = 0 (an emitter or the
  // environment seen directly); in final_gather mode `direct` is k = 1 (the next-event and
  // point-light irradiance and the gather rays that escape to the environment) and `reflected`
  // the gather rays' patch values (B - E) / pi, whose paths have one more D than the patch's
  // (two_pass: the same split, with the interpolated H_env in `direct`, H_patch in `reflected`);
  // in flat and smooth mode `reflected` is (B - E) / pi of the patch seen and `direct` is 0.
  struct Parts {
    Color emitted{0.0}, direct{0.0}, reflected{0.0};
  };
  // Radiance arriving along a camera ray; with `parts`, also split as above (the sum of the
  // parts equals the radiance up to rounding).
  Color radiance(const Ray& ray, DisplayMode mode, int gather_rays, Pcg32& rng, uint64_t* rays,
                 Parts* parts = nullptr) const;

  // Reflected radiosity B - E of a leaf, flat and interpolated at (u, v) in it.
  Color reflected_flat(int leaf) const { return reflected_[static_cast<size_t>(leaf)]; }
  Color reflected_smooth(const PatchLocation& loc) const;
  // The interpolated display's value B - E at corner k (as Element::corners() orders them) of a
  // leaf: what reflected_smooth interpolates (the OpenGL display draws the same values).
  Color corner_value(int leaf, int k) const {
    return vertex_value_[static_cast<size_t>(
        corners_[static_cast<size_t>(leaf)][static_cast<size_t>(k)])];
  }
  int vertex_count() const { return static_cast<int>(vertex_value_.size()); }

 private:
  // Irradiance at a hit from the point lights (exactly) and the emitters (one sample).
  Color direct_irradiance(const Vec3& p, const Vec3& n, Pcg32& rng, uint64_t* rays) const;
  // Per-vertex values of a per-leaf field: means weighted by area times `weight` (empty: 1).
  std::vector<Color> vertex_values(std::span<const Color> leaf_values,
                                   std::span<const double> weight) const;
  Color interpolate(const PatchLocation& loc, std::span<const Color> vertex) const;

  const PatchMesh& mesh_;
  const Accel& accel_;
  const DirectLights& lights_;
  const EmitterSampler& emitters_;
  std::vector<Color> reflected_;             // per leaf
  std::vector<std::array<int, 4>> corners_;  // per leaf: vertex ids
  std::vector<Color> vertex_value_;
  IndirectField field_;
  std::vector<Color> vertex_patches_, vertex_env_;  // two_pass: the field at the vertices
};

}  // namespace candela
