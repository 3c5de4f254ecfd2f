#include "candela/radiosity/display.h"

#include <cmath>
#include <unordered_map>

#include "candela/core/sampling.h"
#include "candela/materials/opengl_coefficients.h"

namespace candela {

namespace {

struct VertexKey {
  long long x, y, z;
  int group;  // shape * 2 + side
  bool operator==(const VertexKey&) const = default;
};
struct VertexKeyHash {
  size_t operator()(const VertexKey& k) const {
    return static_cast<size_t>(
        hash_combine(hash_combine(static_cast<uint64_t>(k.x), static_cast<uint64_t>(k.y)),
                     hash_combine(static_cast<uint64_t>(k.z), static_cast<uint64_t>(k.group))));
  }
};

}  // namespace

RadiosityDisplay::RadiosityDisplay(const PatchMesh& mesh, const Accel& accel,
                                   std::span<const Color> leaf_radiosity,
                                   const DirectLights& lights, const EmitterSampler& emitters)
    : mesh_(mesh), accel_(accel), lights_(lights), emitters_(emitters) {
  const size_t n = mesh.leaves().size();
  reflected_.resize(n);
  for (size_t i = 0; i < n; ++i)
    reflected_[i] = leaf_radiosity[i] - mesh.exitance()[static_cast<size_t>(mesh.leaves()[i])];

  // Shared vertices: corners at the same position (to 1e-7 of the scene size) on the same shape
  // and side, with normals within 45 degrees.
  double extent = 0.0;
  for (int leaf : mesh.leaves())
    extent = std::max(extent, max_component(glm::abs(mesh.element(leaf).origin)));
  const double q = 1e-7 * std::max(extent, 1e-30);
  std::unordered_map<VertexKey, std::vector<int>, VertexKeyHash> index;
  std::vector<Vec3> vertex_normal;
  corners_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const Element& e = mesh.element(mesh.leaves()[i]);
    const Surface& s = mesh.surfaces()[static_cast<size_t>(e.surface)];
    const auto c = e.corners();
    for (int k = 0; k < 4; ++k) {
      if (k >= e.corner_count()) {
        corners_[i][static_cast<size_t>(k)] = -1;
        continue;
      }
      const Vec3& p = c[static_cast<size_t>(k)];
      const VertexKey key{std::llround(p.x / q), std::llround(p.y / q), std::llround(p.z / q),
                          s.shape * 2 + (s.back ? 1 : 0)};
      std::vector<int>& ids = index[key];
      int id = -1;
      for (int v : ids)
        if (glm::dot(vertex_normal[static_cast<size_t>(v)], e.normal) > 0.7071) id = v;
      if (id < 0) {
        id = static_cast<int>(vertex_value_.size());
        ids.push_back(id);
        vertex_value_.push_back(Color(0.0));
        vertex_normal.push_back(e.normal);
      }
      corners_[i][static_cast<size_t>(k)] = id;
    }
  }
  vertex_value_ = vertex_values(reflected_, {});
}

std::vector<Color> RadiosityDisplay::vertex_values(std::span<const Color> leaf_values,
                                                   std::span<const double> weight) const {
  size_t vertices = 0;
  for (const auto& c : corners_)
    for (int v : c) vertices = std::max(vertices, static_cast<size_t>(v + 1));
  std::vector<Color> value(vertices, Color(0.0)), plain(vertices, Color(0.0));
  std::vector<double> w(vertices, 0.0), plain_w(vertices, 0.0);
  for (size_t i = 0; i < corners_.size(); ++i) {
    const double a = mesh_.element(mesh_.leaves()[i]).area;
    const double wi = weight.empty() ? a : a * weight[i];
    for (int v : corners_[i]) {
      if (v < 0) continue;
      value[static_cast<size_t>(v)] += wi * leaf_values[i];
      w[static_cast<size_t>(v)] += wi;
      plain[static_cast<size_t>(v)] += a * leaf_values[i];
      plain_w[static_cast<size_t>(v)] += a;
    }
  }
  // A vertex whose patches are all covered (never seen) keeps the plain area mean.
  for (size_t v = 0; v < vertices; ++v)
    value[v] = w[v] > 0.0 ? value[v] / w[v] : (plain_w[v] > 0.0 ? plain[v] / plain_w[v] : value[v]);
  return value;
}

uint64_t RadiosityDisplay::prepare_two_pass(int rays, uint64_t seed,
                                            std::span<const Color> first_bounce) {
  field_ = gather_indirect_field(mesh_, accel_, lights_, emitters_, reflected_, first_bounce, rays,
                                 seed);
  // Vertex value: the mean of the uncovered near-corner estimates at it (all of them where
  // none is uncovered: a vertex never seen). Scenes whose closed objects face inwards would look
  // covered everywhere: then no point is left out.
  const bool trust = 2 * field_.covered_leaves <= static_cast<int>(reflected_.size());
  const size_t vertices = vertex_value_.size();
  vertex_patches_.assign(vertices, Color(0.0));
  vertex_env_.assign(vertices, Color(0.0));
  std::vector<Color> all_p(vertices, Color(0.0)), all_e(vertices, Color(0.0));
  std::vector<double> w(vertices, 0.0), all_w(vertices, 0.0);
  for (size_t i = 0; i < corners_.size(); ++i)
    for (size_t k = 0; k < 4; ++k) {
      const int v = corners_[i][k];
      if (v < 0) continue;
      const size_t vi = static_cast<size_t>(v), slot = 4 * i + k;
      const double wk = trust ? field_.uncovered[slot] : 1.0;
      vertex_patches_[vi] += wk * field_.from_patches[slot];
      vertex_env_[vi] += wk * field_.environment[slot];
      w[vi] += wk;
      all_p[vi] += field_.from_patches[slot];
      all_e[vi] += field_.environment[slot];
      all_w[vi] += 1.0;
    }
  for (size_t v = 0; v < vertices; ++v) {
    if (w[v] > 0.0) {
      vertex_patches_[v] /= w[v];
      vertex_env_[v] /= w[v];
    } else if (all_w[v] > 0.0) {
      vertex_patches_[v] = all_p[v] / all_w[v];
      vertex_env_[v] = all_e[v] / all_w[v];
    }
  }
  return field_.rays;
}

