#include "candela/photon/eye_path.h"

namespace candela {

std::optional<VisiblePoint> trace_to_visible_point(const Scene& scene, const Accel& accel,
                                                   const LightSampler& lights, Ray ray, Pcg32& rng,
                                                   int max_depth, Color* L, uint64_t* rays,
                                                   const EmissionCallback* on_emission) {
  Color beta(1.0);
  Vec3 prev_p = ray.origin;
  for (int depth = 0;; ++depth) {
    const std::optional<Hit> hit = accel.intersect(ray);
    ++*rays;
    if (!hit) {
      if (lights.has_environment()) {
        const Color le = beta * lights.environment_radiance(ray.direction);
        *L += le;
        if (on_emission) (*on_emission)(depth, le);
      }
      return std::nullopt;
    }
    const Material& material = scene.materials[hit->material];
    beta *= segment_transmittance(material, hit->front_face, glm::length(hit->p - prev_p));
    const Vec3 wo = -ray.direction;
    const Color le = beta * emitted_radiance(material, hit->n_geo, wo);
    *L += le;
    if (on_emission && !is_black(le)) (*on_emission)(depth, le);
    Bsdf bsdf(material, scene, hit->uv, hit->n_shading, hit->front_face);
    if (bsdf.is_black()) return std::nullopt;
    if (!bsdf.is_delta_only()) {
      VisiblePoint v{*hit, wo, hit->front_face ? hit->n_geo : -hit->n_geo, beta, bsdf, depth};
      return v;
    }
    if (depth >= max_depth) return std::nullopt;
    const double u_lobe = rng.next_float01();
    const Vec2 u(rng.next_float01(), rng.next_float01());
    const std::optional<BsdfSample> bs = bsdf.sample(wo, u_lobe, u);
    if (!bs || bs->pdf <= 0.0 || is_black(bs->f)) return std::nullopt;
    beta *= bs->f * (std::abs(glm::dot(bs->wi, hit->n_shading)) / bs->pdf);
    if (is_black(beta)) return std::nullopt;
    prev_p = hit->p;
    ray = spawn_ray(hit->p, hit->n_geo, bs->wi);
  }
}

BsdfLobes direct_lighting(const Accel& accel, const LightSampler& lights, const VisiblePoint& v,
                          Pcg32& rng, uint64_t* rays) {
  const double u_pick = rng.next_float01();
  const Vec2 u(rng.next_float01(), rng.next_float01());
  const std::optional<LightSample> ls = lights.sample(v.hit.p, u_pick, u, v.n_side);
  if (!ls || !(ls->pdf > 0.0) || is_black(ls->li)) return {};
  const Color f_bsdf = v.bsdf->eval(v.wo, ls->wi);
  if (is_black(f_bsdf)) return {};
  const Ray shadow = ls->infinite ? spawn_ray(v.hit.p, v.hit.n_geo, ls->wi)
                                  : shadow_ray_to(v.hit.p, v.hit.n_geo, ls->p_light);
  ++*rays;
  if (accel.occluded(shadow)) return {};
  const Color scale = ls->li * (std::abs(glm::dot(ls->wi, v.hit.n_shading)) / ls->pdf);
  const BsdfLobes lobes = lobes_of(*v.bsdf, v.wo, ls->wi, f_bsdf);
  return {lobes.diffuse * scale, lobes.glossy * scale};
}

}  // namespace candela
