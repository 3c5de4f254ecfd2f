// Instancing: a scene whose objects are placed by "instance" shapes (Embree instances, the
// object's triangles stored once) against the same scene with every copy written out as an
// ordinary shape with the instance's matrix as its transform. The copies are what
// scene/instances.cpp and transform_mesh compute, and the instanced hit is refined against the
// primitive transformed in the same way (geometry/accel.cpp), so equal hits are bit-identical;
// only Embree's float traversal differs (the ray is transformed into object space in float).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "candela/core/error.h"
#include "candela/core/rng.h"
#include "candela/geometry/accel.h"
#include "candela/geometry/intersect.h"
#include "candela/job/render_job.h"
#include "candela/scene/scene_json.h"

namespace candela {
namespace {

using J = nlohmann::ordered_json;

// Object-to-world matrices, row-major, with entries exact in float (so that Embree's float copy
// of the transform is the transform): a translation, a quarter turn about z, a mirror with a
// non-uniform scale, and a shear.
const std::vector<J> kMatrices = {
    J::parse("[[1,0,0,-1.5],[0,1,0,0],[0,0,1,0.5],[0,0,0,1]]"),
    J::parse("[[0,-1,0,1.25],[1,0,0,0.25],[0,0,1,-0.5],[0,0,0,1]]"),
    J::parse("[[-0.5,0,0,0.25],[0,2,0,-0.75],[0,0,0.75,1],[0,0,0,1]]"),
    J::parse("[[1,0.5,0,-0.5],[0,1,0,0.5],[0,0.25,1,-1],[0,0,0,1]]"),
};
// Similarities only, for the object holding a sphere (a sphere takes no other transform).
const std::vector<J> kSimilarities = {
    J::parse("[[1,0,0,1.5],[0,1,0,0.75],[0,0,1,0],[0,0,0,1]]"),
    J::parse("[[0,0,0.5,-1],[0,0.5,0,1],[-0.5,0,0,0.5],[0,0,0,1]]"),
    J::parse("[[-1,0,0,0.5],[0,1,0,-1],[0,0,1,0.75],[0,0,0,1]]"),  // a mirror
};

// The object "prism": a mesh with vertex normals, uvs and two materials by face; a textured quad.
J prism_shapes() {
  return J::parse(R"([
    {"type": "mesh", "material": "red",
     "positions": [[-0.4,-0.4,-0.3],[0.4,-0.4,-0.3],[0,0.5,-0.3],[-0.4,-0.4,0.3],[0.4,-0.4,0.3],[0,0.5,0.3]],
     "indices": [[0,2,1],[3,4,5],[0,1,4],[0,4,3],[1,2,5],[1,5,4],[2,0,3],[2,3,5]],
     "normals": [[-1,-1,-1],[1,-1,-1],[0,1,-1],[-1,-1,1],[1,-1,1],[0,1,1]],
     "uvs": [[0,0],[1,0],[0.5,1],[0,0.2],[1,0.2],[0.5,0.8]]},
    {"type": "quad", "material": "checker",
     "vertices": [[-0.5,-0.5,-0.45],[0.5,-0.5,-0.45],[0.5,0.5,-0.45],[-0.5,0.5,-0.45]]}
  ])");
}
J ball_shapes() {
  return J::parse(R"([
    {"type": "sphere", "center": [0.1, 0, 0], "radius": 0.35, "material": "glass"},
    {"type": "quad", "material": "red",
     "vertices": [[-0.3,-0.4,-0.3],[0.3,-0.4,-0.3],[0.3,-0.4,0.3],[-0.3,-0.4,0.3]]}
  ])");
}

