// An independent reference for the `local` integrator: the OpenGL 2.1 lighting equation
// (spec section 2.14.1, as written out in ../shared/verify/FORMULAS.md section 1) and the camera
// of DESIGN.md section 2, re-implemented here from the formulas without candela's code, for
// scenes of spheres and parallelograms. The tests write the same parameters as a scene file.
#pragma once

#include <fmt/format.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace candela::reference {

using V = glm::dvec3;

struct Mat {
  std::string name;
  V ka{0.2}, kd{0.8}, ks{0.0};
  double shininess = 0.0;
  V emission{0.0};
  bool two_sided_emission = false;
};

struct Light {
  std::string type = "point";  // point | spot | directional
  V position{0.0}, direction{0, -1, 0};
  V diffuse{1.0}, ambient{0.0}, specular{1.0};
  V att{0, 0, 1};
  double cutoff = 180.0, exponent = 0.0;
  int emitter_sphere = -1;  // stands for emissive sphere i (not written to the file)
};

struct Sphere {
  V c;
  double r;
  int mat;
};
struct Quad {  // v0, v0 + e1, v0 + e1 + e2, v0 + e2 (counter-clockwise seen from the front)
  V v0, e1, e2;
  int mat;
};

struct Options {
  bool local_viewer = true, two_sided = true, clamp = true;
};

struct Scene {
  V eye{0, 1, 6}, look{0, 0.5, 0}, up{0, 1, 0};
  double fov = 40.0;
  int w = 64, h = 48;
  V global_ambient{0.2};
  std::vector<Mat> mats;
  std::vector<Light> lights;
  std::vector<Sphere> spheres;
  std::vector<Quad> quads;
  Options opt;
};

inline std::string js(const V& v) {
  return fmt::format("[{:.17g}, {:.17g}, {:.17g}]", v.x, v.y, v.z);
}

// The scene in the format of DESIGN.md section 2.
// Emissive spheres light the scene as point lights at their centres with intensity
// L_e pi r^2 (DESIGN.md section 3: a uniform sphere's projected area is pi r^2).
inline void add_sphere_emitters(Scene& s) {
  for (size_t i = 0; i < s.spheres.size(); ++i) {
    const Mat& m = s.mats[s.spheres[i].mat];
    if (m.emission == V(0.0)) continue;
    Light l;
    l.position = s.spheres[i].c;
    l.diffuse = l.specular = m.emission * (M_PI * s.spheres[i].r * s.spheres[i].r);
    l.emitter_sphere = int(i);
    s.lights.push_back(l);
  }
}

inline std::string to_json(const Scene& s) {
  std::string m, l, sh;
  for (const Mat& x : s.mats)
    m += fmt::format(
        "{}\"{}\": {{\"type\": \"phong\", \"ambient\": {}, \"diffuse\": {}, \"specular\": {}, "
        "\"shininess\": {:.17g}, \"emission\": {}, \"two_sided\": {}}}",
        m.empty() ? "" : ", ", x.name, js(x.ka), js(x.kd), js(x.ks), x.shininess, js(x.emission),
        x.two_sided_emission);
  for (const Light& x : s.lights) {
    if (x.emitter_sphere >= 0) continue;
    std::string pos =
        x.type == "directional" ? "" : fmt::format("\"position\": {}, ", js(x.position));
    std::string att =
        x.type == "directional" ? "" : fmt::format(", \"attenuation\": {}", js(x.att));
    std::string dir = x.type == "point" ? "" : fmt::format("\"direction\": {}, ", js(x.direction));
    std::string spot =
        x.type == "spot"
            ? fmt::format(", \"cutoff\": {:.17g}, \"exponent\": {:.17g}", x.cutoff, x.exponent)
            : "";
    l += fmt::format(
        "{}{{\"type\": \"{}\", {}{}\"intensity\": {}, \"ambient\": {}, \"specular\": {}{}{}}}",
        l.empty() ? "" : ", ", x.type, pos, dir, js(x.diffuse), js(x.ambient), js(x.specular), att,
        spot);
  }
  for (const Sphere& x : s.spheres)
    sh += fmt::format(
        "{}{{\"type\": \"sphere\", \"center\": {}, \"radius\": {:.17g}, \"material\": \"{}\"}}",
        sh.empty() ? "" : ", ", js(x.c), x.r, s.mats[x.mat].name);
  for (const Quad& q : s.quads)
    sh += fmt::format(
        "{}{{\"type\": \"quad\", \"vertices\": [{}, {}, {}, {}], \"material\": \"{}\"}}",
        sh.empty() ? "" : ", ", js(q.v0), js(q.v0 + q.e1), js(q.v0 + q.e1 + q.e2), js(q.v0 + q.e2),
        s.mats[q.mat].name);
  return fmt::format(
      "{{\"camera\": {{\"type\": \"perspective\", \"position\": {}, \"look_at\": {}, \"up\": {}, "
      "\"fov\": {:.17g}, \"resolution\": [{}, {}]}}, "
      "\"render\": {{\"integrator\": \"local\", \"spp\": 1, \"local\": {{\"model\": \"opengl\", "
      "\"local_viewer\": {}, \"two_sided\": {}, \"clamp\": {}}}}}, "
      "\"ambient\": {}, \"materials\": {{{}}}, \"lights\": [{}], \"shapes\": [{}]}}",
      js(s.eye), js(s.look), js(s.up), s.fov, s.w, s.h, s.opt.local_viewer, s.opt.two_sided,
      s.opt.clamp, js(s.global_ambient), m, l, sh);
}

