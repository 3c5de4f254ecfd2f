#include "candela/lights/local_lights.h"

#include <cmath>
#include <map>
#include <optional>
#include <tuple>

#include "candela/core/log.h"
#include "candela/core/math.h"
#include "candela/core/overloaded.h"
#include "candela/lights/attenuation.h"

namespace candela {

LocalLight spot_emitter(const Vec3& centroid, const Vec3& axis, const Color& intensity, int shape,
                        int region) {
  LocalLight l;
  l.kind = LocalLight::Kind::kSpot;
  l.position = centroid;
  l.direction = axis;
  l.diffuse = l.specular = intensity;
  l.cutoff_deg = 90.0;
  l.cos_cutoff = 0.0;
  l.exponent = 1.0;  // I(theta) = I_0 cos(theta): a flat Lambertian emitter
  l.emitter_shape = shape;
  l.emitter_region = region;
  return l;
}

namespace {

LocalLight point_emitter(const Vec3& centre, const Color& intensity, int shape, int region) {
  LocalLight l;
  l.position = centre;
  l.diffuse = l.specular = intensity;
  l.emitter_shape = shape;
  l.emitter_region = region;
  return l;
}

// A planar group of a mesh's triangles that share one emissive material.
struct PlanarGroup {
  int material = -1;
  Vec3 normal{0.0};
  Vec3 weighted_centroid{0.0};
  double area = 0.0;
};

// Emissive triangles grouped by (material, plane): each group is a flat emitter, and the region
// that its lights do not light (EmitterRegions). A mesh with more than 64 planes (a curved
// emitter) is grouped by material alone. Groups are in the order of their key (material, then
// the quantised plane), the order of their lights.
struct EmissiveGroups {
  std::vector<PlanarGroup> groups;
  std::vector<int> of_triangle;  // the group of each triangle, -1 if not emissive
  size_t plane_count = 0;
  bool curved = false;
};

EmissiveGroups group_emissive_triangles(const Scene& scene, const TriangleMeshShape& mesh) {
  constexpr size_t kMaxPlanes = 64;
  using Key = std::tuple<int, long, long, long, long>;
  std::map<Key, PlanarGroup> planes;
  std::map<int, PlanarGroup> totals;
  std::vector<std::optional<Key>> key_of(mesh.triangles.size());
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const int mat = material_of_triangle(mesh, static_cast<int>(t));
    if (is_black(scene.materials[mat].emission)) continue;
    const glm::ivec3 tri = mesh.triangles[t];
    const Vec3& a = mesh.positions[tri[0]];
    const Vec3 c = glm::cross(mesh.positions[tri[1]] - a, mesh.positions[tri[2]] - a);
    const double area = 0.5 * glm::length(c);
    if (area <= 0.0) continue;
    const Vec3 n = c / (2.0 * area);
    const Vec3 centroid = (a + mesh.positions[tri[1]] + mesh.positions[tri[2]]) / 3.0;
    const auto q = [](double v) { return std::lround(v * 1e4); };
    const Key key{mat, q(n.x), q(n.y), q(n.z), q(glm::dot(n, a))};
    key_of[t] = key;
    auto& g = planes[key];
    g.material = mat;
    g.normal = n;
    g.weighted_centroid += area * centroid;
    g.area += area;
    auto& tot = totals[mat];
    tot.material = mat;
    tot.weighted_centroid += area * centroid;
    tot.area += area;
  }
  EmissiveGroups out;
  out.of_triangle.assign(mesh.triangles.size(), -1);
  out.plane_count = planes.size();
  out.curved = planes.size() > kMaxPlanes;
  std::map<Key, int> plane_index;
  std::map<int, int> material_index;
  int next = 0;
  for (const auto& [key, g] : planes) {
    plane_index[key] = next++;
    if (!out.curved) out.groups.push_back(g);
  }
  next = 0;
  for (const auto& [mat, g] : totals) {
    material_index[mat] = next++;
    if (out.curved) out.groups.push_back(g);
  }
  for (size_t t = 0; t < key_of.size(); ++t)
    if (key_of[t])
      out.of_triangle[t] =
          out.curved ? material_index[std::get<0>(*key_of[t])] : plane_index[*key_of[t]];
  return out;
}

// Each group a flat emitter. A curved emitter becomes one isotropic point light per material of
// intensity L_e A / 4, the mean projected area of a convex body being A/4 (Cauchy's surface area
// formula).
void add_mesh_emitters(const Scene& scene, const TriangleMeshShape& mesh, int shape,
                       std::vector<LocalLight>& out) {
  const EmissiveGroups e = group_emissive_triangles(scene, mesh);
  if (e.curved)
    log_warning(
        "{}: emissive mesh with {} planes: local illumination uses one isotropic point "
        "light per material at its centroid",
        scene.shapes[shape].pointer, e.plane_count);
  for (size_t i = 0; i < e.groups.size(); ++i) {
    const PlanarGroup& g = e.groups[i];
    const Material& m = scene.materials[g.material];
    const Vec3 centroid = g.weighted_centroid / g.area;
    const int region = static_cast<int>(i);
    if (e.curved) {
      out.push_back(point_emitter(centroid, m.emission * (g.area / 4.0), shape, region));
      continue;
    }
    const Color intensity = m.emission * g.area;  // I_0 = L_e A (W/sr)
    out.push_back(spot_emitter(centroid, g.normal, intensity, shape, region));
    if (m.two_sided) out.push_back(spot_emitter(centroid, -g.normal, intensity, shape, region));
  }
}

}  // namespace

