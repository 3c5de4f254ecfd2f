#include "candela/gl/gl_integrator.h"

#include "candela/camera/camera.h"
#include "candela/core/log.h"
#include "candela/core/sampling.h"
#include "candela/gl/gl_api.h"
#include "candela/gl/gl_radiosity.h"
#include "candela/gl/headless_context.h"
#include "candela/lights/environment.h"
#include "candela/media/subsurface_support.h"
#include "candela/render/pixel_driver.h"

namespace candela {

GlIntegrator::GlIntegrator() = default;
GlIntegrator::~GlIntegrator() = default;

void GlIntegrator::prepare(const Scene& scene) {
  scene_ = &scene;
  settings_ = read_gl_settings(scene);
  if (!scene.media.empty())
    log_warning(
        "gl: participating media (`media`, `medium`) are ignored: OpenGL draws surfaces only "
        "(`fog` is OpenGL's fog)");
  if (settings_.radiosity != "off") {
    radiosity_ = std::make_unique<RadiosityIntegrator>();
    radiosity_->prepare(scene);
    return;
  }
  note_subsurface_as_diffuse(scene, "gl");
  // OpenGL guarantees at least 8 lights (GL 2.1 table 6.46); render() checks the real limit.
  check_gl_lights(scene, make_local_lights(scene), 8);
  if (!settings_.per_pixel) {
    const auto above = materials_above_shininess(scene, kGlMaxShininess);
    if (!above.empty())
      log_warning(
          "gl: fixed-function OpenGL limits GL_SHININESS to 128 (OpenGL 2.1 section 2.14.2); "
          "drawing {} with 128 (--gl-per-pixel uses the exact exponent)",
          fmt::join(above, ", "));
  }
  if (scene.camera.lens_radius > 0.0)
    log_warning("gl: OpenGL renders a pinhole camera; its thin lens is ignored");
}

void GlIntegrator::render(Film& film, RenderControl& control) {
  const Scene& scene = *scene_;
  const int w = film.width(), h = film.height();
  HeadlessGlContext context(
      w, h, radiosity_ ? HeadlessGlContext::Format::kRgba32f : HeadlessGlContext::Format::kRgba8);
  log_info("gl: {}", current_gl_description());
  std::unique_ptr<GlSceneRenderer> lit;
  std::unique_ptr<GlRadiosityGeometry> patches;
  if (radiosity_)
    patches = std::make_unique<GlRadiosityGeometry>(*radiosity_, settings_.radiosity == "smooth");
  else
    lit = std::make_unique<GlSceneRenderer>(scene, settings_);

  const Bounds3 bounds = scene_bounds(scene);
  const Camera camera(scene.camera);
  const Environment environment(scene);
  control.samples_total = static_cast<uint64_t>(w) * h * control.spp;
  // One frame per sample: the centre for spp 1 (as `local`), else stratified offsets shared by
  // every pixel (correlated multi-jitter, Kensler 2013).
  const int first = static_cast<int>(film.sample_count(0, 0));
  uint64_t invalid = 0;
  for (int pass = first; pass < control.spp && !control.cancel && !control.out_of_time(); ++pass) {
    const Vec2 offset = control.spp == 1 ? Vec2(0.5)
                                         : cmj_sample(static_cast<uint32_t>(pass),
                                                      static_cast<uint32_t>(control.spp),
                                                      static_cast<uint32_t>(scene.render.seed));
    const GlView view = make_gl_view(scene.camera, bounds, offset);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (lit)
      lit->draw(view);
    else
      patches->draw(view);
    check_gl_error("drawing the scene");
    const std::vector<float> rgba = context.read_rgba();
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const float* p = &rgba[(static_cast<size_t>(y) * w + x) * 4];
        // Alpha is the material's diffuse alpha, 1, wherever a surface was drawn.
        const Color c =
            p[3] > 0.5f
                ? Color(p[0], p[1], p[2])
                : environment.radiance(camera.generate_ray(x + offset.x, y + offset.y).direction);
        // The bad-sample policy of the CPU integrators (render/pixel_driver.h): a NaN,
        // infinite, negative or huge value from the framebuffer is counted and written as black.
        const bool ok = valid_sample(c);
        invalid += !ok;
        film.add_sample(x, y, ok ? c : Color(0.0));
      }
    control.samples_done += static_cast<uint64_t>(w) * h;
  }
  report_invalid_samples("gl", invalid);
}

}  // namespace candela
