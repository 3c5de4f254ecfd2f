// render.accel: candela's own acceleration structures (geometry/accel/: binned-SAH BVH, SAH
// kd-tree, uniform grid) and Embree against brute force, on 10^5 random rays per scene (the seed
// chapter's exercise 6.5; docs/ACCELERATION.md). candela's structures share brute force's
// primitive test, so they must find the same primitive at the same t on every ray; only exact
// ties (two primitives at one t, a shared edge) may name the other one. Embree tests triangles
// with its own float arithmetic, so rays within float rounding of an edge may differ.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "candela/core/rng.h"
#include "candela/core/sampling.h"
#include "candela/geometry/accel.h"
#include "candela/geometry/accel/structure.h"
#include "candela/scene/load_scene.h"
#include "candela/scene/scene_json.h"

namespace candela {
namespace {

Vec3 random_in(Pcg32& rng, const Vec3& lo, const Vec3& hi) {
  return lo + (hi - lo) * Vec3(rng.next_double(), rng.next_double(), rng.next_double());
}

// n random triangles, each with edges up to `size`, centred in [lo, hi].
TriangleMeshShape triangle_soup(Pcg32& rng, int n, const Vec3& lo, const Vec3& hi, double size) {
  TriangleMeshShape mesh;
  for (int i = 0; i < n; ++i) {
    const Vec3 c = random_in(rng, lo, hi);
    const auto base = static_cast<int>(mesh.positions.size());
    for (int k = 0; k < 3; ++k)
      mesh.positions.push_back(c + random_in(rng, Vec3(-size), Vec3(size)));
    mesh.triangles.push_back(glm::ivec3(base, base + 1, base + 2));
  }
  return mesh;
}

Scene with_material(Scene scene) {
  scene.materials.push_back(Material{"m", DiffuseMaterial{}, Color(0.0), false});
  return scene;
}

// Random spheres and an axis-aligned box of quads.
Scene spheres_and_boxes() {
  Scene s = with_material({});
  Pcg32 rng(21, 5);
  for (int i = 0; i < 40; ++i)
    s.shapes.push_back(Shape{
        "sphere", "", SphereShape{random_in(rng, Vec3(-6), Vec3(6)), 0.2 + rng.next_double(), 0}});
  s.shapes.push_back(Shape{"soup", "", triangle_soup(rng, 300, Vec3(-6), Vec3(6), 1.0)});
  return s;
}

// 1500 small triangles: deep trees.
Scene dense_soup() {
  Scene s = with_material({});
  Pcg32 rng(4, 17);
  s.shapes.push_back(Shape{"soup", "", triangle_soup(rng, 1500, Vec3(-5), Vec3(5), 0.5)});
  return s;
}

// "The teapot in a stadium" (Haines): a small detailed object in a large sparse scene, where a
// uniform grid puts the whole object in a few cells.
Scene teapot_in_stadium() {
  Scene s = with_material({});
  Pcg32 rng(8, 2);
  TriangleMeshShape floor;
  floor.positions = {Vec3(-500, -1, -500), Vec3(500, -1, -500), Vec3(500, -1, 500),
                     Vec3(-500, -1, 500)};
  floor.triangles = {glm::ivec3(0, 1, 2), glm::ivec3(0, 2, 3)};
  s.shapes.push_back(Shape{"stadium", "", floor});
  s.shapes.push_back(Shape{"teapot", "", triangle_soup(rng, 1000, Vec3(-0.5), Vec3(0.5), 0.05)});
  s.shapes.push_back(Shape{"ball", "", SphereShape{Vec3(300, 20, 0), 10.0, 0}});
  return s;
}

Scene load(const std::string& name) {
  return load_scene(std::string(CANDELA_SOURCE_DIR) + "/scenes/" + name);
}

// Instances: an object (a mesh and a sphere) placed by a translation, a rotation and scale, and a
// mirror; its triangles are placed copies in candela's structures, Embree instances in Embree.
Scene instanced() {
  return load_scene_from_string(R"({
    "camera": {"position": [0, 0, 6], "look_at": [0, 0, 0], "fov": 45, "resolution": [8, 8]},
    "materials": {"m": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]}},
    "objects": {"thing": [
      {"type": "mesh", "material": "m",
       "positions": [[-0.4,-0.4,-0.3],[0.4,-0.4,-0.3],[0,0.5,-0.3],[-0.4,-0.4,0.3],[0.4,-0.4,0.3],[0,0.5,0.3]],
       "indices": [[0,2,1],[3,4,5],[0,1,4],[0,4,3],[1,2,5],[1,5,4],[2,0,3],[2,3,5]]},
      {"type": "sphere", "center": [0.6, 0, 0], "radius": 0.25, "material": "m"}]},
    "shapes": [
      {"type": "quad", "material": "m", "vertices": [[-4,-1.5,-4],[-4,-1.5,4],[4,-1.5,4],[4,-1.5,-4]]},
      {"type": "instance", "object": "thing", "transform": {"translate": [-1.5, 0, 0.5]}},
      {"type": "instance", "object": "thing", "transform": {"scale": 1.5, "rotate": [0, 1, 1, 40], "translate": [1, 0.5, 0]}},
      {"type": "instance", "object": "thing", "transform": {"matrix": [[-1,0,0,0.5],[0,1,0,-1],[0,0,1,0.75],[0,0,0,1]]}}
    ]
  })",
                                "instanced.json");
}

