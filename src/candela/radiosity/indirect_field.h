// The smooth part of the two-pass display (display.h, `two_pass`): the irradiance that arrives
// from the solution's reflected radiosity, gathered near the corners of every patch. The display
// computes the direct light of emitters and point lights exactly per pixel and takes only this
// indirect irradiance from the patches, which is smooth (Chen, Rushmeier, Miller & Turner 1991,
// "A Progressive Multi-Pass Method for Global Illumination": direct light per pixel,
// indirect from a coarse radiosity solution).
//
//   H_patch(x) = pi * mean over cosine-distributed rays from x of (B - E)(hit) / pi
//   H_env(x)   = pi * mean of the environment radiance of the rays that escape
//
// (cosine sampling: E = integral L cos dw = pi E[L], pdf cos / pi), estimated near each corner of
// each patch (kCornerInset of the way to its centroid) with `rays` rays, so that the display's
// vertex values are the field AT the vertex (the mean of its patches' near-corner estimates),
// not a mean over the patches around it: bilinear interpolation between them is then
// second-order accurate, also along a contact edge, where a vertex mean would blur.
//
// One bounce further (as photon mapping's final gather, Jensen 2001 chapter 9; the issue's "do
// not trust the solution close to the gather point"): at each hit y on patch P the flat first
// bounce of the solution, b1_P = rho_P (D + F E)_P, is replaced by rho_P times the direct
// irradiance at y itself (one next-event sample, direct_irradiance_at), so a penumbra or a
// contact shadow across P is seen where it is:
//   (B - E)(y) = max(0, (B - E)_P - b1_P) + rho_P E_direct(y)
// (interpolating the first term at y like `smooth` instead was measured: no better).
//
// A point whose rays see almost only the back faces of geometry (more than kCoveredBackFraction
// of them) lies inside a closed object -- a floor under a box -- and is left out of its vertex's
// mean, so a contact edge neither darkens nor brightens the visible side. leaf_coverage applies
// the same test to the solution: a patch is sampled where it is not covered.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "candela/geometry/accel.h"
#include "candela/radiosity/direct_light.h"
#include "candela/radiosity/patch_mesh.h"

namespace candela {

inline constexpr double kCoveredBackFraction = 0.9;
inline constexpr double kCornerInset = 0.2;

// Per leaf and corner (index 4 leaf + corner; triangles use 3).
struct IndirectField {
  std::vector<Color> from_patches;  // H_patch (W/m^2), the paths L D D+ at the patch
  std::vector<Color> environment;   // H_env, the paths L D from the environment
  std::vector<double> uncovered;    // 1 where the point is not covered, else 0
  uint64_t rays = 0;
  int covered_leaves = 0;  // leaves with no uncovered point
};

// Which parts of each patch are covered, by the test above: n x n stratum centres with `rays`
// rays each. `uncovered` per leaf is the fraction of its points not covered, `centre` the mean
// of those points (the centroid where all are covered): where the solution samples the patch
// (its hemicube), so that a patch's radiosity is that of its visible part.
struct Coverage {
  std::vector<double> uncovered;
  std::vector<Vec3> centre;
  int covered_leaves = 0;
  uint64_t rays = 0;
};
Coverage leaf_coverage(const PatchMesh& mesh, const Accel& accel, int points, int rays,
                       uint64_t seed);

// `reflected`: B - E per leaf; rays per corner point.
// first_bounce: b1 = rho (D + F E) per leaf where `reflected` includes it; empty: the flat
// values are used as they are (light path expressions that leave out L D at the hit).
IndirectField gather_indirect_field(const PatchMesh& mesh, const Accel& accel,
                                    const DirectLights& lights, const EmitterSampler& emitters,
                                    std::span<const Color> reflected,
                                    std::span<const Color> first_bounce, int rays, uint64_t seed);

}  // namespace candela
