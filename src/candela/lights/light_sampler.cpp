#include "candela/lights/light_sampler.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "candela/core/sampling.h"
#include "candela/lights/light_sampler_impl.h"

namespace candela {

using namespace light_detail;

namespace {

// 1 - cos(theta_max) of the cone a sphere of squared sine sin2_max = r^2 / d_c^2 subtends,
// written s / (1 + sqrt(1 - s)) to avoid the cancellation of 1 - sqrt(1 - s) for distant
// spheres (pbrt 4e section 6.2.4 switches to the Taylor series s/2 instead).
double one_minus_cos_max(double sin2_max) {
  return sin2_max / (1.0 + std::sqrt(std::max(0.0, 1.0 - sin2_max)));
}

// The density of directions uniform in the cone subtended by a sphere: 1 / (2 pi (1 - cos
// theta_max)) (pbrt 4e section 6.2.4, Sphere::PDF). The one function sample() and pdf_shape()
// both call.
double sphere_cone_pdf(double dist2_center, double radius) {
  return 1.0 / (2.0 * kPi * one_minus_cos_max(radius * radius / dist2_center));
}

// Area density 1/A turned into solid angle at p: d^2 / (|cos theta_light| A) (pbrt 4e section
// 6.1.2, eq. 4.9 d omega = cos theta / r^2 dA). n is either side's unit normal.
double area_to_solid_angle_pdf(const Vec3& p, const Vec3& p_light, const Vec3& n, double area) {
  const Vec3 d = p_light - p;
  const double d2 = glm::dot(d, d);
  if (!(d2 > 0.0)) return 0.0;
  const double cos_light = std::abs(glm::dot(n, d)) / std::sqrt(d2);
  if (!(cos_light > 0.0)) return 0.0;
  return d2 / (cos_light * area);
}

// Solid-angle density of a direction d (unit) from the equirect distribution: p(omega) =
// p(u, v) / (2 pi^2 sin theta), the Jacobian of the lat-long map d omega = 2 pi^2 sin theta du dv
// (pbrt 3e section 14.2.4, InfiniteAreaLight::Pdf; pbrt 4e section 12.5.2 samples its
// equal-area map the same way without the sin theta).
double equirect_pdf(const Distribution2D& dist, const Vec3& d) {
  const double sin_theta = std::hypot(d.x, d.z);
  if (!(sin_theta > 0.0)) return 0.0;
  return dist.pdf(direction_to_equirect(d)) / (2.0 * kPi * kPi * sin_theta);
}

}  // namespace

double light_detail::spot_solid_angle(double cos_cutoff, double e) {
  if (e == 0.0) return 2.0 * kPi * (1.0 - cos_cutoff);
  return 2.0 * kPi * (1.0 - std::pow(std::max(cos_cutoff, 0.0), e + 1.0)) / (e + 1.0);
}

namespace {
// Whether reference point p (seen from the side of `side`, see LightSampler::sample) is outside
// the sphere: the test is made at p pushed off its surface by a ray epsilon, so that a point on
// the sphere itself is classified by the side it is seen from.
bool outside_sphere(const Vec3& center, double radius, const Vec3& p, const Vec3& side) {
  const Vec3 q = p + ray_epsilon(p) * side - center;
  return glm::dot(q, q) > radius * radius;
}
}  // namespace

bool LightSampler::Impl::sample_area(const AreaData& a, const Vec3& p, const Vec3& side,
                                     const Vec2& u, LightSample& s) const {
  if (a.sphere) {
    const Vec3 to_center = a.center - p;
    const double dc2 = glm::dot(to_center, to_center);
    if (outside_sphere(a.center, a.radius, p, side)) {
      // A point on the sphere's outer surface sees none of it.
      if (dc2 <= a.radius * a.radius * (1.0 + 1e-9)) return false;
      // Outside: a direction uniform in the cone of the visible cap, then the point it meets
      // (pbrt 4e section 6.2.4, Sphere::Sample(ctx, u)), with the stable 1 - cos theta_max.
      const double sin2_max = a.radius * a.radius / dc2;
      const double sin_max = std::sqrt(sin2_max);
      const double one_minus_cos = u.x * one_minus_cos_max(sin2_max);
      const double cos_theta = 1.0 - one_minus_cos;
      const double sin2_theta = one_minus_cos * (2.0 - one_minus_cos);
      // Angle alpha at the centre between -axis and the point hit (law of sines / cosines).
      const double cos_alpha =
          sin2_theta / sin_max + cos_theta * std::sqrt(std::max(0.0, 1.0 - sin2_theta / sin2_max));
      const double sin_alpha = std::sqrt(std::max(0.0, 1.0 - cos_alpha * cos_alpha));
      const double phi = 2.0 * kPi * u.y;
      const Vec3 axis = to_center / std::sqrt(dc2);
      Vec3 sx, sy;
      orthonormal_basis(axis, sx, sy);
      const Vec3 n =
          -(sin_alpha * std::cos(phi) * sx + sin_alpha * std::sin(phi) * sy + cos_alpha * axis);
      s.p_light = a.center + a.radius * n;
      s.n_light = n;  // the outside, which faces p on the visible cap
      s.wi = glm::normalize(s.p_light - p);
      s.li = a.radiance[0];
      s.pdf = sphere_cone_pdf(dc2, a.radius);
    } else {
      // Inside (or on) the sphere: uniform by area (pbrt 4e section 6.2.4); p sees the inside,
      // the back of the surface, which emits only if two-sided.
      if (!a.two_sided[0]) return false;
      const Vec3 n = sample_uniform_sphere(u);
      s.p_light = a.center + a.radius * n;
      const Vec3 d = s.p_light - p;
      const double len = glm::length(d);
      if (!(len > 0.0)) return false;
      s.wi = d / len;
      s.n_light = glm::dot(n, s.wi) > 0.0 ? -n : n;
      s.li = a.radiance[0];
      s.pdf = area_to_solid_angle_pdf(p, s.p_light, n, a.area);
    }
  } else {
    const size_t k = a.sample_point(u, &s.p_light);  // uniform by area, pdf 1/A
    const Vec3 d = s.p_light - p;
    const double d2 = glm::dot(d, d);
    if (!(d2 > 0.0)) return false;
    const double len = std::sqrt(d2);
    s.wi = d * (1.0 / len);
    const Vec3& n = a.normals[k];
    const double cos_front = -glm::dot(n, s.wi);  // > 0: p is on the front side
    if (cos_front == 0.0 || (cos_front < 0.0 && !a.two_sided[k])) return false;
    s.n_light = cos_front > 0.0 ? n : -n;
    s.li = a.radiance[k];
    s.pdf = d2 / (std::abs(cos_front) * a.area);  // area_to_solid_angle_pdf, reusing d and cos
  }
  return s.pdf > 0.0 && std::isfinite(s.pdf) && !is_black(s.li);
}

double LightSampler::Impl::pdf_area(const AreaData& a, const Vec3& p, const Vec3& side,
                                    const Vec3& p_light, const Vec3& n_front) const {
  if (a.sphere) {
    const Vec3 to_center = a.center - p;
    const double dc2 = glm::dot(to_center, to_center);
    if (outside_sphere(a.center, a.radius, p, side)) {
      if (dc2 <= a.radius * a.radius * (1.0 + 1e-9)) return 0.0;
      return sphere_cone_pdf(dc2, a.radius);
    }
    if (!a.two_sided[0]) return 0.0;
    return area_to_solid_angle_pdf(p, p_light, n_front, a.area);
  }
  // The back of a one-sided emitter is never sampled. (For a mesh mixing one- and two-sided
  // emissive materials the side is not checked: its triangle is unknown here.)
  if (!a.any_two_sided && glm::dot(n_front, p - p_light) <= 0.0) return 0.0;
  return area_to_solid_angle_pdf(p, p_light, n_front, a.area);
}

bool LightSampler::Impl::sample_environment(const Vec2& u, Vec3* wi, double* pdf) const {
  if (environment_map) {
    double pdf_uv = 0.0;
    *wi = equirect_to_direction(environment_dist.sample_continuous(u, &pdf_uv));
    if (!(pdf_uv > 0.0)) return false;
    *pdf = pdf_environment(*wi);  // the same density pdf_environment() reports
  } else {
    *wi = sample_uniform_sphere(u);
    *pdf = 1.0 / (4.0 * kPi);
  }
  return *pdf > 0.0 && std::isfinite(*pdf);
}

double LightSampler::Impl::pdf_environment(const Vec3& d) const {
  if (environment_light < 0) return 0.0;
  if (!environment_map) return 1.0 / (4.0 * kPi);
  return equirect_pdf(environment_dist, d);
}

namespace {

// The importance function of an equirect environment on a grid of nu x nv cells: luminance x
// sin(theta) at each cell (pbrt 3e section 14.2.4, InfiniteAreaLight), the luminance being the
// largest of the bilinear lookups at the cell's centre and four corners. With the grid at the
// map's resolution, every quarter of a cell lies in one bilinear patch, whose maximum is at a
// corner of the quarter (the cell's corner, centre or edge midpoints, and an edge midpoint never
// exceeds the adjacent corner's support), so a cell where the radiance is nonzero anywhere gets
// a nonzero value.
Distribution2D environment_distribution(const Environment& env, int nu, int nv) {
  std::vector<double> corner(static_cast<size_t>(nu + 1) * (nv + 1));
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i)
      corner[static_cast<size_t>(j) * (nu + 1) + i] =
          std::max(0.0, luminance(env.radiance_equirect(
                            Vec2(static_cast<double>(i) / nu, static_cast<double>(j) / nv))));
  std::vector<double> f(static_cast<size_t>(nu) * nv);
  for (int j = 0; j < nv; ++j) {
    const double v = (j + 0.5) / nv;
    const double sin_theta = std::sin(kPi * v);
    for (int i = 0; i < nu; ++i) {
      double lum = luminance(env.radiance_equirect(Vec2((i + 0.5) / nu, v)));
      for (int dj = 0; dj <= 1; ++dj)
        for (int di = 0; di <= 1; ++di)
          lum = std::max(lum, corner[static_cast<size_t>(j + dj) * (nu + 1) + i + di]);
      f[static_cast<size_t>(j) * nu + i] = std::max(0.0, lum) * sin_theta;
    }
  }
  return Distribution2D(f, nu, nv);
}

// The mean of luminance(L) over the sphere of directions, by the midpoint rule on the map's grid
// with d omega = 2 pi^2 sin theta du dv (constant environments exactly).
double mean_environment_luminance(const Environment& env) {
  if (!env.has_maps()) return luminance(env.constant());
  const int nu = env.map_width(), nv = env.map_height();
  double sum = 0.0;
  for (int j = 0; j < nv; ++j) {
    const double v = (j + 0.5) / nv;
    double row = 0.0;
    for (int i = 0; i < nu; ++i) row += luminance(env.radiance_equirect(Vec2((i + 0.5) / nu, v)));
    sum += row * std::sin(kPi * v);
  }
  return sum * (2.0 * kPi * kPi / (static_cast<double>(nu) * nv)) / (4.0 * kPi);
}

}  // namespace

