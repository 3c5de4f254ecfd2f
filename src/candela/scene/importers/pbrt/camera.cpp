// Camera, Film, Sampler and Integrator -> candela's "camera" and "render" (pbrt-v4
// src/pbrt/cameras.cpp, film.cpp, samplers.cpp, integrators.cpp).
#include <cmath>

#include "candela/core/error.h"
#include "candela/core/log.h"
#include "candela/scene/importers/pbrt/context.h"
#include "candela/scene/transform.h"

namespace candela::pbrt {

namespace {

std::string type_of(const std::string& tagged) {
  return tagged.substr(0, tagged.find('@'));
}
std::string where_of(const std::string& tagged, const std::string& fallback) {
  const size_t at = tagged.find('@');
  return at == std::string::npos ? fallback : tagged.substr(at + 1);
}

}  // namespace

void write_camera(Context& ctx) {
  Json& doc = ctx.document();
  const std::string& cam_where = ctx.camera.where.empty() ? ctx.main_file : ctx.camera.where;

  // Film (film.cpp RGBFilm / FilmBase): xresolution 1280, yresolution 720 by default.
  int width = 1280, height = 720;
  if (ctx.film) {
    const std::string where = where_of(ctx.film_where, ctx.main_file);
    width = ctx.film->get_int("xresolution", width);
    height = ctx.film->get_int("yresolution", height);
    if (width < 1 || height < 1 || width > 65536 || height > 65536)
      throw InputError(where + ": Film: expected a resolution in [1, 65536], found " +
                       std::to_string(width) + " x " + std::to_string(height));
    const std::string file = ctx.film->get_string("filename", "");
    if (!file.empty())
      ctx.note(where, "Film \"filename\" \"" + file + "\"",
               "candela writes the file given with -o instead");
    if (type_of(ctx.film_where) != "rgb")
      ctx.note(where, "Film \"" + type_of(ctx.film_where) + "\"",
               "rendered as an RGB film (candela's only film)");
    ctx.report_unused(*ctx.film, "Film");
  }

  // pbrt-v4 cameras.cpp CameraBase: camera space has +x to the image's right, +y up, +z forward.
  const Mat4 world_from_camera = glm::inverse(ctx.camera.camera_from_world);
  const Mat3 linear(world_from_camera);
  ctx.mirror = glm::determinant(linear) > 0.0;  // see context.h
  if (ctx.mirror)
    log_info(
        "{}: the world is written mirrored (x -> -x) so that candela's right-handed camera "
        "sees pbrt's image (exact)",
        ctx.main_file);
  if (!similarity_scale(world_from_camera, 1e-6))
    ctx.note(cam_where, "Camera transform",
             "has a non-uniform scale or shear; candela's camera keeps only its position and "
             "orientation");
  const Vec3 eye = ctx.point_to_candela(Vec3(world_from_camera * Vec4(0, 0, 0, 1)));
  const Vec3 dir = glm::normalize(ctx.vector_to_candela(linear * Vec3(0, 0, 1)));
  const Vec3 up = glm::normalize(ctx.vector_to_candela(linear * Vec3(0, 1, 0)));

  Json camera = Json::object();
  const std::string type = ctx.camera.type;
  const ParamList params = ctx.camera.params.value_or(ParamList({}, ctx.main_file));
  if (type != "perspective" && type != "orthographic")
    throw InputError(cam_where + ": Camera \"" + type +
                     "\": unsupported camera type; supported: perspective, orthographic");
  const double shorter_to_vertical = width >= height ? 1.0 : static_cast<double>(height) / width;
  double focus = 0.0;
  camera["type"] = type;
  if (type == "perspective") {
    // pbrt-v4 PerspectiveCamera::Create: "fov" (default 90) spans the screen window [-1, 1]
    // along the SHORTER image axis; candela's fov is vertical.
    const double fov = params.get_float("fov", 90.0);
    if (!(fov > 0 && fov < 180))
      throw InputError(cam_where + ": Camera: expected \"float fov\" in (0, 180), found " +
                       num(fov));
    const double half = std::tan(fov * kPi / 360.0) * shorter_to_vertical;
    const double lens = params.get_float("lensradius", 0.0);
    focus = params.get_float("focaldistance", 1e6);
    camera["fov"] = 2.0 * std::atan(half) * 180.0 / kPi;
    if (lens > 0) {
      camera["lens_radius"] = lens;
      camera["focus_distance"] = focus;
    }
  } else {
    // OrthographicCamera: the screen window [-1, 1] on the shorter axis, in camera units.
    camera["height"] = 2.0 * shorter_to_vertical;
    if (params.get_float("lensradius", 0.0) > 0)
      ctx.note(cam_where, "Camera \"orthographic\" \"lensradius\"", "ignored (no thin lens)");
  }
  if (params.has("screenwindow"))
    ctx.note(cam_where, "Camera \"screenwindow\"", "ignored: the default window is used");
  if (ctx.camera.params) ctx.report_unused(params, "Camera \"" + type + "\"");
  camera["position"] = vec3_json(eye);
  camera["look_at"] = vec3_json(eye + dir * (focus > 0 && focus < 1e5 ? focus : 1.0));
  camera["up"] = vec3_json(up);
  camera["resolution"] = {width, height};
  doc["camera"] = camera;

  // Sampler: "pixelsamples" (16 by default in pbrt-v4 samplers.cpp) -> render.spp.
  Json render = {{"integrator", "path"}};
  int spp = 16;
  if (ctx.sampler) {
    spp = ctx.sampler->get_int("pixelsamples", spp);
    if (spp < 1)
      throw InputError(where_of(ctx.sampler_where, ctx.main_file) +
                       ": Sampler: expected \"integer pixelsamples\" >= 1");
    ctx.report_unused(*ctx.sampler, "Sampler \"" + type_of(ctx.sampler_where) + "\"");
  }
  render["spp"] = spp;
  // Integrator: "maxdepth" (5 by default) counts bounces as candela's max_depth does (0: only
  // emitters, 1: direct lighting).
  int max_depth = 5;
  std::string integrator = "volpath";
  if (ctx.integrator) {
    integrator = type_of(ctx.integrator_where);
    max_depth = ctx.integrator->get_int("maxdepth", max_depth);
    ctx.report_unused(*ctx.integrator, "Integrator \"" + integrator + "\"");
  }
  if (integrator == "sppm") render["integrator"] = "sppm";
  if (integrator != "path" && integrator != "volpath" && integrator != "sppm")
    ctx.note(where_of(ctx.integrator_where, ctx.main_file), "Integrator \"" + integrator + "\"",
             "rendered with candela's 'path' (choose another with -i)");
  render["max_depth"] = max_depth < 0 ? -1 : max_depth;
  render["seed"] = 0;
  doc["render"] = render;
}

}  // namespace candela::pbrt
