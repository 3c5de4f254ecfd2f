// Mitsuba 3 emitters that are not on a shape (point, spot, directional, envmap, constant) ->
// candela "lights" (docs/SCENE_FORMAT.md section 6). Area emitters are materials:
// mitsuba_shapes.cpp. Units: Mitsuba's point/spot `intensity` is radiant intensity (W/sr) as
// candela's; directional `irradiance` is candela's directional intensity (irradiance);
// envmap/constant radiance is candela's environment radiance.
#include <fmt/format.h>

#include <cmath>

#include "candela/scene/importers/mitsuba/mitsuba_parts.h"
#include "candela/scene/transform.h"

namespace candela::mitsuba {

namespace {

Json vec_json(const Vec3& v) {
  return Json::array({v.x, v.y, v.z});
}

// spot.cpp: full intensity inside beam_width, then a linear ramp in angle down to 0 at
// cutoff_angle. candela's spot is OpenGL's cos^e inside the cutoff. The exponent is chosen so
// that both emit the same power: (1 - cos^(e+1) c) / (e + 1) = integral of the ramp over the
// cone, ∫ f(θ) sin θ dθ.
double spot_exponent(double cutoff_deg, double beam_deg) {
  const double c = cutoff_deg * kPi / 180.0, b = beam_deg * kPi / 180.0;
  const int n = 2000;  // Simpson's rule over [0, c]
  auto f = [&](double t) { return (t <= b ? 1.0 : (c - t) / (c - b)) * std::sin(t); };
  double power = f(0) + f(c);
  for (int i = 1; i < n; ++i) power += (i % 2 ? 4.0 : 2.0) * f(c * i / n);
  power *= c / (3.0 * n);
  auto cone = [&](double e) { return (1.0 - std::pow(std::cos(c), e + 1.0)) / (e + 1.0); };
  double lo = 0.0, hi = 1e4;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (cone(mid) > power ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

void convert_emitter(Context& c, pugi::xml_node emitter) {
  Props p(c, emitter);
  const std::string& type = p.type();
  Json& lights = c.out.document["lights"];
  const Mat4 m = p.transform("to_world");
  auto intensity = [&](const char* name) {
    if (p.object(name)) c.fail(p.node(name), fmt::format("a textured '{}' is not supported", name));
    return colour_json(p.colour(name, Color(1.0)));
  };
  if (type == "point") {
    if (p.has("position") && p.has("to_world"))
      c.fail(emitter, "give either 'position' or 'to_world', not both (point.cpp)");
    const Vec3 position = p.has("position") ? p.point("position", Vec3(0.0)) : Vec3(m[3]);
    lights.push_back({{"type", "point"},
                      {"position", vec_json(position)},
                      {"intensity", intensity("intensity")}});
  } else if (type == "spot") {
    const double cutoff = p.number("cutoff_angle", 20.0);
    const double beam = p.number("beam_width", cutoff * 3.0 / 4.0);
    if (!(cutoff > 0.0 && cutoff <= 90.0))
      c.fail(emitter, fmt::format("cutoff_angle must be in (0, 90] for candela, found {}", cutoff));
    Json light = {{"type", "spot"},
                  {"position", vec_json(Vec3(m[3]))},
                  {"direction", vec_json(Vec3(m * glm::dvec4(0, 0, 1, 0)))},
                  {"intensity", intensity("intensity")},
                  {"cutoff", cutoff}};
    if (beam < cutoff) {
      const double e = spot_exponent(cutoff, beam);
      light["exponent"] = e;
      c.note(emitter, fmt::format("spot: Mitsuba's linear falloff from beam_width {} to "
                                  "cutoff_angle {} -> candela's cos^e with e = {:.4g}, which emits "
                                  "the same power",
                                  beam, cutoff, e));
    }
    lights.push_back(light);
  } else if (type == "directional") {
    if (p.has("direction") && p.has("to_world"))
      c.fail(emitter, "give either 'direction' or 'to_world', not both (directional.cpp)");
    // directional.cpp: light travels along to_world (0, 0, 1), or along `direction`.
    const Vec3 d =
        p.has("direction") ? p.point("direction", Vec3(0, 0, 1)) : Vec3(m * glm::dvec4(0, 0, 1, 0));
    if (glm::length(d) == 0.0) c.fail(emitter, "directional: the direction is zero");
    lights.push_back({{"type", "directional"},
                      {"direction", vec_json(d)},
                      {"intensity", intensity("irradiance")}});
  } else if (type == "constant") {
    lights.push_back({{"type", "environment"}, {"radiance", intensity("radiance")}});
  } else if (type == "envmap") {
    if (!p.has("filename")) c.fail(emitter, "<emitter type=\"envmap\"> needs a 'filename'");
    const std::string file = c.absolute_path(emitter, p.string("filename", ""));
    const double scale = p.number("scale", 1.0);
    lights.push_back(
        {{"type", "environment"}, {"file", file}, {"radiance", colour_json(Color(scale))}});
    // envmap.cpp looks up v = to_world^-1 d at u = atan2(v.x, -v.z) / 2 pi; candela
    // (lights/environment.cpp) at u = 1/2 + atan2(d.x, -d.z) / 2 pi, i.e. Mitsuba's lookup with
    // to_world = a rotation of 180 degrees about +y. Any other to_world cannot be expressed:
    // candela's environment has no transform.
    const Mat4 expected = rotation_matrix(Vec3(0, 1, 0), 180.0);
    double error = 0.0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) error = std::max(error, std::abs(m[i][j] - expected[i][j]));
    if (error > 1e-6)
      c.note(emitter,
             "envmap: candela's environment cannot be rotated; it equals Mitsuba's "
             "only for to_world = <rotate y=\"1\" angle=\"180\"/>, so this map appears "
             "rotated (with an identity to_world: by 180 degrees about +y)");
    p.mark_used("filter_type");
    p.mark_used("mis_compensation");
  } else if (type == "area") {
    c.fail(emitter, "an area emitter must be inside a <shape>");
  } else {
    c.fail(emitter, fmt::format("unknown emitter type '{}'; supported: area (in a shape), point, "
                                "spot, directional, envmap, constant",
                                type));
  }
  p.report_unused();
}

}  // namespace candela::mitsuba
