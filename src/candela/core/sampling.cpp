#include "candela/core/sampling.h"

#include <cmath>

namespace candela {

uint32_t permute_index(uint32_t i, uint32_t len, uint32_t pattern) {
  // Kensler 2013, Listing 3 ("permute"), with the cycle-walking loop for non-power-of-two len.
  uint32_t w = len - 1;
  w |= w >> 1;
  w |= w >> 2;
  w |= w >> 4;
  w |= w >> 8;
  w |= w >> 16;
  do {
    i ^= pattern;
    i *= 0xe170893d;
    i ^= pattern >> 16;
    i ^= (i & w) >> 4;
    i ^= pattern >> 8;
    i *= 0x0929eb3f;
    i ^= pattern >> 23;
    i ^= (i & w) >> 1;
    i *= 1 | pattern >> 27;
    i *= 0x6935fa69;
    i ^= (i & w) >> 11;
    i *= 0x74dcb303;
    i ^= (i & w) >> 2;
    i *= 0x9e501cc3;
    i ^= (i & w) >> 2;
    i *= 0xc860a3df;
    i &= w;
    i ^= i >> 5;
  } while (i >= len);
  return (i + pattern) % len;
}

namespace {
// Kensler 2013, Listing 3 ("randfloat"): a hashed float in [0,1) from (i, pattern).
double hashed_unit(uint32_t i, uint32_t p) {
  i ^= p;
  i ^= i >> 17;
  i ^= i >> 10;
  i *= 0xb36534e5;
  i ^= i >> 12;
  i ^= i >> 21;
  i *= 0x93fc4795;
  i ^= 0xdf6e307f;
  i ^= i >> 17;
  i *= 1 | p >> 18;
  return static_cast<double>(i) * 0x1.0p-32;
}
}  // namespace

namespace {
// Burley 2020, Listing 1-3: a Laine-Karras style hash that only lets higher bits affect lower
// ones, applied to the bit-reversed value, is a nested uniform (Owen) scramble.
uint32_t reverse_bits(uint32_t x) {
  x = (x << 16) | (x >> 16);
  x = ((x & 0x00ff00ffu) << 8) | ((x & 0xff00ff00u) >> 8);
  x = ((x & 0x0f0f0f0fu) << 4) | ((x & 0xf0f0f0f0u) >> 4);
  x = ((x & 0x33333333u) << 2) | ((x & 0xccccccccu) >> 2);
  x = ((x & 0x55555555u) << 1) | ((x & 0xaaaaaaaau) >> 1);
  return x;
}
uint32_t laine_karras_permutation(uint32_t x, uint32_t seed) {
  x += seed;
  x ^= x * 0x6c50b47cu;
  x ^= x * 0xb82f1e52u;
  x ^= x * 0xc7afe638u;
  x ^= x * 0x8d22f6e6u;
  return x;
}
uint32_t nested_uniform_scramble(uint32_t x, uint32_t seed) {
  return reverse_bits(laine_karras_permutation(reverse_bits(x), seed));
}
uint32_t hash_u32(uint32_t x) {  // lowbias32 (C. Wellons, "Hash Prospector")
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}
// Sobol' dimension 1 (direction numbers v_k = 2^31 >> k combined by v ^= v >> 1; Joe & Kuo).
uint32_t sobol_dimension1(uint32_t i) {
  uint32_t r = 0;
  for (uint32_t v = 1u << 31; i != 0; i >>= 1, v ^= v >> 1)
    if (i & 1u) r ^= v;
  return r;
}
}  // namespace

Vec2 sobol_owen_2d(uint32_t index, uint32_t seed) {
  // Burley 2020, Listing 5 (shuffled_scrambled_sobol2d).
  const uint32_t i = nested_uniform_scramble(index, seed);
  const uint32_t x = nested_uniform_scramble(reverse_bits(i), hash_u32(seed ^ 0xa511e9b3u));
  const uint32_t y = nested_uniform_scramble(sobol_dimension1(i), hash_u32(seed ^ 0x63d83595u));
  return Vec2(static_cast<double>(x) * 0x1.0p-32, static_cast<double>(y) * 0x1.0p-32);
}

Vec2 cmj_sample(uint32_t s, uint32_t n_samples, uint32_t pattern) {
  // Kensler 2013, Listing 4 ("cmj"), aspect ratio 1.
  const auto m = static_cast<uint32_t>(std::sqrt(static_cast<double>(n_samples)));
  const uint32_t n = (n_samples + m - 1) / m;
  s = permute_index(s, n_samples, pattern * 0x51633e2d);
  const uint32_t sx = permute_index(s % m, m, pattern * 0x68bc21eb);
  const uint32_t sy = permute_index(s / m, n, pattern * 0x02e5be93);
  const double jx = hashed_unit(s, pattern * 0x967a889b);
  const double jy = hashed_unit(s, pattern * 0x368cc8b7);
  return Vec2((sx + (sy + jx) / n) / m, (s + jy) / n_samples);
}

namespace {
// (cos t, sin t) for |t| <= pi/4 by their Taylor polynomials to degree 14 and 15: the first
// omitted terms are below (pi/4)^16/16! = 1.4e-15, so the result is within a few ulps of libm's
// at a third of its cost (the concentric map only needs this range).
Vec2 cos_sin_quarter(double t) {
  const double t2 = t * t;
  const double c =
      1.0 + t2 * (-1.0 / 2 +
                  t2 * (1.0 / 24 +
                        t2 * (-1.0 / 720 +
                              t2 * (1.0 / 40320 +
                                    t2 * (-1.0 / 3628800 +
                                          t2 * (1.0 / 479001600 + t2 * (-1.0 / 87178291200.0)))))));
  const double s =
      t * (1.0 +
           t2 * (-1.0 / 6 +
                 t2 * (1.0 / 120 +
                       t2 * (-1.0 / 5040 +
                             t2 * (1.0 / 362880 + t2 * (-1.0 / 39916800 +
                                                        t2 * (1.0 / 6227020800.0 +
                                                              t2 * (-1.0 / 1307674368000.0))))))));
  return Vec2(c, s);
}
}  // namespace

Vec2 sample_disk_concentric(const Vec2& u) {
  // Shirley & Chiu 1997: the square's concentric squares onto the disk's circles. The angle is
  // (pi/4)(y/x) in the sectors |x| > |y|, else pi/2 - (pi/4)(x/y); with cos(pi/2 - a) = sin a.
  const Vec2 o = 2.0 * u - Vec2(1.0);
  if (o.x == 0.0 && o.y == 0.0) return Vec2(0.0);
  if (std::abs(o.x) > std::abs(o.y)) {
    const Vec2 cs = cos_sin_quarter((kPi / 4.0) * (o.y / o.x));
    return o.x * cs;
  }
  const Vec2 cs = cos_sin_quarter((kPi / 4.0) * (o.x / o.y));
  return o.y * Vec2(cs.y, cs.x);
}

Vec3 sample_cosine_hemisphere(const Vec2& u) {
  const Vec2 d = sample_disk_concentric(u);
  const double z = std::sqrt(std::max(0.0, 1.0 - d.x * d.x - d.y * d.y));
  return Vec3(d.x, d.y, z);
}

Vec3 sample_uniform_sphere(const Vec2& u) {
  const double z = 1.0 - 2.0 * u.x;
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  const double phi = 2.0 * kPi * u.y;
  return Vec3(r * std::cos(phi), r * std::sin(phi), z);
}

}  // namespace candela