struct Case {
  std::string name;
  Scene scene;
};

std::vector<Case> cases() {
  std::vector<Case> c;
  c.push_back({"spheres_and_soup", spheres_and_boxes()});
  c.push_back({"dense_soup", dense_soup()});
  c.push_back({"teapot_in_stadium", teapot_in_stadium()});
  c.push_back({"cornell_box", load("cornell_box.json")});
  c.push_back({"instanced", instanced()});
  return c;
}

// 10^5 rays: origins in the scene's box widened by a quarter, uniform directions, every tenth
// along a coordinate axis (direction components exactly 0: the traversals' infinite
// reciprocals), every third near the box's centre (into the detail of the teapot).
std::vector<Ray> random_rays(const Accel& accel, uint64_t seed) {
  Pcg32 rng(seed, 7);
  const Bounds3& b = accel.bounds();
  const Vec3 pad = 0.25 * (b.hi - b.lo);
  std::vector<Ray> rays(100000);
  for (size_t i = 0; i < rays.size(); ++i) {
    Ray& r = rays[i];
    const Vec3 centre = 0.5 * (b.lo + b.hi);
    r.origin = i % 3 == 0 ? centre + random_in(rng, Vec3(-1), Vec3(1))
                          : random_in(rng, b.lo - pad, b.hi + pad);
    if (i % 10 == 0) {
      r.direction = Vec3(0.0);
      r.direction[rng.next_u32() % 3] = rng.next_double() < 0.5 ? -1.0 : 1.0;
    } else {
      r.direction = sample_uniform_sphere(Vec2(rng.next_double(), rng.next_double()));
    }
  }
  return rays;
}

Scene with_accel(Scene scene, const std::string& accel) {
  scene.render.accel = accel;
  return scene;
}

bool same_primitive(const Hit& a, const Hit& b) {
  return a.shape == b.shape && a.instance == b.instance && a.object_shape == b.object_shape &&
         a.primitive == b.primitive;
}

// Brute force's answers on a case's rays, computed once for all structures: the closest hit,
// and occlusion up to half its distance (or 10 on a miss) and just beyond it.
struct Answer {
  std::optional<Hit> hit;
  bool occluded[2];
};
constexpr double kReach[2] = {0.5, 1.01};

Ray shadow_ray(const Ray& ray, const std::optional<Hit>& ref, int k) {
  Ray shadow = ray;
  shadow.t_max = kReach[k] * (ref ? ref->t : 10.0);
  return shadow;
}

struct Reference {
  Case c;
  std::vector<Ray> rays;
  std::vector<Answer> answers;
};

const std::vector<Reference>& references() {
  static const std::vector<Reference> refs = [] {
    std::vector<Reference> out;
    for (Case& c : cases()) {
      Reference r{std::move(c), {}, {}};
      const Scene scene = with_accel(r.c.scene, "brute");
      const Accel brute(scene);
      r.rays = random_rays(brute, 99);
      r.answers.resize(r.rays.size());
      for (size_t i = 0; i < r.rays.size(); ++i) {
        Answer& a = r.answers[i];
        a.hit = brute.intersect(r.rays[i]);
        for (int k = 0; k < 2; ++k) a.occluded[k] = brute.occluded(shadow_ray(r.rays[i], a.hit, k));
      }
      out.push_back(std::move(r));
    }
    return out;
  }();
  return refs;
}

class AccelStructures : public ::testing::TestWithParam<std::string> {};