LightSampler::LightSampler(const Scene& scene, const Bounds3& scene_bounds) {
  auto impl = std::make_shared<Impl>();
  // The radius of the scene's bounding sphere, for the power of lights at infinity (pbrt 4e
  // sections 12.4-12.5). Without extent (no shapes, or a single point) 1 is used.
  double r = scene_bounds.empty() ? 0.0 : 0.5 * glm::length(scene_bounds.hi - scene_bounds.lo);
  if (!(r > 0.0) || !std::isfinite(r)) r = 1.0;
  impl->scene_radius = r;
  impl->scene_center = scene_bounds.empty() ? Vec3(0.0) : 0.5 * (scene_bounds.lo + scene_bounds.hi);

  // Powers (luminance of the flux Phi, pbrt 4e section 12.6.2 PowerLightSampler):
  //   point:       Phi = 4 pi I (pbrt 4e section 12.1, PointLight::Phi); with an attenuation other
  //                than the inverse square law the same formula is used (f(d) has no flux meaning)
  //   spot:        Phi = 2 pi I int_{cos cutoff}^1 mu^e d mu = 2 pi I (1 - cos^{e+1} cutoff)/(e+1)
  //                (the OpenGL cos^e falloff integrated over the cone; e = 0: 2 pi I (1 - cos))
  //   directional: Phi = pi r^2 E (pbrt 4e section 12.4, DistantLight::Phi)
  //   environment: Phi = pi r^2 * 4 pi * mean L (pbrt 4e section 12.5, UniformInfiniteLight)
  //   area:        Phi = pi L A per emissive triangle or sphere, x 2 if two-sided (pbrt 4e
  //                section 12.2, DiffuseAreaLight::Phi)
  for (const Light& light : scene.lights) {
    if (const auto* l = std::get_if<PointLight>(&light)) {
      impl->add_point({l->position, l->intensity, l->attenuation}, 4.0 * kPi);
    } else if (const auto* sl = std::get_if<SpotLight>(&light)) {
      PointData d{sl->position, sl->intensity, sl->attenuation};
      d.spot = sl->cutoff_deg != 180.0;
      d.axis = sl->direction;
      d.cos_cutoff = std::cos(radians(sl->cutoff_deg));
      d.exponent = sl->exponent;
      impl->add_point(d, d.spot ? spot_solid_angle(d.cos_cutoff, d.exponent) : 4.0 * kPi);
    } else if (const auto* dl = std::get_if<DirectionalLight>(&light)) {
      impl->lights.push_back({Kind::kDirectional, static_cast<int>(impl->directionals.size())});
      impl->powers.push_back(kPi * r * r * luminance(dl->intensity));
      impl->directionals.push_back({-glm::normalize(dl->direction), dl->intensity});
    }
  }

  impl->environment = Environment(scene);
  if (!impl->environment.empty()) {
    impl->environment_light = static_cast<int>(impl->lights.size());
    impl->lights.push_back({Kind::kEnvironment, 0});
    impl->powers.push_back(kPi * r * r * 4.0 * kPi *
                           std::max(0.0, mean_environment_luminance(impl->environment)));
    if (impl->environment.has_maps()) {
      impl->environment_map = true;
      impl->environment_dist = environment_distribution(
          impl->environment, impl->environment.map_width(), impl->environment.map_height());
    }
  }

  impl->light_of_shape.assign(scene.shapes.size(), -1);
  std::vector<Emitter> emitters = make_emitters(scene);
  for (const Emitter& e : emitters) {
    int& light = impl->light_of_shape[e.shape];
    if (light < 0) {
      light = static_cast<int>(impl->lights.size());
      impl->lights.push_back({Kind::kArea, static_cast<int>(impl->areas.size())});
      impl->powers.push_back(0.0);
      impl->areas.emplace_back();
      impl->areas.back().shape = e.shape;
    }
    AreaData& a = impl->areas[impl->lights[light].index];
    const double sides = e.two_sided ? 2.0 : 1.0;
    impl->powers[light] += sides * kPi * luminance(e.radiance) * e.area;
    a.area += e.area;
    a.any_two_sided = a.any_two_sided || e.two_sided;
    if (e.is_sphere) {
      a.sphere = true;
      a.center = e.center;
      a.radius = e.radius;
      a.radiance.push_back(e.radiance);
      a.two_sided.push_back(e.two_sided);
      continue;
    }
    for (const auto& t : e.triangles) {
      a.triangles.push_back(t);
      a.normals.push_back(glm::normalize(glm::cross(t[1] - t[0], t[2] - t[0])));
      a.radiance.push_back(e.radiance);
      a.two_sided.push_back(e.two_sided);
    }
  }
  for (AreaData& a : impl->areas) {
    if (a.sphere) continue;
    std::vector<double> areas(a.triangles.size());
    for (size_t k = 0; k < areas.size(); ++k) {
      const auto& t = a.triangles[k];
      areas[k] = 0.5 * glm::length(glm::cross(t[1] - t[0], t[2] - t[0]));
    }
    a.by_area = Distribution1D(areas);
  }
  for (double& p : impl->powers)
    if (!(p > 0.0) || !std::isfinite(p)) p = 0.0;  // all zero: Distribution1D picks uniformly
  impl->pick = Distribution1D(impl->powers);
  impl_ = std::move(impl);
}