struct RefHit {
  double t;
  V p, n;  // n: the front normal
  int mat;
  double edge_distance;  // distance to the nearest silhouette/edge (to skip ambiguous pixels)
  int sphere = -1;       // index of the sphere hit, -1 for a quad
};

inline std::optional<RefHit> trace(const Scene& s, const V& o, const V& d) {
  std::optional<RefHit> best;
  for (size_t i = 0; i < s.spheres.size(); ++i) {  // |o + t d - c|^2 = r^2
    const Sphere& sp = s.spheres[i];
    const V f = o - sp.c;
    const double b = glm::dot(f, d), c = glm::dot(f, f) - sp.r * sp.r, disc = b * b - c;
    if (disc < 0) continue;
    double t = -b - std::sqrt(disc);
    if (t <= 1e-9) t = -b + std::sqrt(disc);
    if (t <= 1e-9 || (best && t >= best->t)) continue;
    const V p = o + t * d;
    const double perp = glm::length(f - b * d);
    best = RefHit{t, p, glm::normalize(p - sp.c), sp.mat, std::abs(perp - sp.r), int(i)};
  }
  for (const Quad& q : s.quads) {
    const V n = glm::normalize(glm::cross(q.e1, q.e2));
    const double denom = glm::dot(n, d);
    if (denom == 0) continue;
    const double t = glm::dot(n, q.v0 - o) / denom;
    if (t <= 1e-9 || (best && t >= best->t)) continue;
    const V p = o + t * d;
    // Parallelogram coordinates (a, b) in [0,1]^2.
    const V rel = p - q.v0;
    const double e11 = glm::dot(q.e1, q.e1), e22 = glm::dot(q.e2, q.e2), e12 = glm::dot(q.e1, q.e2);
    const double r1 = glm::dot(rel, q.e1), r2 = glm::dot(rel, q.e2), det = e11 * e22 - e12 * e12;
    const double a = (r1 * e22 - r2 * e12) / det, b = (r2 * e11 - r1 * e12) / det;
    if (a < 0 || a > 1 || b < 0 || b > 1) continue;
    const double edge = std::min({a * std::sqrt(e11), (1 - a) * std::sqrt(e11), b * std::sqrt(e22),
                                  (1 - b) * std::sqrt(e22)});
    best = RefHit{t, p, n, q.mat, edge, -1};
  }
  return best;
}

// Camera ray through the centre of pixel (x, y): DESIGN.md section 2.
inline void camera_ray(const Scene& s, int x, int y, V& o, V& d) {
  const V f = glm::normalize(s.look - s.eye);
  const V r = glm::normalize(glm::cross(f, s.up));
  const V u = glm::cross(r, f);
  const double th = std::tan(s.fov * M_PI / 360.0), aspect = double(s.w) / s.h;
  const double nx = (x + 0.5) / s.w * 2 - 1, ny = 1 - (y + 0.5) / s.h * 2;
  o = s.eye;
  d = glm::normalize(f + nx * th * aspect * r + ny * th * u);
}

inline double dotp(const V& a, const V& b) {
  return std::max(glm::dot(a, b), 0.0);
}

// c = e + a_cm a_cs + sum_i att_i spot_i [a_cm a_cl + (n.l)+ d_cm d_cl + f_i (n.h)+^s s_cm s_cl]
inline V opengl(const Scene& s, const RefHit& hit, const V& ray_d) {
  const Mat& m = s.mats[hit.mat];
  const bool back = glm::dot(hit.n, ray_d) > 0;
  const V n = back && s.opt.two_sided ? -hit.n : hit.n;
  const V view =
      s.opt.local_viewer ? glm::normalize(s.eye - hit.p) : -glm::normalize(s.look - s.eye);
  V c = (back && !m.two_sided_emission ? V(0.0) : m.emission) + m.ka * s.global_ambient;
  for (const Light& L : s.lights) {
    if (L.emitter_sphere >= 0 && L.emitter_sphere == hit.sphere) continue;  // no self-lighting
    V l;
    double att = 1, spot = 1;
    if (L.type == "directional") {
      l = -glm::normalize(L.direction);
    } else {
      const double dist = glm::length(L.position - hit.p);
      l = (L.position - hit.p) / dist;
      att = 1 / (L.att.x + L.att.y * dist + L.att.z * dist * dist);
      if (L.type == "spot" && L.cutoff != 180) {
        const double cs = glm::dot(-l, glm::normalize(L.direction));
        spot = cs >= std::cos(L.cutoff * M_PI / 180) ? std::pow(std::max(cs, 0.0), L.exponent) : 0;
      }
    }
    const V h = glm::normalize(l + view);
    const double f = dotp(n, l) != 0 ? 1 : 0;
    c += att * spot *
         (m.ka * L.ambient + dotp(n, l) * m.kd * L.diffuse +
          f * std::pow(dotp(n, h), m.shininess) * m.ks * L.specular);
  }
  return s.opt.clamp ? glm::clamp(c, V(0), V(1)) : c;
}

}  // namespace candela::reference