// The test scene: a floor, a back wall, an area light and a point light (ordinary shapes), and
// the objects placed by instances, or (instanced = false) their copies written out.
J scene_json(bool instanced, bool balls = true) {
  J s = J::parse(R"({
    "camera": {"position": [0, 0.5, 6], "look_at": [0, 0, 0], "fov": 45, "resolution": [32, 32]},
    "render": {"seed": 3},
    "materials": {
      "white": {"type": "diffuse", "albedo": [0.7, 0.7, 0.7]},
      "red": {"type": "phong", "diffuse": [0.7, 0.2, 0.2], "specular": [0.3, 0.3, 0.3],
              "shininess": 20},
      "checker": {"type": "diffuse",
                  "albedo": {"type": "checker", "even": [0.8, 0.8, 0.2], "odd": [0.1, 0.3, 0.8],
                             "scale": [4, 4]}},
      "glass": {"type": "dielectric", "ior": 1.5},
      "lamp": {"type": "diffuse", "albedo": [0, 0, 0], "emission": [6, 6, 6]}
    },
    "lights": [{"type": "point", "position": [2, 3, 3], "intensity": [8, 8, 8]}],
    "shapes": [
      {"type": "quad", "material": "white",
       "vertices": [[-4,-1.5,-4],[-4,-1.5,4],[4,-1.5,4],[4,-1.5,-4]]},
      {"type": "quad", "material": "white",
       "vertices": [[-4,-1.5,-2.5],[4,-1.5,-2.5],[4,4,-2.5],[-4,4,-2.5]]},
      {"type": "quad", "material": "lamp",
       "vertices": [[-1,2.5,-1],[1,2.5,-1],[1,2.5,1],[-1,2.5,1]]}
    ]
  })");
  if (instanced) {
    s["objects"]["prism"] = prism_shapes();
    if (balls) s["objects"]["ball"] = ball_shapes();
  }
  const auto place = [&](const char* object, const J& shapes, const std::vector<J>& matrices) {
    for (const J& m : matrices) {
      if (instanced) {
        s["shapes"].push_back(
            {{"type", "instance"}, {"object", object}, {"transform", {{"matrix", m}}}});
      } else {
        for (J shape : shapes) {
          shape["transform"] = {{"matrix", m}};
          s["shapes"].push_back(shape);
        }
      }
    }
  };
  place("prism", prism_shapes(), kMatrices);
  if (balls) place("ball", ball_shapes(), kSimilarities);
  return s;
}

Scene load(const J& s) {
  return load_scene_from_string(s.dump(), "instancing.json");
}

// The flattened scene with its shapes in the order the flattening consumers (radiosity, gl)
// append them: the ordinary shapes first, then every instance's copies.
Scene load_flat(bool balls = true) {
  return load(scene_json(false, balls));
}

struct ImageDiff {
  double max_abs = 0.0;
  int pixels_differing = 0;
};

ImageDiff diff(const Film& a, const Film& b) {
  ImageDiff d;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      const Color ca = a.pixel(x, y), cb = b.pixel(x, y);
      const double m = max_component(glm::abs(ca - cb));
      d.max_abs = std::max(d.max_abs, m);
      if (ca != cb) ++d.pixels_differing;
    }
  return d;
}

std::unique_ptr<Film> render(const Scene& scene, const std::string& integrator, int spp,
                             const std::vector<std::string>& sets = {}) {
  Scene s = scene;
  s.render.integrator = integrator;
  for (const std::string& set : sets) apply_setting_override(s, set);
  RenderControl control;
  control.spp = spp;
  return std::move(render_scene(s, control).film);
}

#ifndef CANDELA_INSTANCING_GL

TEST(Instancing, LoadsObjectsAndInstances) {
  const Scene scene = load(scene_json(true));
  ASSERT_EQ(scene.objects.size(), 2u);
  EXPECT_EQ(scene.objects[0].name, "prism");
  EXPECT_EQ(scene.objects[0].pointer, "/objects/prism");
  EXPECT_EQ(scene.objects[0].shapes.size(), 2u);
  EXPECT_EQ(scene.instances.size(), kMatrices.size() + kSimilarities.size());
  EXPECT_EQ(scene.shapes.size(), 3u);  // the instances are not shapes
  EXPECT_EQ(scene.instances[1].object, 0);
  EXPECT_EQ(scene.instances[1].pointer, "/shapes/4");
  EXPECT_EQ(scene.instances[1].matrix[3][0], 1.25);  // column 3, row 0: the x translation
}

// (4) The object's triangles are stored once: Embree holds the ordinary shapes' triangles plus
// each object's once, while the scene shows every instance's.
TEST(Instancing, StoresAnObjectsTrianglesOnce) {
  const Scene scene = load(scene_json(true));
  const Scene flat = load_flat();
  const size_t ordinary = 3 * 2, prism = 8 + 2, ball = 2;
  EXPECT_EQ(scene_triangle_count(scene),
            ordinary + kMatrices.size() * prism + kSimilarities.size() * ball);
  EXPECT_EQ(scene_triangle_count(scene), scene_triangle_count(flat));
  const Accel accel(scene), flat_accel(flat);
  EXPECT_EQ(accel.triangle_count(), ordinary + prism + ball);
  EXPECT_EQ(flat_accel.triangle_count(), scene_triangle_count(flat));
  // Bounds: every vertex transformed, as the copies are.
  EXPECT_EQ(accel.bounds().lo, flat_accel.bounds().lo);
  EXPECT_EQ(accel.bounds().hi, flat_accel.bounds().hi);
}

