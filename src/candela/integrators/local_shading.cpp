#include "candela/integrators/local_shading.h"

#include "candela/core/sampling.h"
#include "candela/integrators/opengl_lighting.h"
#include "candela/integrators/settings_schema.h"
#include "candela/materials/brdf.h"

namespace candela {

LocalSettings read_local_settings(const Scene& scene, const std::string& integrator) {
  LocalSettings s;
  s.model = setting_string(scene, integrator, "model") == "brdf" ? LocalSettings::Model::kBrdf
                                                                 : LocalSettings::Model::kOpenGL;
  s.local_viewer = setting_bool(scene, integrator, "local_viewer");
  s.two_sided = setting_bool(scene, integrator, "two_sided");
  s.shadows = setting_bool(scene, integrator, "shadows");
  s.clamp = s.model == LocalSettings::Model::kOpenGL && setting_bool(scene, integrator, "clamp");
  return s;
}

LocalShader::LocalShader(const Scene& scene, const Accel& accel, const Camera& camera,
                         const LocalSettings& settings, int area_samples)
    : scene_(scene),
      accel_(accel),
      camera_(camera),
      settings_(settings),
      area_samples_(area_samples),
      environment_(scene),
      regions_(scene) {
  lights_ = make_local_lights(scene);
  if (area_samples_ > 1) {
    std::erase_if(lights_, [](const LocalLight& l) { return l.emitter_shape >= 0; });
    emitters_ = make_emitters(scene);
  }
}

Vec3 LocalShader::facing_normal(const Hit& hit) const {
  // Two-sided lighting: a back face is shaded with the normal negated (spec section 2.14.1).
  // Physical materials are two-sided by definition (DESIGN.md section 2).
  const bool flip =
      !hit.front_face && (settings_.model == LocalSettings::Model::kBrdf || settings_.two_sided);
  return flip ? -hit.n_shading : hit.n_shading;
}

Color LocalShader::light_term(const Material& material, const OpenGLCoefficients& k,
                              const LocalLight& light, const Hit& hit, const Vec3& n,
                              const Vec3& n_toward_eye, const Vec3& wo, const Vec3& v,
                              int record_id, uint64_t* rays_traced,
                              std::vector<ShadowRayRecord>* shadow_log, LocalTerms* terms,
                              int medium, Pcg32* rng) const {
  const LightGeometry g = light_geometry(light, hit.p);
  if (g.attenuation * g.spot == 0.0) return Color(0.0);
  bool lit = true;
  Color tr(1.0);  // transmittance of participating media from the light (set_media)
  const bool directional = light.kind == LocalLight::Kind::kDirectional;
  const bool in_media = media_ && !media_->empty();
  if (settings_.shadows && glm::dot(n, g.to_light) > 0.0) {
    const Ray shadow = directional ? spawn_ray(hit.p, n_toward_eye, g.to_light)
                                   : shadow_ray_to(hit.p, n_toward_eye, light.position);
    if (in_media) {
      tr = media_->shadow_transmittance(hit.p, n_toward_eye,
                                        directional ? g.to_light : light.position, directional,
                                        medium, *rng, rays_traced);
      lit = !is_black(tr);
    } else {
      lit = !accel_.occluded(shadow);
      ++*rays_traced;
    }
    if (shadow_log)
      shadow_log->push_back(
          ShadowRayRecord{record_id, directional ? hit.p + g.to_light : light.position, !lit});
  } else if (in_media && glm::dot(n, g.to_light) > 0.0) {
    // No shadow rays: the point's own medium along the straight segment to the light.
    if (const PreparedMedium* m = media_->medium(medium))
      tr = m->transmittance(spawn_ray(hit.p, n_toward_eye, g.to_light),
                            directional ? kInfinity : g.distance, *rng);
  }
  if (tr != Color(1.0) && lit) {
    // Attenuated by a medium: the light's diffuse and specular parts scaled by tr.
    if (settings_.model == LocalSettings::Model::kOpenGL) {
      const OpenGLLightParts p = opengl_light_parts(k, light, g, n, v, true);
      if (terms) {
        terms->diffuse += p.scale * (p.ambient + tr * p.diffuse);
        terms->glossy += p.scale * tr * p.specular;
      }
      return p.scale * (p.ambient + tr * (p.diffuse + p.specular));
    }
  }
  if (settings_.model == LocalSettings::Model::kOpenGL) {
    if (terms) {
      const OpenGLLightParts p = opengl_light_parts(k, light, g, n, v, lit);
      terms->diffuse += p.scale * (p.ambient + p.diffuse);
      terms->glossy += p.scale * p.specular;
    }
    return opengl_light_term(k, light, g, n, v, lit);
  }
  const double cos_i = glm::dot(n, g.to_light);
  if (!lit || cos_i <= 0.0) return Color(0.0);
  // L_o = f_r E with E = I f(d) spot cos(theta_i).
  const Color e = tr * light.diffuse * (g.attenuation * g.spot * cos_i);
  if (terms) {
    const BsdfLobes lobes = eval_brdf_lobes(material, scene_, hit.uv, wo, g.to_light, n);
    terms->diffuse += lobes.diffuse * e;
    terms->glossy += lobes.glossy * e;
  }
  return eval_brdf(material, scene_, hit.uv, wo, g.to_light, n) * light.diffuse *
         (g.attenuation * g.spot * cos_i) * tr;
}

Color LocalShader::shade(const Ray& ray, const Hit& hit, uint32_t pattern, uint64_t* rays_traced,
                         std::vector<ShadowRayRecord>* shadow_log, bool secondary,
                         LocalTerms* terms, int medium) const {
  const Material& material = scene_.materials[hit.material];
  const bool brdf = settings_.model == LocalSettings::Model::kBrdf;
  const Vec3 n = facing_normal(hit);
  const Vec3 n_toward_eye = hit.n_side();
  const Vec3 wo = -ray.direction;
  const Vec3 v = secondary                        ? wo
                 : brdf || settings_.local_viewer ? glm::normalize(camera_.position() - hit.p)
                                                  : camera_.infinite_viewer_direction();
  const OpenGLCoefficients k = opengl_coefficients(material, scene_, hit.uv, hit.front_face);
  Color c = brdf ? k.emission : opengl_base_term(k, scene_.ambient);
  if (terms) {
    *terms = LocalTerms{};
    terms->emission = k.emission;
    if (!brdf) terms->diffuse = k.ambient * scene_.ambient;
  }
  // A surface with no local response (a mirror or glass: k_a = k_d = k_s = 0, or a delta BRDF)
  // needs no light terms and no shadow rays.
  const bool responds = brdf
                            ? !is_perfectly_specular(material)
                            : !(is_black(k.ambient) && is_black(k.diffuse) && is_black(k.specular));
  if (!responds) return c;
  // Ratio tracking through grid media (set_media) draws from this; unused otherwise.
  Pcg32 rng(pattern, static_cast<uint64_t>(hit.primitive) + 1);
  for (size_t i = 0; i < lights_.size(); ++i) {
    // The point standing for an emitter does not light the emitter itself (a convex or flat
    // emitter cannot; DESIGN.md section 3), but it lights the other faces of its shape.
    if (regions_.is_own(lights_[i], hit.shape, hit.primitive)) continue;
    c += light_term(material, k, lights_[i], hit, n, n_toward_eye, wo, v, static_cast<int>(i),
                    rays_traced, shadow_log, terms, medium, &rng);
  }
  for (size_t e = 0; e < emitters_.size(); ++e) {
    const Emitter& emitter = emitters_[e];
    const int hit_region =
        emitter.shape == hit.shape ? regions_.region(hit.shape, hit.primitive) : -1;
    const uint32_t n_samples = static_cast<uint32_t>(area_samples_);
    const auto emitter_pattern = static_cast<uint32_t>(pattern * 0x9e3779b9u + e * 0x85ebca6bu);
    for (uint32_t s = 0; s < n_samples; ++s) {
      const EmitterSample y = sample_emitter(emitter, cmj_sample(s, n_samples, emitter_pattern));
      // A sample on the hit's own emitter region does not light it (as for the lights above).
      if (hit_region >= 0 && regions_.region(emitter.shape, y.primitive) == hit_region) continue;
      // A point light at y of intensity L_e (A/N) cos(theta_y): a spot with cutoff 90 and
      // exponent 1 along the emitter's normal on the side facing the shading point.
      const bool facing = glm::dot(hit.p - y.p, y.n) > 0.0;
      if (!facing && !emitter.two_sided) continue;
      const LocalLight l =
          spot_emitter(y.p, facing ? y.n : -y.n, emitter.radiance * (emitter.area / n_samples),
                       emitter.shape, regions_.region(emitter.shape, y.primitive));
      c += light_term(material, k, l, hit, n, n_toward_eye, wo, v, -1 - static_cast<int>(e),
                      rays_traced, shadow_log, terms, medium, &rng);
    }
  }
  return c;
}

}  // namespace candela