bool LightSampler::empty() const {
  return impl_->lights.empty();
}

int LightSampler::light_count() const {
  return static_cast<int>(impl_->lights.size());
}

std::optional<LightSample> LightSampler::sample(const Vec3& p, double u_pick, const Vec2& u,
                                                const Vec3& side) const {
  const Impl& m = *impl_;
  std::optional<LightSample> result;  // the one object returned (NRVO), filled in place
  double pick = 0.0;
  const int light = m.pick_light(u_pick, &pick);
  if (light < 0) return result;
  const Entry& entry = m.lights[light];
  LightSample& r = result.emplace();
  const auto fail = [&result]() -> std::optional<LightSample>& {
    result.reset();
    return result;
  };
  switch (entry.kind) {
    case Kind::kPoint: {
      // li = I f(d) spot(d), f(d) = 1/(a + b d + c d^2) (DESIGN.md section 2) and the OpenGL
      // spot factor max(cos, 0)^e inside the cutoff cone (OpenGL 2.1 section 2.14.1), computed as
      // light_geometry() in integrators/opengl_lighting.cpp does.
      const PointData& l = m.points[entry.index];
      const Vec3 d = l.position - p;
      const double distance = glm::length(d);
      if (!(distance > 0.0)) return fail();
      r.wi = d / distance;
      const Vec3& k = l.attenuation;
      const double attenuation = 1.0 / (k.x + k.y * distance + k.z * distance * distance);
      double spot = 1.0;
      if (l.spot) {
        const double cos_axis = glm::dot(-r.wi, l.axis);
        spot = cos_axis >= l.cos_cutoff ? pow_exponent(std::max(cos_axis, 0.0), l.exponent) : 0.0;
      }
      const double scale = attenuation * spot;
      if (!(scale > 0.0) || !std::isfinite(scale)) return fail();
      r.li = scale * l.intensity;
      r.p_light = l.position;
      r.delta = true;
      r.pdf = 1.0;
      break;
    }
    case Kind::kDirectional: {
      const DirectionalData& l = m.directionals[entry.index];
      r.li = l.irradiance;
      r.wi = l.to_light;
      r.infinite = true;
      r.delta = true;
      r.pdf = 1.0;
      break;
    }
    case Kind::kEnvironment: {
      r.infinite = true;
      if (!m.sample_environment(u, &r.wi, &r.pdf)) return fail();
      r.li = m.environment.radiance(r.wi);
      break;
    }
    case Kind::kArea:
      if (!m.sample_area(m.areas[entry.index], p, side, u, r)) return fail();
      break;
  }
  if (is_black(r.li)) return fail();
  r.pdf *= pick;
  r.light = light;
  return result;
}

