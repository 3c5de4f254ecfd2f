#include "candela/gl/gl_renderer.h"

#include <fmt/format.h>

#include "candela/core/log.h"
#include "candela/gl/gl_api.h"
#include "candela/gl/gl_fog.h"
#include "candela/gl/headless_context.h"
#include "candela/gl/per_fragment_shader.h"

namespace candela {

GlSettings read_gl_settings(const Scene& scene) {
  GlSettings s;
  s.tessellation = static_cast<int>(setting_number(scene, "gl", "tessellation"));
  s.per_pixel = setting_bool(scene, "gl", "per_pixel");
  const auto inherited = [&](const char* key) {
    return setting_given(scene, "gl", key) ? setting_bool(scene, "gl", key)
                                           : setting_bool(scene, "local", key);
  };
  s.model.ambient = scene.ambient;
  s.model.local_viewer = inherited("local_viewer");
  s.model.two_sided = inherited("two_sided");
  s.radiosity = setting_string(scene, "gl", "radiosity");
  return s;
}

GlSceneRenderer::GlSceneRenderer(const Scene& scene, const GlSettings& settings)
    : scene_(scene), settings_(settings), lights_(make_local_lights(scene)) {
  GLint max_lights = 8;
  glGetIntegerv(GL_MAX_LIGHTS, &max_lights);
  check_gl_lights(scene, lights_, max_lights);
  rebuild_geometry();
  program_ = std::make_unique<GlProgram>(
      per_fragment_vertex_source(),
      per_fragment_fragment_source(static_cast<int>(lights_.size()), settings_.model.local_viewer,
                                   settings_.model.two_sided, fog_glsl(scene.fog)));
  check_gl_error("building the scene's geometry and shaders");
}

void GlSceneRenderer::rebuild_geometry() {
  // The per-fragment program reads the exact shininess from an attribute; only the
  // fixed-function glMaterial needs the clamp.
  geometry_.reset();
  geometry_ =
      std::make_unique<GlGeometry>(scene_, lights_, settings_.tessellation, kGlMaxShininess);
}

void GlSceneRenderer::draw(const GlView& view) const {
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  glShadeModel(GL_SMOOTH);
  glEnable(GL_LIGHTING);
  // The modelview is rigid (gluLookAt), so normals stay unit; GL_NORMALIZE guards scaled
  // transforms of the viewer.
  glEnable(GL_NORMALIZE);
  load_gl_view(view);
  load_gl_lights(lights_, view.view, settings_.model);
  load_gl_fog(scene_.fog);  // the per-fragment program reads the same state (gl_Fog)
  if (settings_.per_pixel) glUseProgram(program_->id());
  geometry_->draw();
  glUseProgram(0);
  unload_gl_fog(scene_.fog);
  glDisable(GL_LIGHTING);
}

}  // namespace candela