// (2) Hits on instances against hits on the copies, for random rays through the objects'
// region, single and in packets: equal where Embree found the same primitive (position, normals
// incl. the mirror and the non-uniform scale, uv, material, side), which all but rays grazing a
// shared edge do.
TEST(Instancing, HitsEqualTheFlattenedScene) {
  const Scene scene = load(scene_json(true));
  const Scene flat = load_flat();
  const Accel accel(scene), flat_accel(flat);
  // The flattened copy of instance i's shape j is shape 3 + (sum of earlier objects' sizes) + j.
  std::vector<int> first_copy;
  int next = 3;
  for (const ShapeInstance& instance : scene.instances) {
    first_copy.push_back(next);
    next += static_cast<int>(scene.objects[instance.object].shapes.size());
  }
  Pcg32 rng(17, 0);
  std::vector<Ray> rays;
  for (int i = 0; i < 20000; ++i) {
    const Vec3 o(rng.next_double() * 6 - 3, rng.next_double() * 6 - 2, 4 + rng.next_double());
    const Vec3 target(rng.next_double() * 4 - 2, rng.next_double() * 3 - 1.5,
                      rng.next_double() * 2 - 1);
    rays.push_back(Ray{o, glm::normalize(target - o)});
  }
  std::vector<std::optional<Hit>> packet(rays.size());
  accel.intersect_coherent(rays, packet);
  int instanced_hits = 0, mirrored_hits = 0, sphere_hits = 0, same = 0, other_primitive = 0;
  for (size_t r = 0; r < rays.size(); ++r) {
    const auto a = accel.intersect(rays[r]);
    const auto b = flat_accel.intersect(rays[r]);
    ASSERT_EQ(a.has_value(), b.has_value()) << "ray " << r;
    ASSERT_EQ(packet[r].has_value(), a.has_value()) << "ray " << r;
    if (!a) continue;
    EXPECT_EQ(packet[r]->p, a->p);
    EXPECT_EQ(packet[r]->instance, a->instance);
    EXPECT_EQ(accel.occluded(Ray{rays[r].origin, rays[r].direction, 0.0, a->t * 1.001}), true);
    EXPECT_EQ(accel.occluded(Ray{rays[r].origin, rays[r].direction, 0.0, a->t * 0.999}), false)
        << "ray " << r;
    if (a->instance < 0) {
      EXPECT_EQ(a->shape, b->shape);
      continue;
    }
    ++instanced_hits;
    EXPECT_EQ(a->shape, kInstancedShape);
    const int copy = first_copy[static_cast<size_t>(a->instance)] + a->object_shape;
    if (b->shape != copy || b->primitive != a->primitive) {
      ++other_primitive;
      EXPECT_NEAR(a->t, b->t, 1e-6 * b->t) << "ray " << r;
      continue;
    }
    ++same;
    if (a->instance == 2) ++mirrored_hits;
    if (std::holds_alternative<SphereShape>(hit_shape(scene, *a).geometry)) ++sphere_hits;
    EXPECT_EQ(a->t, b->t);
    EXPECT_EQ(a->p, b->p);
    EXPECT_EQ(a->n_geo, b->n_geo);
    EXPECT_EQ(a->n_shading, b->n_shading);
    EXPECT_EQ(a->front_face, b->front_face);
    EXPECT_EQ(a->material, b->material);
    // A sphere's uv is in object space (it turns with the instance); the copy's in world space.
    if (!std::holds_alternative<SphereShape>(hit_shape(scene, *a).geometry) || a->instance == 4) {
      EXPECT_EQ(a->uv, b->uv);
    }
  }
  EXPECT_GT(instanced_hits, 2000);
  EXPECT_GT(mirrored_hits, 100);
  EXPECT_GT(sphere_hits, 200);
  EXPECT_LE(other_primitive, instanced_hits / 200);
  std::printf("instanced hits %d: %d on the same primitive (bit-identical), %d on another\n",
              instanced_hits, same, other_primitive);
}

