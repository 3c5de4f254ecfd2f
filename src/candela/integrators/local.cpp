#include "candela/integrators/local.h"

#include "candela/core/log.h"
#include "candela/render/render_loop.h"

namespace candela {

std::vector<SettingSpec> local_settings_schema() {
  return {
      choice_setting("model", "opengl", {"opengl", "brdf"},
                     "opengl: the OpenGL 2.1 equation (ambient, no pi, clamped); brdf: each "
                     "material's physical BRDF, no ambient, radiance units"),
      bool_setting("local_viewer", true,
                   "true: v = unit vector to the eye (GL_LIGHT_MODEL_LOCAL_VIEWER); false: "
                   "OpenGL's default infinite viewer, v = (0,0,1) in eye space (opengl model)"),
      bool_setting("two_sided", true,
                   "shade the side facing the eye (GL_LIGHT_MODEL_TWO_SIDE); false: back faces "
                   "keep the front normal, as OpenGL's default (opengl model)"),
      bool_setting("shadows", false, "cast shadow rays to every light (OpenGL has no shadows)"),
      bool_setting("clamp", true,
                   "clamp each channel to [0, 1] as OpenGL does (opengl model; brdf never "
                   "clamps)"),
  };
}

void LocalIntegrator::prepare(const Scene& scene) {
  const LocalSettings settings = read_local_settings(scene, "local");
  accel_ = std::make_unique<Accel>(scene);
  camera_ = std::make_unique<Camera>(scene.camera);
  shader_ = std::make_unique<LocalShader>(scene, *accel_, *camera_, settings, 1);
  seed_ = scene.render.seed;
  if (settings.model == LocalSettings::Model::kBrdf && !is_black(scene.ambient))
    log_info("local: model brdf ignores the ambient term");
}

Color LocalIntegrator::shade(const Ray& ray, const std::optional<Hit>& hit,
                             uint64_t* rays_traced) const {
  if (!hit) return shader_->background(ray.direction);
  const Color c = shader_->shade(ray, *hit, 0, rays_traced);
  return shader_->settings().clamp ? clamp01(c) : c;
}

void LocalIntegrator::render(Film& film, RenderControl& control) {
  const int width = film.width();
  const uint64_t seed = seed_;
  const int spp = control.spp;
  run_tiled_passes(film, control, [&](const Tile& tile, int pass) {
    Ray rays[kTileSize * kTileSize];
    std::optional<Hit> hits[kTileSize * kTileSize];
    int n = 0;
    for (int y = tile.y0; y < tile.y1; ++y)
      for (int x = tile.x0; x < tile.x1; ++x) {
        const Vec2 u = pixel_sample(seed, x, y, width, pass, spp);
        rays[n++] = camera_->generate_ray(x + u.x, y + u.y, u);
      }
    accel_->intersect_coherent(std::span(rays, n), std::span(hits, n));
    uint64_t traced = n;
    int i = 0;
    for (int y = tile.y0; y < tile.y1; ++y)
      for (int x = tile.x0; x < tile.x1; ++x, ++i)
        film.add_sample(x, y, shade(rays[i], hits[i], &traced));
    control.rays_traced += traced;
  });
}

}  // namespace candela
