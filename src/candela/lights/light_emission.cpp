// Emission sampling for photon tracing (LightSampler::sample_emission): a ray leaving a light and
// the flux it carries, L_e |cos theta| / (pdf_position pdf_direction pick) (pbrt 4e sections
// 12.1-12.5, the SampleLe of each light; Jensen 2001 section 5.1, photon emission). Per kind:
//   point         position fixed, direction uniform on the sphere (pdf 1/(4 pi)): flux 4 pi I
//   spot          direction in the cutoff cone with density proportional to the OpenGL spot
//                 factor max(cos, 0)^e, cos = mu: mu = (1 - u (1 - c^{e+1}))^{1/(e+1)} with
//                 c = max(cos cutoff, 0) (e = 0: mu uniform in [cos cutoff, 1]); the flux is then
//                 the constant I x spot_solid_angle = I int spot d omega
//   directional   a point uniform on a disk of the bounding-sphere radius r facing the light,
//                 outside the scene (pdf 1/(pi r^2)), direction the light's: flux E pi r^2
//   environment   direction from the environment's distribution (pdf p(w)), then a disk point as
//                 for directional lights: flux L(w) pi r^2 / p(w)
//   area          a triangle by area and a point uniform on it (pdf 1/A), or a point uniform on a
//                 sphere; a side (front, or either with probability 1/2 if two-sided); a
//                 cosine-weighted direction about that side's normal (pdf cos/pi): flux
//                 L pi A (x 2 if two-sided)
// Every flux is finally divided by the probability of picking the light.
#include <cmath>

#include "candela/core/sampling.h"
#include "candela/lights/light_sampler.h"
#include "candela/lights/light_sampler_impl.h"

namespace candela {

using namespace light_detail;

namespace {

// A direction about `axis` with cos(theta) = mu and azimuth 2 pi u.
Vec3 direction_about(const Vec3& axis, double mu, double u) {
  Vec3 s, t;
  orthonormal_basis(axis, s, t);
  const double sin_theta = std::sqrt(std::max(0.0, 1.0 - mu * mu));
  const double phi = 2.0 * kPi * u;
  return glm::normalize(sin_theta * std::cos(phi) * s + sin_theta * std::sin(phi) * t + mu * axis);
}

// A ray entering the scene along `dir` from a disk of radius r centred on the bounding sphere's
// tangent plane on the side the light is (pbrt 4e section 12.4, DistantLight::SampleLe).
Ray ray_from_disk(const Vec3& center, double r, const Vec3& dir, const Vec2& u) {
  Vec3 s, t;
  orthonormal_basis(dir, s, t);
  const Vec2 d = sample_disk_concentric(u);
  const Vec3 origin = center + r * (d.x * s + d.y * t) - 1.01 * r * dir;
  return Ray{origin, dir, 0.0, kInfinity};
}

}  // namespace

double photon_attenuation(const EmissionSample& s, double distance) {
  if (!s.attenuated) return 1.0;
  const Vec3& k = s.attenuation;
  const double d2 = distance * distance;
  const double f = d2 / (k.x + k.y * distance + k.z * d2);
  return std::isfinite(f) && f > 0.0 ? f : 0.0;
}

std::optional<EmissionSample> LightSampler::sample_emission(double u_pick, const Vec2& u_position,
                                                            const Vec2& u_direction) const {
  const Impl& m = *impl_;
  std::optional<EmissionSample> result;
  double pick = 0.0;
  const int light = m.pick_light(u_pick, &pick);
  if (light < 0) return result;
  const Entry& entry = m.lights[light];
  EmissionSample& s = result.emplace();
  s.light = light;
  switch (entry.kind) {
    case Kind::kPoint: {
      const PointData& l = m.points[entry.index];
      Vec3 dir;
      double solid = 4.0 * kPi;
      if (l.spot) {
        const double e = l.exponent;
        double mu = 0.0;
        if (e == 0.0) {
          mu = 1.0 - u_direction.x * (1.0 - l.cos_cutoff);
        } else {
          const double c = std::max(l.cos_cutoff, 0.0);
          mu = std::pow(1.0 - u_direction.x * (1.0 - std::pow(c, e + 1.0)), 1.0 / (e + 1.0));
        }
        dir = direction_about(l.axis, std::min(mu, 1.0), u_direction.y);
        solid = spot_solid_angle(l.cos_cutoff, e);
      } else {
        dir = sample_uniform_sphere(u_direction);
      }
      s.ray = Ray{l.position, dir, 0.0, kInfinity};
      s.flux = l.intensity * solid;
      s.attenuated = l.attenuation != Vec3(0.0, 0.0, 1.0);
      s.attenuation = l.attenuation;
      break;
    }
    case Kind::kDirectional: {
      const DirectionalData& l = m.directionals[entry.index];
      const double r = m.scene_radius;
      s.ray = ray_from_disk(m.scene_center, r, -l.to_light, u_position);
      s.flux = l.irradiance * (kPi * r * r);
      break;
    }
    case Kind::kEnvironment: {
      Vec3 wi;
      double pdf = 0.0;
      if (!m.sample_environment(u_direction, &wi, &pdf)) return std::nullopt;
      const double r = m.scene_radius;
      s.ray = ray_from_disk(m.scene_center, r, -wi, u_position);
      s.flux = m.environment.radiance(wi) * (kPi * r * r / pdf);
      break;
    }
    case Kind::kArea: {
      const AreaData& a = m.areas[entry.index];
      Vec3 p, n;
      Color radiance;
      bool two_sided = false;
      // u_position picks the point (AreaData::sample_point), u_direction.x the side.
      if (a.sphere) {
        n = sample_uniform_sphere(u_position);
        p = a.center + a.radius * n;
        radiance = a.radiance[0];
        two_sided = a.two_sided[0] != 0;
      } else {
        const size_t k = a.sample_point(u_position, &p);
        n = a.normals[k];
        radiance = a.radiance[k];
        two_sided = a.two_sided[k] != 0;
      }
      Vec2 u_dir = u_direction;
      double sides = 1.0;
      if (two_sided) {
        sides = 2.0;
        if (u_dir.x < 0.5) {
          n = -n;
          u_dir.x *= 2.0;
        } else {
          u_dir.x = 2.0 * u_dir.x - 1.0;
        }
        u_dir.x = std::min(u_dir.x, 1.0 - 1e-16);
      }
      const Vec3 local = sample_cosine_hemisphere(u_dir);
      Vec3 t1, t2;
      orthonormal_basis(n, t1, t2);
      const Vec3 dir = glm::normalize(local.x * t1 + local.y * t2 + local.z * n);
      s.ray = spawn_ray(p, n, dir);
      s.flux = radiance * (kPi * a.area * sides);
      break;
    }
  }
  s.flux /= pick;
  if (is_black(s.flux) || !is_finite(s.flux)) return std::nullopt;
  return result;
}

}  // namespace candela