// A rotated sphere's texture turns with it: uv of the object-space normal.
TEST(Instancing, SphereUvIsInObjectSpace) {
  const Scene scene = load(scene_json(true));
  const Accel accel(scene);
  // Instance 5 (kSimilarities[1]): p = R (0.5 x) + t with R x = (-z, y, x) up to the scale;
  // its sphere's centre is R (0.5 (0.1, 0, 0)) + (-1, 1, 0.5) = (-1, 1, 0.45).
  const Vec3 center(-1.0, 1.0, 0.45);
  const auto hit = accel.intersect(Ray{center + Vec3(0, 0, 5), Vec3(0, 0, -1)});
  ASSERT_TRUE(hit);
  ASSERT_EQ(hit->instance, 5);
  EXPECT_NEAR(hit->p.z, center.z + 0.175, 1e-12);
  // World normal +z; in object space R^T (0, 0, 1) = (1, 0, 0)... with R's third row (-1, 0, 0)
  // mapping object x to world -z: object normal = (-1, 0, 0), uv u = 0 (docs: -x at u = 0).
  EXPECT_NEAR(hit->uv.x, sphere_uv(Vec3(-1, 0, 0)).x, 1e-12);
  EXPECT_NEAR(hit->uv.y, 0.5, 1e-12);
}

// (1) Every integrator renders the instanced scene as it renders the copies.
struct IntegratorCase {
  const char* name;
  int spp;
  std::vector<std::string> sets;
};

void expect_same_render(const IntegratorCase& c, double tolerance, bool balls = true) {
  const Scene scene = load(scene_json(true, balls));
  const Scene flat = load_flat(balls);
  const auto a = render(scene, c.name, c.spp, c.sets);
  const auto b = render(flat, c.name, c.spp, c.sets);
  const ImageDiff d = diff(*a, *b);
  std::printf("%s: max |difference| %.3g in %d of %d pixels\n", c.name, d.max_abs,
              d.pixels_differing, a->width() * a->height());
  EXPECT_LE(d.max_abs, tolerance) << c.name;
}

TEST(Instancing, RendersAsTheCopiesLocal) {
  expect_same_render({"local", 1, {}}, 0.0);
}
TEST(Instancing, RendersAsTheCopiesWhitted) {
  expect_same_render({"whitted", 1, {}}, 0.0);
}
TEST(Instancing, WhittedExplainsInstancedHits) {
  Scene scene = load(scene_json(true));
  scene.render.integrator = "whitted";
  RenderControl control;
  control.spp = 1;
  const RenderResult result = render_scene(scene, control);
  bool found = false;
  for (int y = 0; y < 32 && !found; ++y)
    for (int x = 0; x < 32 && !found; ++x)
      found =
          result.prepared->explain_pixel(x, y)->text.find("/objects/prism/") != std::string::npos;
  EXPECT_TRUE(found);
}
TEST(Instancing, RendersAsTheCopiesPath) {
  expect_same_render({"path", 4, {}}, 0.0);
}
TEST(Instancing, RendersAsTheCopiesPathLpe) {
  Scene scene = load(scene_json(true));
  Scene flat = load_flat();
  scene.render.paths = flat.render.paths = "L D S* E";
  const auto a = render(scene, "path", 2);
  const auto b = render(flat, "path", 2);
  EXPECT_EQ(diff(*a, *b).max_abs, 0.0);
  // The expression keeps some paths (the equality above is not one of two black images).
  double brightest = 0.0;
  for (int y = 0; y < a->height(); ++y)
    for (int x = 0; x < a->width(); ++x)
      brightest = std::max(brightest, max_component(a->pixel(x, y)));
  EXPECT_GT(brightest, 0.0);
}
TEST(Instancing, RendersAsTheCopiesPhoton) {
  expect_same_render({"photon", 2, {"photon.count=20000", "photon.caustic_count=20000"}}, 0.0);
}
TEST(Instancing, RendersAsTheCopiesSppm) {
  expect_same_render({"sppm", 2, {"sppm.photons=20000"}}, 0.0);
}
TEST(Instancing, RendersAsTheCopiesRadiosity) {
  // Without the spheres, which radiosity tessellates into ~1500 patches each (32 s per render).
  expect_same_render({"radiosity", 1, {"radiosity.patches=300"}}, 0.0, false);
}

