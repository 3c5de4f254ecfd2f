// Tungsten cameras (src/core/cameras/Camera.cpp, PinholeCamera.cpp, ThinlensCamera.cpp) and
// integrator settings (src/core/integrators/TraceSettings.hpp, path_tracer/PathTracer.cpp).
#include "candela/scene/importers/tungsten/tungsten_camera.h"

#include <cmath>

#include <fmt/format.h>

#include "candela/scene/importers/tungsten/tungsten_transform.h"

namespace candela::tungsten {

using scene_json::child_pointer;

double vertical_fov_degrees(double horizontal_degrees, int width, int height) {
  const double half = 0.5 * horizontal_degrees * kPi / 180.0;
  return 2.0 * std::atan(std::tan(half) * height / width) * 180.0 / kPi;
}

Json convert_camera(const std::optional<Node>& camera, Context& context) {
  int width = 1000, height = 563;
  double fov = 60.0;
  Mat4 m(1.0);
  Json out = {{"type", "perspective"}};
  if (camera) {
    camera->expect_object();
    const std::string type = camera->required("type").choice(
        {"pinhole", "thinlens", "equirectangular", "cubemap"}, "camera type");
    if (type != "pinhole" && type != "thinlens")
      camera->child("type").fail("camera type '" + type +
                                 "' is not supported; supported: pinhole, thinlens");
    context.note_unknown_keys(
        *camera,
        {"name", "type", "tonemap", "resolution", "reconstruction_filter", "transform", "fov",
         "medium", "focus_distance", "aperture_size", "cateye", "focus_pivot", "aperture"});
    if (const auto r = camera->optional("resolution")) {
      // JsonPtr::get(Vec2u): a number is both width and height.
      if (r->json().is_number()) {
        width = height = static_cast<int>(r->integer(1, 65536));
      } else {
        if (r->expect_array("a resolution [width, height]") != 2)
          r->fail_expected("a resolution [width, height]");
        width = static_cast<int>(r->at(0).integer(1, 65536));
        height = static_cast<int>(r->at(1).integer(1, 65536));
      }
    }
    fov = camera->number_or("fov", 60.0, scene_json::open(0.0, 180.0));
    if (const auto t = camera->optional("transform")) m = read_transform(*t, context);
    if (type == "thinlens") {
      // ThinlensCamera.cpp: lens positions (2 xi - 1) aperture_size on a disk texture, i.e. a
      // lens of radius aperture_size (default 0.001); the plane z = focus_distance (default 1)
      // in camera space is in focus.
      out["lens_radius"] = camera->number_or("aperture_size", 0.001, scene_json::at_least(0.0));
      out["focus_distance"] =
          camera->number_or("focus_distance", 1.0, scene_json::greater_than(0.0));
      for (const char* key : {"cateye", "focus_pivot", "aperture"})
        if (camera->has(key))
          context.note(child_pointer(camera->pointer(), key),
                       "thin-lens option not supported (a round aperture without cat's eye)");
    }
    const std::string filter = camera->has("reconstruction_filter")
                                   ? camera->child("reconstruction_filter").string()
                                   : "tent";  // ReconstructionFilter's default
    if (filter != "box")
      context.note(camera->pointer(),
                   "reconstruction filter '" + filter +
                       "': candela averages samples inside each pixel (a box filter), so edges "
                       "are slightly sharper than Tungsten's");
    if (camera->has("tonemap") && camera->child("tonemap").string() != "linear")
      context.note(child_pointer(camera->pointer(), "tonemap"),
                   "the tonemap affects only Tungsten's LDR output; candela writes linear "
                   "radiance (EXR) or sRGB-encoded clamped PNG");
    if (camera->has("medium"))
      context.note(child_pointer(camera->pointer(), "medium"),
                   "participating media are not supported yet; the camera medium is ignored");
  }
  m = context.world * m;
  // Camera::fromJson: position = translation, view direction = the z column, up = the y
  // column; it then negates the x column, so image x runs along -x = z x y for Tungsten's
  // right-handed frames (JsonPtr::get(Mat4f) makes x = y x z): candela's right = forward x up.
  const Vec3 pos(m[3]), x(m[0]), up(m[1]), fwd(m[2]);
  if (fwd == Vec3(0.0) || up == Vec3(0.0))
    camera->child("transform").fail("the camera transform has a zero axis");
  if (glm::dot(-x, glm::cross(fwd, up)) < 0.0)
    context.note(camera ? camera->pointer() : "",
                 "the camera transform is left-handed: "
                 "Tungsten's image is mirrored; candela's is not");
  out["position"] = json_vec3(pos);
  out["look_at"] = json_vec3(pos + glm::normalize(fwd));
  out["up"] = json_vec3(glm::normalize(up));
  out["fov"] = vertical_fov_degrees(fov, width, height);
  out["resolution"] = Json::array({width, height});
  return out;
}

Json convert_render_settings(const std::optional<Node>& integrator,
                             const std::optional<Node>& renderer, Context& context) {
  Json render = {{"integrator", "path"}};
  int max_bounces = 64;  // TraceSettings' default
  if (integrator) {
    integrator->expect_object();
    const std::vector<std::string> types = {"path_tracer",
                                            "light_tracer",
                                            "photon_map",
                                            "progressive_photon_map",
                                            "bidirectional_path_tracer",
                                            "kelemen_mlt",
                                            "multiplexed_mlt",
                                            "reversible_jump_mlt"};
    const std::string type = integrator->required("type").choice(types, "integrator type");
    if (type == "photon_map")
      render["integrator"] = "photon";
    else if (type == "progressive_photon_map")
      render["integrator"] = "sppm";
    else if (type != "path_tracer")
      context.note(child_pointer(integrator->pointer(), "type"),
                   "integrator '" + type +
                       "' rendered with candela's 'path' (same image, "
                       "different noise)");
    if (const auto b = integrator->optional("max_bounces"))
      max_bounces = static_cast<int>(b->integer(0, 1 << 30));
    if (integrator->has("min_bounces") && integrator->child("min_bounces").integer(0) > 0)
      context.note(child_pointer(integrator->pointer(), "min_bounces"),
                   "min_bounces ignored: candela keeps the short paths too");
    if (!integrator->boolean_or("enable_two_sided_shading", true))
      context.note(child_pointer(integrator->pointer(), "enable_two_sided_shading"),
                   "false ignored: candela's reflection is always two-sided");
    if (!integrator->boolean_or("enable_light_sampling", true))
      context.note(child_pointer(integrator->pointer(), "enable_light_sampling"),
                   "false ignored: candela's path tracer always samples lights (same image)");
    // enable_volume_light_sampling, enable_consistency_checks, low_order_scattering and
    // include_surfaces are volume settings and debugging switches: no effect on a surface render.
  }
  // PathTracer::traceSample counts path segments: the camera ray's hit is bounce 0 and a path
  // reaches an emitter at bounce b < max_bounces after b scattering events (next-event
  // estimation at bounce b only if b < max_bounces - 1). Candela's max_depth counts scattering
  // events (0 = emitters only, 1 = direct light; docs/INTEGRATORS.md), so
  // max_depth = max_bounces - 1.
  if (max_bounces < 1) {
    context.note(integrator ? child_pointer(integrator->pointer(), "max_bounces") : "",
                 "max_bounces 0 renders black in Tungsten; candela shows emitters (max_depth 0)");
    max_bounces = 1;
  }
  render["max_depth"] = max_bounces - 1;
  int spp = 32;  // RendererSettings' default
  if (renderer) {
    renderer->expect_object();
    if (const auto s = renderer->optional("spp")) spp = static_cast<int>(s->integer(1, 1 << 30));
  }
  render["spp"] = spp;
  render["seed"] = 0;
  return render;
}

}  // namespace candela::tungsten