Color RadiosityDisplay::reflected_smooth(const PatchLocation& loc) const {
  return interpolate(loc, vertex_value_);
}

Color RadiosityDisplay::interpolate(const PatchLocation& loc, std::span<const Color> vertex) const {
  const Element& e = mesh_.element(loc.element);
  const auto& c = corners_[static_cast<size_t>(e.leaf)];
  const auto value = [&](int k) { return vertex[static_cast<size_t>(c[static_cast<size_t>(k)])]; };
  const double u = std::clamp(loc.u, 0.0, 1.0), v = std::clamp(loc.v, 0.0, 1.0);
  if (e.triangle) {
    const double w0 = std::max(0.0, 1.0 - u - v);
    return (w0 * value(0) + u * value(1) + v * value(2)) / (w0 + u + v);
  }
  return (1.0 - u) * (1.0 - v) * value(0) + u * (1.0 - v) * value(1) + u * v * value(2) +
         (1.0 - u) * v * value(3);
}

Color RadiosityDisplay::direct_irradiance(const Vec3& p, const Vec3& n, Pcg32& rng,
                                          uint64_t* rays) const {
  const Vec2 u_point = rng.next_2d();
  const double u_pick = rng.next_float01();
  return direct_irradiance_at(accel_, lights_, emitters_, p, n, u_pick, u_point, rays);
}

Color RadiosityDisplay::radiance(const Ray& ray, DisplayMode mode, int gather_rays, Pcg32& rng,
                                 uint64_t* rays, Parts* parts) const {
  Parts unused;
  Parts& out = parts ? *parts : unused;
  out = Parts{};
  const std::optional<Hit> hit = accel_.intersect(ray);
  ++*rays;
  if (!hit) return out.emitted = lights_.environment(ray.direction);
  const Scene& scene = mesh_.scene();
  const Material& m = scene.materials[static_cast<size_t>(hit->material)];
  // DESIGN.md section 2: emission leaves the front side only, unless two_sided.
  const Color le = (hit->front_face || m.two_sided) ? m.emission : Color(0.0);
  out.emitted = le;
  const PatchLocation loc = mesh_.locate(*hit);
  if (loc.element < 0) return le;
  const int leaf = mesh_.element(loc.element).leaf;
  if (mode == DisplayMode::kFlat) {
    out.reflected = reflected_flat(leaf) * kInvPi;
    return le + reflected_flat(leaf) * kInvPi;
  }
  if (mode == DisplayMode::kSmooth) {
    out.reflected = reflected_smooth(loc) * kInvPi;
    return le + reflected_smooth(loc) * kInvPi;
  }

  // Final gather.
  const Vec3 n = hit->n_side();
  const Color rho = clamp01(opengl_coefficients(m, scene, hit->uv, hit->front_face).diffuse);
  if (is_black(rho)) return le;
  const Color irradiance = direct_irradiance(hit->p, n, rng, rays);
  if (mode == DisplayMode::kTwoPass) {
    out.direct = rho * (irradiance + interpolate(loc, vertex_env_)) * kInvPi;
    out.reflected = rho * interpolate(loc, vertex_patches_) * kInvPi;
    return le + out.direct + out.reflected;
  }
  Vec3 t1, t2;
  orthonormal_basis(n, t1, t2);
  Color gathered(0.0), escaped(0.0), from_patches(0.0);
  const auto pattern = rng.next_u32();
  for (int i = 0; i < gather_rays; ++i) {
    const Vec2 u =
        cmj_sample(static_cast<uint32_t>(i), static_cast<uint32_t>(gather_rays), pattern);
    const Vec3 l = sample_cosine_hemisphere(u);
    const Ray g = spawn_ray(hit->p, n, l.x * t1 + l.y * t2 + l.z * n);
    ++*rays;
    const std::optional<Hit> h2 = accel_.intersect(g);
    if (!h2) {
      const Color env = lights_.environment(g.direction);
      gathered += env;
      escaped += env;
      continue;
    }
    const PatchLocation l2 = mesh_.locate(*h2);
    if (l2.element >= 0) {
      const Color r = reflected_flat(mesh_.element(l2.element).leaf) * kInvPi;
      gathered += r;
      from_patches += r;
    }
  }
  // Lambert: L = L_e + (rho/pi) E_direct + rho mean(L_i) with cosine-distributed rays.
  const double inv_n = gather_rays > 0 ? 1.0 / static_cast<double>(gather_rays) : 0.0;
  out.direct = rho * (irradiance * kInvPi) + rho * escaped * inv_n;
  out.reflected = rho * from_patches * inv_n;
  return le + rho * (irradiance * kInvPi) +
         (gather_rays > 0 ? rho * gathered / static_cast<double>(gather_rays) : Color(0.0));
}

}  // namespace candela