// An emissive object is loaded as copies (area lights are not instanced), with a warning.
TEST(Instancing, EmissiveObjectsBecomeCopies) {
  J s = scene_json(false);
  s["objects"]["panel"] = J::parse(
      R"([{"type": "quad", "material": "lamp",
           "vertices": [[-0.2,0,-0.2],[0.2,0,-0.2],[0.2,0,0.2],[-0.2,0,0.2]]}])");
  J copy = s;
  s["shapes"].push_back(J::parse(
      R"({"type": "instance", "object": "panel", "transform": {"translate": [0, 2, 0]}})"));
  copy["shapes"].push_back(J::parse(
      R"({"type": "quad", "material": "lamp", "transform": {"translate": [0, 2, 0]},
          "vertices": [[-0.2,0,-0.2],[0.2,0,-0.2],[0.2,0,0.2],[-0.2,0,0.2]]})"));
  ::testing::internal::CaptureStderr();
  const Scene scene = load(s);
  const std::string warnings = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(warnings.find("object 'panel' has an emissive material"), std::string::npos)
      << warnings;
  EXPECT_TRUE(scene.instances.empty());
  const Scene flat = load(copy);
  ASSERT_EQ(scene.shapes.size(), flat.shapes.size());
  const auto a = render(scene, "path", 2);
  const auto b = render(flat, "path", 2);
  EXPECT_EQ(diff(*a, *b).max_abs, 0.0);
}

// (3) Errors: one line, with the pointer and the valid choices.
std::string error_of(const J& s) {
  try {
    load(s);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return "";
}

TEST(Instancing, UnknownObjectIsAnError) {
  J s = scene_json(true);
  s["shapes"][3]["object"] = "prsim";
  EXPECT_EQ(error_of(s),
            "instancing.json: /shapes/3/object: unknown object 'prsim'; did you mean 'prism'? "
            "defined objects: prism, ball");
  J none = scene_json(false);
  none["shapes"].push_back(J::parse(R"({"type": "instance", "object": "tree"})"));
  EXPECT_EQ(error_of(none),
            "instancing.json: /shapes/17/object: unknown object 'tree'; the scene defines no "
            "\"objects\"");
}

TEST(Instancing, InstanceInsideAnObjectIsRefused) {
  J s = scene_json(true);
  s["objects"]["pair"] = J::parse(R"([{"type": "instance", "object": "prism"}])");
  EXPECT_NE(error_of(s).find("instancing.json: /objects/pair/0/type: an instance inside an "
                             "object is not supported (nested instancing)"),
            std::string::npos);
}

TEST(Instancing, ObjectWithoutShapesIsAnError) {
  J s = scene_json(true);
  s["objects"]["empty"] = J::array();
  EXPECT_EQ(error_of(s),
            "instancing.json: /objects/empty: expected a non-empty array of shapes (an object "
            "with no shapes places nothing), found []");
  s["objects"]["empty"] = J::object();
  EXPECT_NE(error_of(s).find("/objects/empty: expected an array of shapes"), std::string::npos);
}

TEST(Instancing, OtherErrors) {
  J s = scene_json(true);
  s["shapes"][3]["material"] = "red";
  EXPECT_NE(error_of(s).find("/shapes/3/material: unknown key"), std::string::npos);
  J missing = scene_json(true);
  missing["shapes"][3].erase("object");
  EXPECT_NE(error_of(missing).find("/shapes/3: missing required key 'object'"), std::string::npos);
  J squashed = scene_json(true);
  squashed["shapes"][7]["transform"] = J::parse(R"({"scale": [1, 2, 1]})");
  EXPECT_NE(error_of(squashed).find("/shapes/7/transform: expected a similarity (uniform scale, "
                                    "rotation, translation): object 'ball' holds a sphere"),
            std::string::npos);
}

TEST(Instancing, ASceneOfInstancesOnlyLoads) {
  J s = scene_json(true);
  s["shapes"] = J::array({J::parse(R"({"type": "instance", "object": "prism"})")});
  const Scene scene = load(s);
  EXPECT_TRUE(scene.shapes.empty());
  EXPECT_EQ(scene.instances.size(), 1u);
  const auto film = render(scene, "local", 1);
  EXPECT_GT(max_component(film->pixel(16, 16)), 0.0);
}

#else  // CANDELA_INSTANCING_GL: the `gl` integrator (display-list copies of the instances)

TEST(InstancingGl, RendersAsTheCopies) {
  const Scene scene = load(scene_json(true));
  const Scene flat = load_flat();
  const auto a = render(scene, "gl", 1);
  const auto b = render(flat, "gl", 1);
  const ImageDiff d = diff(*a, *b);
  std::printf("gl: max |difference| %.3g in %d pixels\n", d.max_abs, d.pixels_differing);
  EXPECT_EQ(d.max_abs, 0.0);
}

#endif

}  // namespace
}  // namespace candela