std::vector<LocalLight> scene_local_lights(const Scene& scene) {
  std::vector<LocalLight> lights;
  for (const Light& light : scene.lights) {
    std::visit(Overloaded{[&](const PointLight& p) {
                            LocalLight l;
                            l.position = p.position;
                            l.diffuse = p.intensity;
                            l.ambient = p.ambient;
                            l.specular = p.specular;
                            l.attenuation = p.attenuation;
                            lights.push_back(l);
                          },
                          [&](const SpotLight& s) {
                            LocalLight l;
                            l.kind = s.cutoff_deg == 180.0 ? LocalLight::Kind::kPoint
                                                           : LocalLight::Kind::kSpot;
                            l.position = s.position;
                            l.direction = s.direction;
                            l.diffuse = s.intensity;
                            l.ambient = s.ambient;
                            l.specular = s.specular;
                            l.attenuation = s.attenuation;
                            l.cutoff_deg = s.cutoff_deg;
                            l.cos_cutoff = std::cos(radians(s.cutoff_deg));
                            l.exponent = s.exponent;
                            lights.push_back(l);
                          },
                          [&](const DirectionalLight& d) {
                            LocalLight l;
                            l.kind = LocalLight::Kind::kDirectional;
                            l.direction = d.direction;
                            l.diffuse = d.intensity;
                            l.ambient = d.ambient;
                            l.specular = d.specular;
                            lights.push_back(l);
                          },
                          [](const EnvironmentLight&) {}},
               light);
  }
  return lights;
}

std::vector<LocalLight> make_local_lights(const Scene& scene) {
  std::vector<LocalLight> lights = scene_local_lights(scene);
  for (size_t i = 0; i < scene.shapes.size(); ++i) {
    const Shape& shape = scene.shapes[i];
    if (const auto* s = std::get_if<SphereShape>(&shape.geometry)) {
      const Material& m = scene.materials[s->material];
      // A sphere of uniform radiance L_e seen from outside has intensity L_e pi r^2 in every
      // direction (its projected area), exactly a point light at its centre.
      if (!is_black(m.emission))
        lights.push_back(point_emitter(s->center, m.emission * (kPi * s->radius * s->radius),
                                       static_cast<int>(i), 0));
    } else {
      add_mesh_emitters(scene, std::get<TriangleMeshShape>(shape.geometry), static_cast<int>(i),
                        lights);
    }
  }
  return lights;
}

EmitterRegions::EmitterRegions(const Scene& scene) : of_triangle_(scene.shapes.size()) {
  for (size_t i = 0; i < scene.shapes.size(); ++i) {
    if (std::holds_alternative<SphereShape>(scene.shapes[i].geometry)) {
      of_triangle_[i] = {0};  // a sphere is one region: the sphere_uv primitive id is 0
      continue;
    }
    EmissiveGroups e =
        group_emissive_triangles(scene, std::get<TriangleMeshShape>(scene.shapes[i].geometry));
    if (!e.groups.empty()) of_triangle_[i] = std::move(e.of_triangle);
  }
}

int EmitterRegions::region(int shape, int primitive) const {
  if (shape < 0 || static_cast<size_t>(shape) >= of_triangle_.size()) return -1;
  const std::vector<int>& r = of_triangle_[static_cast<size_t>(shape)];
  if (primitive < 0 || static_cast<size_t>(primitive) >= r.size()) return -1;
  return r[static_cast<size_t>(primitive)];
}

LightGeometry light_geometry(const LocalLight& light, const Vec3& p) {
  LightGeometry g;
  if (light.kind == LocalLight::Kind::kDirectional) {
    g.to_light = -light.direction;  // position (x, y, z, 0): VP_pli = unit(x, y, z)
    return g;
  }
  const Vec3 d = light.position - p;
  g.distance = glm::length(d);
  g.to_light = d / g.distance;
  g.attenuation = opengl_attenuation(light.attenuation, g.distance);
  if (light.kind == LocalLight::Kind::kSpot)  // cos_axis = P_pliV . s_dli
    g.spot = opengl_spot_factor(glm::dot(-g.to_light, light.direction), light.cos_cutoff,
                                light.exponent);
  return g;
}

}  // namespace candela
