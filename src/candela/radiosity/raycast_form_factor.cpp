#include "candela/radiosity/raycast_form_factor.h"

#include <cmath>

#include "candela/core/rng.h"
#include "candela/core/sampling.h"
#include "candela/radiosity/polygon_form_factor.h"

namespace candela {

Element sub_element(const Element& e, int n, int index) {
  Element s = e;
  const Vec3 g1 = e.e1 / static_cast<double>(n), g2 = e.e2 / static_cast<double>(n);
  s.e1 = g1;
  s.e2 = g2;
  if (!e.triangle) {
    const int i = index % n, j = index / n;
    s.origin = e.origin + double(i) * g1 + double(j) * g2;
  } else {
    const int up = n * (n + 1) / 2;
    // Row j holds n - j upright triangles and n - j - 1 inverted ones.
    int k = index < up ? index : index - up, j = 0;
    const int row_len_base = index < up ? n : n - 1;
    while (k >= row_len_base - j) {
      k -= row_len_base - j;
      ++j;
    }
    if (index < up) {
      s.origin = e.origin + double(k) * g1 + double(j) * g2;
    } else {
      s.origin = e.origin + double(k + 1) * g1 + double(j + 1) * g2;
      s.e1 = -g1;
      s.e2 = -g2;
    }
  }
  s.area = e.area / (static_cast<double>(n) * n);
  s.centroid = s.origin + (s.e1 + s.e2) * (e.triangle ? 1.0 / 3.0 : 0.5);
  s.first_child = -1;
  return s;
}

FormFactorEstimate raycast_form_factor(const Accel& accel, const Element& j, const Element& k,
                                       int samples_j, int samples_k, uint64_t seed_j,
                                       uint64_t seed_pair) {
  FormFactorEstimate est;
  // Nothing to do unless each is partly in front of the other.
  bool j_front = false, k_front = false;
  const auto cj = j.corners(), ck = k.corners();
  for (int i = 0; i < j.corner_count(); ++i)
    j_front = j_front || glm::dot(k.normal, cj[static_cast<size_t>(i)] - k.origin) > 0.0;
  for (int i = 0; i < k.corner_count(); ++i)
    k_front = k_front || glm::dot(j.normal, ck[static_cast<size_t>(i)] - j.origin) > 0.0;
  if (!j_front || !k_front) return est;
  Pcg32 rng_j(seed_j, 0x9e3779b97f4a7c15ULL), rng_k(seed_pair, 0x5851f42d4c957f2dULL);
  const int nj = samples_j * samples_j, nk = samples_k * samples_k;
  thread_local std::vector<Element> strata;  // one allocation per thread, not per pair
  strata.clear();
  for (int l = 0; l < nk; ++l) strata.push_back(sub_element(k, samples_k, l));
  double sum = 0.0, pair_sq = 0.0, previous = 0.0;
  for (int i = 0; i < nj; ++i) {
    const Element xs = sub_element(j, samples_j, i);
    const Vec3 x = xs.sample(Vec2(rng_j.next_double(), rng_j.next_double()));
    double g = 0.0;
    for (const Element& s : strata) {
      const double f = element_point_form_factor(x, j.normal, s);
      if (f <= 0.0) continue;
      const Vec3 y = s.sample(Vec2(rng_k.next_double(), rng_k.next_double()));
      ++est.rays;
      if (!accel.occluded(shadow_ray_to(x, j.normal, y))) g += f;
    }
    sum += g;
    if (i % 2 == 1) pair_sq += (g - previous) * (g - previous);
    previous = g;
  }
  est.value = sum / nj;
  if (nj > 1) est.standard_error = std::sqrt(pair_sq) / (nj - nj % 2);
  return est;
}

double visibility_fraction(const Accel& accel, const Element& a, const Element& b, int rays,
                           uint64_t seed) {
  int visible = 0;
  for (int i = 0; i < rays; ++i) {
    // Stratified in one dimension of each element's (u, v) square, paired by a random shift.
    const Vec2 ua = cmj_sample(static_cast<uint32_t>(i), static_cast<uint32_t>(rays),
                               static_cast<uint32_t>(seed));
    const Vec2 ub = cmj_sample(static_cast<uint32_t>(i), static_cast<uint32_t>(rays),
                               static_cast<uint32_t>(seed >> 32) ^ 0x5bd1e995u);
    const Vec3 x = a.sample(ua), y = b.sample(ub);
    if (!accel.occluded(shadow_ray_to(x, a.normal, y))) ++visible;
  }
  return rays > 0 ? static_cast<double>(visible) / rays : 1.0;
}

}  // namespace candela
