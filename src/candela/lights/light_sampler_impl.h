// Internals of LightSampler shared by its sampling (light_sampler.cpp) and its emission
// sampling for photon tracing (light_emission.cpp). Not part of the public interface.
#pragma once

#include <array>
#include <cmath>
#include <vector>

#include "candela/core/distribution.h"
#include "candela/lights/environment.h"
#include "candela/lights/light_sampler.h"

namespace candela {
namespace light_detail {

enum class Kind { kPoint, kDirectional, kEnvironment, kArea };

struct Entry {
  Kind kind;
  int index;  // into Impl::points / directionals / areas (unused for the environment)
};

// A point or spot light (DESIGN.md section 2).
struct PointData {
  Vec3 position{0.0};
  Color intensity{0.0};
  Vec3 attenuation{0.0, 0.0, 1.0};
  bool spot = false;  // cutoff 180 is a point light, as in make_local_lights
  Vec3 axis{0.0, 0.0, -1.0};
  double cos_cutoff = -1.0;
  double exponent = 0.0;
};

struct DirectionalData {
  Vec3 to_light{0.0, 0.0, 1.0};  // -direction, unit
  Color irradiance{0.0};
};

// One emissive shape: a sphere, or every emissive triangle of a mesh (of any of its materials).
struct AreaData {
  int shape = -1;
  bool sphere = false;
  Vec3 center{0.0};
  double radius = 0.0;
  double area = 0.0;
  std::vector<std::array<Vec3, 3>> triangles;
  std::vector<Vec3> normals;    // unit front normals
  std::vector<Color> radiance;  // per triangle (a sphere: one entry)
  std::vector<char> two_sided;  // per triangle (a sphere: one entry)
  bool any_two_sided = false;
  Distribution1D by_area;  // picks a triangle in proportion to its area

  // A triangle by area with u.x, then a point uniform on it by the square-root barycentric map
  // (pbrt 3e section 13.6.5; Turk 1990): a point uniform by area over the shape, pdf 1/A.
  // Returns the triangle's index.
  size_t sample_point(const Vec2& u, Vec3* p) const {
    double ux = 0.0;
    const size_t k = by_area.sample_discrete(u.x, nullptr, &ux);
    const std::array<Vec3, 3>& v = triangles[k];
    const double su = std::sqrt(ux);
    const double b0 = 1.0 - su, b1 = u.y * su;
    *p = b0 * v[0] + b1 * v[1] + (1.0 - b0 - b1) * v[2];
    return k;
  }
};

// The integral over the sphere of the OpenGL spot factor max(cos, 0)^e inside the cutoff cone:
// 2 pi int_{cos cutoff}^1 mu^e d mu = 2 pi (1 - cos^{e+1} cutoff) / (e + 1) (cos clamped at 0
// beyond 90 degrees; e = 0, where 0^0 = 1: 2 pi (1 - cos cutoff)).
double spot_solid_angle(double cos_cutoff, double e);

}  // namespace light_detail

struct LightSampler::Impl {
  std::vector<light_detail::Entry> lights;
  std::vector<double> powers;
  Distribution1D pick;
  std::vector<light_detail::PointData> points;
  std::vector<light_detail::DirectionalData> directionals;
  std::vector<light_detail::AreaData> areas;
  std::vector<int> light_of_shape;  // by shape index, -1 if not emissive
  Environment environment;
  int environment_light = -1;
  bool environment_map = false;  // importance sampled by environment_dist, else uniform
  Distribution2D environment_dist;
  Vec3 scene_center{0.0};  // the scene's bounding sphere, for lights at infinity
  double scene_radius = 1.0;

  // A point or spot light whose spot factor integrates to `solid` over the sphere: Phi = solid I.
  void add_point(const light_detail::PointData& d, double solid) {
    lights.push_back({light_detail::Kind::kPoint, static_cast<int>(points.size())});
    powers.push_back(solid * luminance(d.intensity));
    points.push_back(d);
  }
  // The light picked by power with u_pick and its probability; -1 if none can be picked.
  int pick_light(double u_pick, double* pmf) const {
    if (lights.empty()) return -1;
    const int light = static_cast<int>(pick.sample_discrete(u_pick));
    *pmf = pick_pmf(light);
    return *pmf > 0.0 ? light : -1;
  }
  double pick_pmf(int light) const {
    return light >= 0 && light < static_cast<int>(lights.size())
               ? pick.pmf(static_cast<size_t>(light))
               : 0.0;
  }
  // Fills s (no copies of the ~130-byte sample on the hot path); false if nothing is sent.
  bool sample_area(const light_detail::AreaData& a, const Vec3& p, const Vec3& side, const Vec2& u,
                   LightSample& s) const;
  double pdf_area(const light_detail::AreaData& a, const Vec3& p, const Vec3& side,
                  const Vec3& p_light, const Vec3& n_front) const;
  double pdf_environment(const Vec3& d) const;
  // A direction towards the environment (importance sampled if it is a map) and its solid-angle
  // pdf (picking not included); false if none.
  bool sample_environment(const Vec2& u, Vec3* wi, double* pdf) const;
};

}  // namespace candela
