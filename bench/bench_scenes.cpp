#include "bench_scenes.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>

#include "candela/camera/camera.h"
#include "candela/core/error.h"
#include "candela/core/rng.h"
#include "candela/core/sampling.h"
#include "candela/render/render_loop.h"
#include "candela/scene/scene_json.h"

namespace candela::bench {

namespace {

void set_bench_render(Scene& scene) {
  scene.camera.width = kResolution;
  scene.camera.height = kResolution;
  scene.render.integrator = "local";
  scene.render.integrator_pointer.clear();
  scene.render.spp = 1;
  scene.render.time_budget_s.reset();
}

Vec3 to_vec3(const nlohmann::json& j) {
  return Vec3(j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>());
}

// Bitterli's CC0 Cornell box from the reference geometry that verify/cornell/CORNELL.md
// documents: seven Lambertian meshes and a one-sided emissive quad under the ceiling (which the
// local integrator turns into a spot light, lights/local_lights.h).
Scene cornell_from_reference(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("cannot open '{}'", path));
  const nlohmann::json ref = nlohmann::json::parse(in).at("bitterli_cc0_cornell_box");
  Scene scene;
  scene.path = path;
  const auto& cam = ref.at("camera");
  scene.camera.position = to_vec3(cam.at("position"));
  scene.camera.look_at = to_vec3(cam.at("look_at"));
  scene.camera.up = to_vec3(cam.at("up"));
  scene.camera.fov_deg = cam.at("fov_deg").get<double>();

  std::map<std::string, int> material_index;
  for (const auto& [name, m] : ref.at("materials").items()) {
    material_index[name] = static_cast<int>(scene.materials.size());
    scene.materials.push_back(
        Material{name, DiffuseMaterial{to_vec3(m.at("albedo_rgb"))}, Color(0.0), false});
  }
  const auto& emitter = ref.at("emitter");
  const std::string emitter_mesh = emitter.at("mesh").get<std::string>();
  for (const auto& mesh : ref.at("meshes")) {
    const std::string name = mesh.at("name").get<std::string>();
    TriangleMeshShape tri;
    for (const auto& v : mesh.at("vertices")) tri.positions.push_back(to_vec3(v));
    for (const auto& t : mesh.at("triangles"))
      tri.triangles.emplace_back(t.at(0).get<int>(), t.at(1).get<int>(), t.at(2).get<int>());
    if (name == emitter_mesh) {
      tri.material = static_cast<int>(scene.materials.size());
      scene.materials.push_back(Material{name, DiffuseMaterial{Color(0.0)},
                                         to_vec3(emitter.at("radiance_rgb")),
                                         !emitter.at("one_sided").get<bool>()});
    } else {
      tri.material = material_index.at(mesh.at("material").get<std::string>());
    }
    scene.shapes.push_back(Shape{"mesh", fmt::format("/meshes/{}", name), std::move(tri)});
  }
  return scene;
}

// A height field over [-1, 1]^2: a few sine octaves, so that neighbouring triangles differ and
// the BVH is not a flat plane.
double terrain_height(double x, double z) {
  return 0.06 * std::sin(7.0 * x) * std::cos(5.0 * z) + 0.03 * std::sin(19.0 * x + 13.0 * z) +
         0.015 * std::cos(41.0 * x - 37.0 * z);
}

}  // namespace

Scene make_cornell_scene(std::string* source) {
  const std::string file = std::string(CANDELA_SOURCE_DIR) + "/scenes/cornell_box.json";
  Scene scene;
  if (std::filesystem::exists(file)) {
    try {
      scene = load_scene(file);
      *source = "scenes/cornell_box.json";
    } catch (const std::exception& e) {
      std::fprintf(stderr, "candela_bench: %s does not load (%s); using the reference geometry\n",
                   file.c_str(), e.what());
    }
  }
  if (scene.shapes.empty()) {
    const std::string ref =
        std::string(CANDELA_SHARED_DIR) + "/verify/cornell/cornell_geometry.json";
    scene = cornell_from_reference(ref);
    *source = "built in code from verify/cornell/cornell_geometry.json (bitterli_cc0_cornell_box)";
  }
  set_bench_render(scene);
  return scene;
}