double LightSampler::pdf_shape(const Vec3& p, int shape, const Vec3& p_light, const Vec3& n_light,
                               const Vec3& side) const {
  const Impl& m = *impl_;
  if (shape < 0 || shape >= static_cast<int>(m.light_of_shape.size())) return 0.0;
  const int light = m.light_of_shape[shape];
  if (light < 0) return 0.0;
  const double pick = m.pick_pmf(light);
  if (!(pick > 0.0)) return 0.0;
  return pick * m.pdf_area(m.areas[m.lights[light].index], p, side, p_light, n_light);
}

Color LightSampler::environment_radiance(const Vec3& d) const {
  if (impl_->environment_light < 0) return Color(0.0);
  return impl_->environment.radiance(d);
}

double LightSampler::pdf_environment(const Vec3& d) const {
  const Impl& m = *impl_;
  if (m.environment_light < 0) return 0.0;
  return m.pick_pmf(m.environment_light) * m.pdf_environment(d);
}

bool LightSampler::has_environment() const {
  return impl_->environment_light >= 0;
}

double LightSampler::pick_probability(int light) const {
  return impl_->pick_pmf(light);
}

double LightSampler::power(int light) const {
  if (light < 0 || light >= light_count()) return 0.0;
  return impl_->powers[light];
}

int LightSampler::shape_light(int shape) const {
  const auto& map = impl_->light_of_shape;
  return shape >= 0 && shape < static_cast<int>(map.size()) ? map[shape] : -1;
}

int LightSampler::environment_light() const {
  return impl_->environment_light;
}

Color emitted_radiance(const Material& material, const Vec3& n_geo, const Vec3& wo) {
  if (material.two_sided || glm::dot(n_geo, wo) > 0.0) return material.emission;
  return Color(0.0);
}

}  // namespace candela