// One test for all structures, so that brute force's answers are computed once per process.
TEST(AccelStructures, EachAgreesWithBruteForceOn100kRandomRays) {
  for (const std::string name : {"bvh", "kdtree", "grid", "embree"})
    for (const Reference& r : references()) {
      SCOPED_TRACE(name + " " + r.c.name);
      const Scene scene = with_accel(r.c.scene, name);
      const Accel accel(scene);
      int hits = 0, ties = 0, hit_miss = 0, occlusion = 0;
      for (size_t i = 0; i < r.rays.size(); ++i) {
        const std::optional<Hit>& ref = r.answers[i].hit;
        const auto hit = accel.intersect(r.rays[i]);
        for (int k = 0; k < 2; ++k)
          occlusion += accel.occluded(shadow_ray(r.rays[i], ref, k)) != r.answers[i].occluded[k];
        if (ref.has_value() != hit.has_value()) {
          ++hit_miss;
          continue;
        }
        if (!ref) continue;
        ++hits;
        EXPECT_NEAR(hit->t, ref->t, 1e-6 * ref->t) << "ray " << i;
        if (!same_primitive(*hit, *ref)) {
          ++ties;
          EXPECT_NEAR(glm::length(hit->p - ref->p), 0.0, 1e-6 * (1.0 + ref->t)) << "ray " << i;
        }
      }
      EXPECT_GT(hits, 10000);
      if (name == "embree") {
        // Embree's own float test: only rays within its rounding of an edge or a silhouette may
        // disagree, a few in 10^5 (measured: docs/ACCELERATION.md).
        EXPECT_LE(hit_miss, 10);
        EXPECT_LE(occlusion, 20);
      } else {
        EXPECT_EQ(hit_miss, 0);
        EXPECT_EQ(occlusion, 0);
      }
      // Ties (another primitive at the same t and point, checked above): coplanar faces, such as
      // a box's base on the floor, and shared edges.
      std::printf("%-8s %-18s hits %6d  ties %3d  hit/miss %2d  occlusion %2d\n", name.c_str(),
                  r.c.name.c_str(), hits, ties, hit_miss, occlusion);
    }
}

// The structures do the work they exist for: on 1500 triangles, they test a few primitives per
// ray where brute force tests all 1500.
TEST_P(AccelStructures, TestFewPrimitivesPerRay) {
  const std::string name = GetParam();
  const Scene scene = with_accel(dense_soup(), name);
  const Accel accel(scene);
  const std::vector<Ray> rays = random_rays(accel, 5);
  accel::TraversalStats& stats = Accel::thread_traversal_stats();
  const accel::TraversalStats before = stats;
  for (size_t i = 0; i < 10000; ++i) (void)accel.intersect(rays[i]);
  const double per_ray = static_cast<double>(stats.primitives - before.primitives) / 10000.0;
  const double nodes = static_cast<double>(stats.nodes - before.nodes) / 10000.0;
  std::printf("%-8s %.1f primitives, %.1f nodes per ray\n", name.c_str(), per_ray, nodes);
  EXPECT_LT(per_ray, 1500.0 / 20.0);
  EXPECT_GT(nodes, 1.0);
}

INSTANTIATE_TEST_SUITE_P(Each, AccelStructures,
                         ::testing::Values("bvh", "kdtree", "grid"),
                         [](const auto& info) { return info.param; });

TEST(AccelStructures, BruteForceTestsEveryPrimitive) {
  const Scene scene = with_accel(dense_soup(), "brute");
  const Accel accel(scene);
  const accel::BuildReport* report = accel.structure_report();
  ASSERT_NE(report, nullptr);
  EXPECT_EQ(report->sah_cost, 1500.0);
  accel::TraversalStats& stats = Accel::thread_traversal_stats();
  const uint64_t before = stats.primitives;
  (void)accel.intersect(Ray{Vec3(0, 0, 20), Vec3(0, 0, -1)});
  EXPECT_EQ(stats.primitives - before, 1500u);
}

// Each primitive is in exactly one BVH leaf; the kd-tree and the grid may list one in several.
TEST(AccelStructures, ReferencesPerStructure) {
  for (const std::string name : {"bvh", "kdtree", "grid"}) {
    const Scene scene = with_accel(dense_soup(), name);
    const Accel accel(scene);
    const accel::BuildReport& r = *accel.structure_report();
    if (name == "bvh") {
      EXPECT_EQ(r.references, 1500u);
      EXPECT_EQ(r.nodes, 2 * r.leaves - 1);  // a binary tree
    } else {
      EXPECT_GE(r.references, 1500u) << name;
    }
    EXPECT_GT(r.sah_cost, 0.0) << name;
    EXPECT_LT(r.sah_cost, 1500.0) << name;
  }
}

TEST(AccelStructures, UnknownNameListsTheChoices) {
  try {
    (void)load_scene_from_string(R"({
      "camera": {"position": [0, 0, 5], "look_at": [0, 0, 0], "fov": 40, "resolution": [8, 6]},
      "render": {"accel": "bvhh"},
      "materials": {"m": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]}},
      "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"}]
    })",
                                 "s.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("s.json: /render/accel"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bvh"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace candela