Scene make_terrain_scene(int quads_per_side) {
  const int n = quads_per_side + 1;  // vertices per side
  TriangleMeshShape mesh;
  mesh.positions.reserve(static_cast<size_t>(n) * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = -1.0 + 2.0 * i / quads_per_side, z = -1.0 + 2.0 * j / quads_per_side;
      mesh.positions.emplace_back(x, terrain_height(x, z), z);
    }
  mesh.triangles.reserve(2 * static_cast<size_t>(quads_per_side) * quads_per_side);
  for (int j = 0; j < quads_per_side; ++j)
    for (int i = 0; i < quads_per_side; ++i) {
      const int a = j * n + i, b = a + 1, c = a + n, d = c + 1;
      // Counter-clockwise seen from +y: the front side faces up.
      mesh.triangles.emplace_back(a, c, b);
      mesh.triangles.emplace_back(b, c, d);
    }
  // Smooth vertex normals (area-weighted face normals), so make_hit interpolates as for a real
  // imported mesh.
  mesh.normals.assign(mesh.positions.size(), Vec3(0.0));
  for (const glm::ivec3& t : mesh.triangles) {
    const Vec3 fn = glm::cross(mesh.positions[t[1]] - mesh.positions[t[0]],
                               mesh.positions[t[2]] - mesh.positions[t[0]]);
    for (int k = 0; k < 3; ++k) mesh.normals[t[k]] += fn;
  }
  for (Vec3& nv : mesh.normals) nv = glm::normalize(nv);

  Scene scene;
  scene.path = "(generated terrain)";
  PhongMaterial phong;
  phong.diffuse = Color(0.45, 0.55, 0.35);
  phong.specular = Color(0.3);
  phong.shininess = 30.0;
  scene.materials.push_back(Material{"terrain", phong, Color(0.0), false});
  PointLight light;
  light.position = Vec3(1.0, 2.0, 1.0);
  light.intensity = Color(4.0);
  scene.lights.push_back(light);
  scene.shapes.push_back(Shape{"mesh", "/shapes/0", std::move(mesh)});
  // Looking down at about 68 degrees; every pixel of the 30-degree view lands on the terrain.
  scene.camera.position = Vec3(0.0, 2.5, 1.0);
  scene.camera.look_at = Vec3(0.0, 0.0, 0.0);
  scene.camera.fov_deg = 30.0;
  set_bench_render(scene);
  return scene;
}

PrimaryRays make_primary_rays(const Scene& scene) {
  const Camera camera(scene.camera);
  const int w = scene.camera.width, h = scene.camera.height;
  PrimaryRays out;
  out.rays.reserve(static_cast<size_t>(w) * h);
  for (int ty = 0; ty < h; ty += kTileSize)
    for (int tx = 0; tx < w; tx += kTileSize) {
      out.tile_begin.push_back(static_cast<int>(out.rays.size()));
      for (int y = ty; y < std::min(ty + kTileSize, h); ++y)
        for (int x = tx; x < std::min(tx + kTileSize, w); ++x)
          out.rays.push_back(camera.generate_ray(x + 0.5, y + 0.5));
    }
  out.tile_begin.push_back(static_cast<int>(out.rays.size()));
  return out;
}

std::vector<Ray> make_random_rays(const Bounds3& bounds, int count, uint64_t seed) {
  Pcg32 rng(seed, 0);
  std::vector<Ray> rays(static_cast<size_t>(count));
  const Vec3 extent = bounds.hi - bounds.lo;
  for (Ray& r : rays) {
    r.origin = bounds.lo + extent * Vec3(rng.next_double(), rng.next_double(), rng.next_double());
    r.direction = sample_uniform_sphere(Vec2(rng.next_double(), rng.next_double()));
  }
  return rays;
}

BenchScene& bench_scene(SceneId id) {
  static std::map<SceneId, std::unique_ptr<BenchScene>> cache;
  auto& slot = cache[id];
  if (slot) return *slot;
  slot = std::make_unique<BenchScene>();
  BenchScene& s = *slot;
  if (id == SceneId::kCornell) {
    s.name = "cornell";
    s.scene = make_cornell_scene(&s.source);
  } else {
    s.name = "terrain";
    s.scene = make_terrain_scene(1024);
    s.source = "generated: 1024x1024-quad height field";
  }
  s.accel = std::make_unique<Accel>(s.scene);
  s.primary = make_primary_rays(s.scene);
  s.random = make_random_rays(s.accel->bounds(), kRandomRayCount, 7);
  std::fprintf(stderr, "candela_bench: %s: %zu triangles, %s\n", s.name.c_str(),
               s.accel->triangle_count(), s.source.c_str());
  return s;
}

}  // namespace candela::bench
