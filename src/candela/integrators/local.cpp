#include "candela/integrators/local.h"

#include "candela/core/log.h"
#include "candela/core/sampling.h"
#include "candela/materials/brdf.h"
#include "candela/integrators/opengl_lighting.h"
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

LocalSettings read_local_settings(const Scene& scene) {
  LocalSettings s;
  s.model = setting_string(scene, "local", "model") == "brdf" ? LocalSettings::Model::kBrdf
                                                               : LocalSettings::Model::kOpenGL;
  s.local_viewer = setting_bool(scene, "local", "local_viewer");
  s.two_sided = setting_bool(scene, "local", "two_sided");
  s.shadows = setting_bool(scene, "local", "shadows");
  s.clamp = s.model == LocalSettings::Model::kOpenGL && setting_bool(scene, "local", "clamp");
  return s;
}

void LocalIntegrator::prepare(const Scene& scene) {
  scene_ = &scene;
  settings_ = read_local_settings(scene);
  accel_ = std::make_unique<Accel>(scene);
  camera_ = std::make_unique<Camera>(scene.camera);
  lights_ = make_local_lights(scene);
  environment_ = Environment(scene);
  if (settings_.model == LocalSettings::Model::kBrdf && !is_black(scene.ambient))
    log_info("local: model brdf ignores the ambient term");
}

Color LocalIntegrator::shade(const Ray& ray, const std::optional<Hit>& hit,
                             uint64_t* rays_traced) const {
  if (!hit) return environment_.radiance(ray.direction);
  const Material& material = scene_->materials[hit->material];
  const bool brdf = settings_.model == LocalSettings::Model::kBrdf;
  // Two-sided lighting: a back face is shaded with the normal negated (spec section 2.14.1).
  // Physical materials are two-sided by definition (DESIGN.md section 2).
  const bool flip = !hit->front_face && (brdf || settings_.two_sided);
  const Vec3 n = flip ? -hit->n_shading : hit->n_shading;
  const Vec3 n_geo = hit->front_face ? hit->n_geo : -hit->n_geo;  // towards the eye
  const Vec3 wo = -ray.direction;
  const Vec3 v = brdf || settings_.local_viewer ? glm::normalize(camera_->position() - hit->p)
                                                : camera_->infinite_viewer_direction();
  const OpenGLCoefficients k = opengl_coefficients(material, hit->front_face);
  Color c = brdf ? k.emission : opengl_base_term(k, scene_->ambient);
  for (const LocalLight& light : lights_) {
    // The point standing for an emissive shape does not light that shape itself (a convex or
    // flat emitter cannot; DESIGN.md section 3).
    if (light.emitter_shape == hit->shape) continue;
    const LightGeometry g = light_geometry(light, hit->p);
    if (g.attenuation * g.spot == 0.0) continue;
    bool lit = true;
    if (settings_.shadows && glm::dot(n, g.to_light) > 0.0) {
      const Ray shadow = light.kind == LocalLight::Kind::kDirectional
                             ? spawn_ray(hit->p, n_geo, g.to_light)
                             : shadow_ray_to(hit->p, n_geo, light.position);
      lit = !accel_->occluded(shadow);
      ++*rays_traced;
    }
    if (brdf) {
      const double cos_i = glm::dot(n, g.to_light);
      if (lit && cos_i > 0.0)  // L_o = f_r E, E = I f(d) spot cos(theta_i)
        c += eval_brdf(material, wo, g.to_light, n) * light.diffuse *
             (g.attenuation * g.spot * cos_i);
    } else {
      c += opengl_light_term(k, light, g, n, v, lit);
    }
  }
  return settings_.clamp ? clamp01(c) : c;
}

void LocalIntegrator::render(Film& film, RenderControl& control) {
  const int width = film.width();
  const uint64_t seed = scene_->render.seed;
  const int spp = control.spp;
  run_tiled_passes(film.width(), film.height(), control, [&](const Tile& tile, int pass) {
    Ray rays[kTileSize * kTileSize];
    std::optional<Hit> hits[kTileSize * kTileSize];
    int n = 0;
    for (int y = tile.y0; y < tile.y1; ++y)
      for (int x = tile.x0; x < tile.x1; ++x) {
        // spp 1: exactly through the pixel centre (DESIGN.md section 2); otherwise correlated
        // multi-jittered samples, stratified within the pixel.
        Vec2 u(0.5);
        if (spp > 1)
          u = cmj_sample(static_cast<uint32_t>(pass), static_cast<uint32_t>(spp),
                         static_cast<uint32_t>(pixel_seed(seed, x, y, width)));
        rays[n++] = camera_->generate_ray(x + u.x, y + u.y, u);
      }
    accel_->intersect_coherent(std::span(rays, n), std::span(hits, n));
    uint64_t traced = n;
    int i = 0;
    for (int y = tile.y0; y < tile.y1; ++y)
      for (int x = tile.x0; x < tile.x1; ++x, ++i) film.add_sample(x, y, shade(rays[i], hits[i], &traced));
    control.rays_traced += traced;
  });
}

}  // namespace candela
