// LightSource and AreaLightSource (pbrt-v4 src/pbrt/lights.cpp, *Light::Create) -> candela lights
// and emissive materials. Units: pbrt-v4 divides each light's "scale" by the luminance of its
// spectrum, which for "rgb" values is that of the colour space's illuminant alone (spectra.h), so
// "rgb I [r g b]" of a point light is (r, g, b) W/sr in candela terms, times "scale"; "power"
// multiplies the scale by power / k_e with k_e = 4 pi (point), the cone's solid-angle integral
// (spot), pi * area (one-sided area light, 2 pi * area two-sided) — the RGB value itself is not
// part of k_e in pbrt-v4 ("but we currently don't"), and not here either.
#include <cmath>
#include <functional>

#include "candela/core/error.h"
#include "candela/scene/importers/pbrt/context.h"

namespace candela::pbrt {

namespace {

Json colour_json(const Color& c) {
  return {c.r, c.g, c.b};
}

// The light's linear part in candela's world (directions transform by the ctm's 3x3).
Vec3 light_vector(Context& ctx, const Vec3& v) {
  return glm::normalize(ctx.vector_to_candela(Mat3(ctx.gs.ctm) * v));
}
Vec3 light_point(Context& ctx, const Vec3& p) {
  return ctx.point_to_candela(Vec3(ctx.gs.ctm * Vec4(p, 1.0)));
}

// "I" or "L" times "scale" (the spectrum defaults to the colour space's illuminant: white).
Color emitted(Context& ctx, const ParamList& p, const std::string& name,
              const std::string& construct) {
  const Color c =
      get_spectrum(ctx, p, name, SpectrumUse::kIlluminant, construct).value_or(Color(1.0));
  return c * p.get_float("scale", 1.0);
}

// smoothstep(x; a, b) as pbrt-v4 util/math.h SmoothStep.
double smoothstep(double x, double a, double b) {
  if (a == b) return x < a ? 0.0 : 1.0;
  const double t = std::clamp((x - a) / (b - a), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

}  // namespace

// The OpenGL spot exponent e closest to pbrt-v4's falloff smoothstep(cos t; cos(cone),
// cos(cone - delta)) (lights.cpp SpotLight::I): least squares over the cone's solid angle,
// minimising the integral of (cos^e t - falloff(t))^2 d(cos t) over [cos(cone), 1], by golden-
// section search over e in [0, 10^4] (the error is unimodal in e).
double closest_spot_exponent(double cone_deg, double delta_deg) {
  const double cos_end = std::cos(cone_deg * kPi / 180.0);
  const double cos_start = std::cos(std::max(0.0, cone_deg - delta_deg) * kPi / 180.0);
  const auto error = [&](double e) {
    const int n = 512;
    double sum = 0;
    for (int i = 0; i < n; ++i) {
      const double mu = cos_end + (1 - cos_end) * (i + 0.5) / n;
      const double d = std::pow(mu, e) - smoothstep(mu, cos_end, cos_start);
      sum += d * d;
    }
    return sum;
  };
  double lo = 0, hi = 1e4;
  const double g = (std::sqrt(5.0) - 1) / 2;
  for (int it = 0; it < 200; ++it) {
    const double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
    if (error(a) <= error(b))
      hi = b;
    else
      lo = a;
  }
  return 0.5 * (lo + hi);
}

void light_directive(Context& ctx, const std::string& type, const ParamList& p,
                     const std::string& where) {
  const std::string construct = "LightSource \"" + type + "\"";
  Json& lights = ctx.document()["lights"];
  if (type == "point") {
    Color intensity = emitted(ctx, p, "I", construct);
    const double power = p.get_float("power", -1);
    if (power > 0) intensity *= power / (4 * kPi);
    lights.push_back({{"type", "point"},
                      {"position", vec3_json(light_point(ctx, p.get_point3("from", Vec3(0))))},
                      {"intensity", colour_json(intensity)}});
  } else if (type == "spot") {
    Color intensity = emitted(ctx, p, "I", construct);
    const double cone = p.get_float("coneangle", 30.0);
    const double delta = std::clamp(p.get_float("conedeltaangle", 5.0), 0.0, cone);
    if (!(cone > 0) || cone > 90)
      throw InputError(where + ": " + construct + ": \"coneangle\" " + num(cone) +
                       " is outside (0, 90], the cone candela's spot light can have");
    const double power = p.get_float("power", -1);
    if (power > 0) {
      const double cos_end = std::cos(cone * kPi / 180),
                   cos_start = std::cos((cone - delta) * kPi / 180);
      intensity *= power / (2 * kPi * ((1 - cos_start) + (cos_start - cos_end) / 2));
    }
    const Vec3 from = p.get_point3("from", Vec3(0)), to = p.get_point3("to", Vec3(0, 0, 1));
    if (glm::length(to - from) == 0)
      throw InputError(where + ": " + construct + ": \"from\" equals \"to\"");
    const double exponent = delta > 0 ? closest_spot_exponent(cone, delta) : 0.0;
    if (delta > 0)
      ctx.note(where, construct,
               "pbrt's smoothstep falloff over the outer " + num(delta) +
                   " degrees becomes candela's cos^e falloff with the closest exponent e = " +
                   num(exponent) + " (least squares over the cone)");
    lights.push_back({{"type", "spot"},
                      {"position", vec3_json(light_point(ctx, from))},
                      {"direction", vec3_json(light_vector(ctx, to - from))},
                      {"intensity", colour_json(intensity)},
                      {"cutoff", cone},
                      {"exponent", exponent}});
  } else if (type == "distant") {
    // DistantLight::Create: the light travels from "from" to "to"; "illuminance" scales it.
    Color irradiance = emitted(ctx, p, "L", construct);
    const double e_v = p.get_float("illuminance", -1);
    if (e_v > 0) irradiance *= e_v;
    const Vec3 from = p.get_point3("from", Vec3(0)), to = p.get_point3("to", Vec3(0, 0, 1));
    if (glm::length(to - from) == 0)
      throw InputError(where + ": " + construct + ": \"from\" equals \"to\"");
    lights.push_back({{"type", "directional"},
                      {"direction", vec3_json(light_vector(ctx, to - from))},
                      {"intensity", colour_json(irradiance)}});
  } else if (type == "infinite") {
    if (p.has("filename"))
      throw InputError(where + ": " + construct +
                       ": \"filename\": pbrt-v4 environment images "
                       "use the equal-area octahedral mapping (a square image), candela's "
                       "environment is equirectangular; convert the image first (e.g. pbrt's "
                       "imgtool makeequiarea inverse) and give a candela scene");
    if (p.has("portal"))
      throw InputError(where + ": " + construct + ": \"portal\" is not supported");
    Color radiance = emitted(ctx, p, "L", construct);
    const double e_v = p.get_float("illuminance", -1);
    if (e_v > 0) radiance *= e_v / kPi;  // k_e = pi: a uniform hemisphere's illuminance
    lights.push_back({{"type", "environment"}, {"radiance", colour_json(radiance)}});
  } else {
    throw InputError(where + ": " + construct +
                     ": unsupported light type; supported: point, "
                     "spot, distant, infinite");
  }
  ctx.report_unused(p, construct);
}

void area_light_directive(Context& ctx, const std::string& type, const ParamList& p,
                          const std::string& where) {
  const std::string construct = "AreaLightSource \"" + type + "\"";
  if (type != "diffuse")
    throw InputError(where + ": " + construct +
                     ": unsupported area light type; supported: "
                     "diffuse");
  if (p.has("filename"))
    throw InputError(where + ": " + construct +
                     ": \"filename\" (an image-textured emitter) is "
                     "not supported");
  AreaLight light;
  light.radiance = emitted(ctx, p, "L", construct);
  light.two_sided = p.get_bool("twosided", false);
  light.power = p.get_float("power", -1);
  light.where = where;
  ctx.gs.area_light = light;
  ctx.report_unused(p, construct);
}

std::string emissive_material(Context& ctx, const AreaLight& light, double area) {
  const std::string base = ctx.current_material();
  Color radiance = light.radiance;
  if (light.power > 0) {
    if (area > 0) {
      radiance *= light.power / ((light.two_sided ? 2 : 1) * area * kPi);
    } else {
      ctx.note(light.where, "AreaLightSource \"diffuse\" \"power\"",
               "ignored for a PLY mesh (its area is not known when importing); \"L\" is used");
    }
  }
  Json material = ctx.document()["materials"][base];
  material["emission"] = colour_json(radiance);
  material["two_sided"] = light.two_sided;
  const std::string key = base + "|" + material.dump();
  const auto it = ctx.emissive_copies.find(key);
  if (it != ctx.emissive_copies.end()) return it->second;
  // candela's emission is a property of the material, so each (material, emission) pair gets
  // its own copy.
  const std::string name = base + "+emission" + std::to_string(ctx.emissive_copies.size());
  ctx.document()["materials"][name] = material;
  ctx.emissive_copies[key] = name;
  return name;
}

}  // namespace candela::pbrt
