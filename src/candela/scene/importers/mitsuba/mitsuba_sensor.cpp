// Mitsuba 3 sensor (perspective, thinlens) + film + sampler, and the integrator -> candela's
// "camera" and "render" (docs/SCENE_FORMAT.md sections 3 and 4).
#include <fmt/format.h>

#include <cmath>

#include "candela/scene/importers/mitsuba/mitsuba_parts.h"

namespace candela::mitsuba {

namespace {

double radians(double d) {
  return d * kPi / 180.0;
}
double degrees(double r) {
  return r * 180.0 / kPi;
}

// src/render/sensor.cpp parse_fov: the horizontal field of view of the film.
double horizontal_fov(Props& p, double aspect) {
  Context& c = p.context();
  double fov;
  std::string axis;
  if (p.has("fov")) {
    if (p.has("focal_length")) c.fail(p.node("fov"), "give either 'fov' or 'focal_length'");
    fov = p.number("fov", 0.0);
    axis = p.string("fov_axis", "x");
    for (char& ch : axis) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if (axis == "smaller") axis = aspect > 1 ? "y" : "x";
    if (axis == "larger") axis = aspect > 1 ? "x" : "y";
  } else {
    std::string f = p.string("focal_length", "50mm");
    if (f.size() > 2 && f.substr(f.size() - 2) == "mm") f = f.substr(0, f.size() - 2);
    const double mm =
        parse_number(c, p.node("focal_length") ? p.node("focal_length") : p.element(), f);
    fov = 2.0 * degrees(std::atan(std::sqrt(36.0 * 36.0 + 24.0 * 24.0) / (2.0 * mm)));
    axis = "diagonal";
  }
  double result = fov;
  if (axis == "y") {
    result = degrees(2.0 * std::atan(std::tan(0.5 * radians(fov)) * aspect));
  } else if (axis == "diagonal") {
    const double diagonal = 2.0 * std::tan(0.5 * radians(fov));
    const double width = diagonal / std::sqrt(1.0 + 1.0 / (aspect * aspect));
    result = degrees(2.0 * std::atan(width * 0.5));
  } else if (axis != "x") {
    c.fail(p.node("fov_axis"), fmt::format("unknown fov_axis '{}'; valid: x, y, diagonal, "
                                           "smaller, larger",
                                           axis));
  }
  if (!(result > 0.0 && result < 180.0))
    c.fail(p.element(),
           fmt::format("the horizontal field of view must be in (0, 180), found {}", result));
  return result;
}

}  // namespace

void convert_sensor(Context& c, pugi::xml_node sensor) {
  Props p(c, sensor);
  if (p.type() != "perspective" && p.type() != "thinlens")
    c.fail(sensor,
           fmt::format("unknown sensor type '{}'; supported: perspective, thinlens", p.type()));
  Json& camera = c.out.document["camera"];
  Json& render = c.out.document["render"];
  // Film (src/render/film.cpp: width 768, height 576 by default).
  int width = 768, height = 576;
  const std::vector<pugi::xml_node> films = p.children("film");
  for (pugi::xml_node film : films) {
    Props f(c, film);
    if (f.type() != "hdrfilm")
      c.note(film, fmt::format("film '{}' is read as an hdrfilm (width, height)", f.type()));
    width = f.integer("width", 768);
    height = f.integer("height", 576);
    for (const char* ignored :
         {"file_format", "pixel_format", "component_format", "banner", "high_quality_edges"})
      f.mark_used(ignored);
    for (pugi::xml_node r : film.children("rfilter"))
      c.note(r, fmt::format("reconstruction filter '{}' is not used: candela has its own pixel "
                            "filter",
                            c.attribute(r, "type").value_or("")));
    f.report_unused();
  }
  if (width < 1 || height < 1) c.fail(sensor, "the film size must be at least 1 x 1");
  const double aspect = double(width) / height;
  const double fov_x = horizontal_fov(p, aspect);
  // candela's fov is the full vertical angle: tan(fy/2) = tan(fx/2) / aspect.
  const double fov_y = degrees(2.0 * std::atan(std::tan(0.5 * radians(fov_x)) / aspect));

  // perspective.cpp: the camera looks along +z of to_world, +y is up, and
  // perspective_projection's scale(-0.5, -0.5 aspect) puts local +x at the LEFT edge of the
  // image. candela's right = cross(view, up) = cross(z, y) = -x: the same image, provided the
  // frame is right-handed (a mirroring to_world would flip the image).
  const Mat4 m = p.transform("to_world");
  const Vec3 position(m[3]);
  const Vec3 dir(m * glm::dvec4(0, 0, 1, 0)), up(m * glm::dvec4(0, 1, 0, 0)),
      x(m * glm::dvec4(1, 0, 0, 0));
  if (glm::determinant(Mat3(m)) <= 0.0)
    c.fail(p.node("to_world"),
           "the sensor's to_world mirrors the image (negative determinant); "
           "candela's camera cannot");
  if (std::abs(glm::length(dir) - 1.0) > 1e-6 || std::abs(glm::length(up) - 1.0) > 1e-6 ||
      std::abs(glm::length(x) - 1.0) > 1e-6 || std::abs(glm::dot(dir, up)) > 1e-6)
    c.note(p.node("to_world"),
           "the sensor's to_world has a scale or shear (Mitsuba warns about "
           "it too): only its position, view direction and up are used");
  const Vec3 look_at = position + glm::normalize(dir);
  camera = {{"type", "perspective"},
            {"position", Json::array({position.x, position.y, position.z})},
            {"look_at", Json::array({look_at.x, look_at.y, look_at.z})},
            {"up", Json::array({up.x, up.y, up.z})},
            {"fov", fov_y},
            {"resolution", Json::array({width, height})}};
  if (p.type() == "thinlens") {
    if (!p.has("aperture_radius")) c.fail(sensor, "thinlens needs an 'aperture_radius'");
    camera["lens_radius"] = p.number("aperture_radius", 0.0);
    camera["focus_distance"] = p.number("focus_distance", p.number("far_clip", 1e4));
  }
  // focus_distance: sensor.cpp reads it for every projective camera; a pinhole has no use for it.
  for (const char* ignored :
       {"near_clip", "far_clip", "shutter_open", "shutter_close", "focus_distance"})
    p.mark_used(ignored);
  for (pugi::xml_node sampler : p.children("sampler")) {
    Props s(c, sampler);
    // Every Mitsuba sampler (independent, stratified, multijitter, ldsampler, orthogonal)
    // only sets the sample count here; candela's own sampler decides where they go.
    render["spp"] = s.integer("sample_count", 4);
    if (s.has("seed")) render["seed"] = s.integer("seed", 0);
    s.mark_used("jitter");
    s.mark_used("strength");
    s.report_unused();
  }
  if (!render.contains("spp")) render["spp"] = 4;  // Mitsuba's default sampler: 4 samples
  p.report_unused();
}

// path.cpp: max_depth = 1 renders directly visible emitters only, 2 direct lighting, -1 no
// limit (the default). candela's max_depth counts bounces (docs/INTEGRATORS.md, "path"): 0 shows
// emitters only, 1 is direct lighting, -1 no limit. So candela = Mitsuba - 1, with -1 kept.
void convert_integrator(Context& c, pugi::xml_node integrator) {
  Props p(c, integrator);
  Json& render = c.out.document["render"];
  const std::string& type = p.type();
  if (type != "path" && type != "volpath" && type != "direct")
    c.fail(integrator, fmt::format("unknown integrator type '{}'; supported: path, volpath, "
                                   "direct",
                                   type));
  render["integrator"] = "path";
  if (type == "direct") {
    // direct.cpp: emitters seen directly plus one bounce of direct light = path max_depth 2.
    render["max_depth"] = 1;
    for (const char* ignored : {"emitter_samples", "bsdf_samples", "shading_samples"})
      if (p.has(ignored)) {
        p.mark_used(ignored);
        c.note(p.node(ignored),
               fmt::format("{}: candela's path samples each once per pass", ignored));
      }
  } else {
    const int depth = p.integer("max_depth", -1);
    if (depth == 0) c.fail(p.node("max_depth"), "max_depth 0 renders nothing (no light at all)");
    if (depth < -1) c.fail(p.node("max_depth"), "max_depth must be -1 or >= 1");
    render["max_depth"] = depth == -1 ? -1 : depth - 1;
    if (p.has("rr_depth")) {
      // Russian roulette changes the noise, not the expected image; same depth convention.
      const int rr = p.integer("rr_depth", 5);
      render["path"]["rr_depth"] = std::max(0, rr - 1);
    }
    if (type == "volpath") c.note(integrator, "volpath -> path: candela's importer reads no media");
  }
  if (p.boolean("hide_emitters", false))
    c.note(p.node("hide_emitters"), "hide_emitters is not supported: emitters stay visible");
  p.report_unused();
}

}  // namespace candela::mitsuba
