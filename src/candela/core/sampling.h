// Sample generation: correlated multi-jittered pixel samples and basic warps.
#pragma once

#include <cstdint>

#include "candela/core/math.h"

namespace candela {

// Kensler 2013, "Correlated Multi-Jittered Sampling" (Pixar Technical Memo 13-01), Listing 3:
// a hashed permutation of [0, len) evaluated one index at a time, so sample i of a pattern can be
// generated without storing the pattern (needed for progressive passes).
uint32_t permute_index(uint32_t i, uint32_t len, uint32_t pattern);

// Sample s of an N-sample correlated multi-jittered pattern in [0,1)^2 (Kensler 2013, Listing 4).
// Stratified in both the 1-D projections and an m x n grid with m n >= N, for any N.
Vec2 cmj_sample(uint32_t s, uint32_t n_samples, uint32_t pattern);

// Uniform point on the unit disk by Shirley & Chiu's concentric map (1997).
Vec2 sample_disk_concentric(const Vec2& u);

// Cosine-weighted direction about +z (Malley's method); pdf = cos(theta)/pi.
Vec3 sample_cosine_hemisphere(const Vec2& u);

// Uniform direction on the unit sphere; pdf = 1/(4 pi).
Vec3 sample_uniform_sphere(const Vec2& u);

}  // namespace candela
