#include "candela/radiosity/polygon_form_factor.h"

#include <array>
#include <cmath>
#include <map>
#include <mutex>

namespace candela {

double point_polygon_form_factor(const Vec3& x, const Vec3& n, std::span<const Vec3> polygon) {
  // Sutherland-Hodgman against the plane n . (p - x) = 0, keeping the side above it (at most
  // 2k vertices out; k + 1 for a convex polygon).
  const size_t k = polygon.size();
  std::array<Vec3, 16> small;
  std::vector<Vec3> large;
  if (2 * k > small.size()) large.resize(2 * k);
  Vec3* clipped = large.empty() ? small.data() : large.data();
  int count = 0;
  for (size_t i = 0; i < k; ++i) {
    const Vec3& a = polygon[i];
    const Vec3& b = polygon[(i + 1) % k];
    const double da = glm::dot(n, a - x), db = glm::dot(n, b - x);
    if (da >= 0.0) clipped[count++] = a;
    if ((da >= 0.0) != (db >= 0.0)) {
      const double t = da / (da - db);
      clipped[count++] = a + t * (b - a);
    }
  }
  if (count < 3) return 0.0;
  double sum = 0.0;
  for (int i = 0; i < count; ++i) {
    const Vec3 r0 = clipped[i] - x;
    const Vec3 r1 = clipped[(i + 1) % count] - x;
    const Vec3 c = glm::cross(r0, r1);
    const double len = glm::length(c);
    if (!(len > 0.0)) continue;  // x on the edge's line: the edge subtends no angle
    const double gamma = std::atan2(len, glm::dot(r0, r1));
    sum += gamma * glm::dot(n, c) / len;
  }
  return std::abs(sum) / (2.0 * kPi);
}

double element_point_form_factor(const Vec3& x, const Vec3& n, const Element& k) {
  if (!(glm::dot(k.normal, x - k.origin) > 0.0)) return 0.0;
  const std::array<Vec3, 4> c = k.corners();
  return point_polygon_form_factor(x, n, std::span<const Vec3>(c.data(), k.triangle ? 3 : 4));
}

const GaussRule& gauss_legendre(int order) {
  static std::mutex mutex;
  static std::map<int, GaussRule> rules;
  const std::lock_guard<std::mutex> lock(mutex);
  auto it = rules.find(order);
  if (it != rules.end()) return it->second;
  GaussRule rule;
  const int n = std::max(1, order);
  rule.nodes.resize(static_cast<size_t>(n));
  rule.weights.resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    // Initial guess (Tricomi), then Newton on P_n; P_n' from the three-term recurrence.
    double z = std::cos(kPi * (i + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int iter = 0; iter < 100; ++iter) {
      double p0 = 1.0, p1 = 0.0;
      for (int j = 1; j <= n; ++j) {
        const double p2 = p1;
        p1 = p0;
        p0 = ((2.0 * j - 1.0) * z * p1 - (j - 1.0) * p2) / j;
      }
      dp = n * (z * p0 - p1) / (z * z - 1.0);
      const double dz = p0 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-16) break;
    }
    // Map [-1, 1] -> [0, 1]: x = (1 - z) / 2, weight 2 / ((1 - z^2) P_n'^2) halved.
    rule.nodes[static_cast<size_t>(i)] = 0.5 * (1.0 - z);
    rule.weights[static_cast<size_t>(i)] = 1.0 / ((1.0 - z * z) * dp * dp);
  }
  return rules.emplace(order, std::move(rule)).first->second;
}

std::vector<WeightedPoint> element_quadrature(const Element& e, int order) {
  const GaussRule& g = gauss_legendre(order);
  std::vector<WeightedPoint> points;
  points.reserve(g.nodes.size() * g.nodes.size());
  for (size_t a = 0; a < g.nodes.size(); ++a)
    for (size_t b = 0; b < g.nodes.size(); ++b) {
      const double s = g.nodes[a], t = g.nodes[b], w = g.weights[a] * g.weights[b];
      if (e.triangle)
        points.push_back({e.point(s, (1.0 - s) * t), 2.0 * (1.0 - s) * w});
      else
        points.push_back({e.point(s, t), w});
    }
  return points;
}

double analytic_form_factor(const Element& j, const Element& k, int order) {
  double f = 0.0;
  for (const WeightedPoint& q : element_quadrature(j, order))
    f += q.w * element_point_form_factor(q.p, j.normal, k);
  return f;
}

}  // namespace candela
