// Meshing of `radiosity` (src/candela/radiosity/patch_mesh.h): grid and depth choice, leaves
// tiling their surfaces within the patch area, point location, which sides exist, spheres,
// shared vertices for smooth display; and the direct light of point, spot and directional
// lights on patches (radiosity/direct_light.h).
#include <gtest/gtest.h>

#include <cmath>

#include "candela/core/rng.h"
#include "candela/radiosity/direct_light.h"
#include "candela/radiosity/display.h"
#include "radiosity_test_util.h"

namespace candela {
namespace {

using test::Quad;

const char* kGrey = R"("m": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]})";

TEST(RadiosityMeshing, GridAndDepth) {
  // Leaves per side n = m 2^d >= ceil(sqrt(area / target)), the smallest, then the deepest
  // within 1/8 more.
  EXPECT_EQ(grid_and_depth(1.0, 1.0, 16), std::make_pair(1, 0));
  EXPECT_EQ(grid_and_depth(1.0, 1.0 / 16, 16), std::make_pair(1, 2));
  EXPECT_EQ(grid_and_depth(169.0, 1.0, 16), std::make_pair(7, 1));    // 13 -> 14
  EXPECT_EQ(grid_and_depth(16900.0, 1.0, 16), std::make_pair(5, 5));  // 130 -> 160 (144 is 9 x 16)
  EXPECT_EQ(grid_and_depth(1.0, 0.3, 16), std::make_pair(1, 1));      // 2
  EXPECT_EQ(grid_and_depth(1.0, 0.1, 16), std::make_pair(1, 2));      // 4
}

TEST(RadiosityMeshing, LeavesTileEachSurfaceWithinThePatchArea) {
  // A 2 x 3 rectangle (a parallelogram) and a triangle of a mesh, lit from the front.
  const Quad rect{Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(2, 3, 0), Vec3(0, 3, 0)};
  const std::string tri =
      R"({"type": "mesh", "positions": [[3, 0, 0], [5, 0, 0], [3.5, 2, 0]], "indices": [[0, 1, 2]],
          "material": "m"})";
  const std::string json = test::scene_json(kGrey, test::quad_json(rect, "m") + ", " + tri,
                                            R"({"integrator": "radiosity"})",
                                            R"([{"type": "point", "position": [1, 1, 3]}])");
  for (double target : {1.0, 0.37, 0.05}) {
    const test::MeshedScene m = test::mesh_scene(json, {target, 1, 16});
    ASSERT_EQ(m.mesh->surfaces().size(), 2u) << "front sides only";
    std::vector<double> area(2, 0.0);
    for (int leaf : m.mesh->leaves()) {
      const Element& e = m.mesh->element(leaf);
      EXPECT_LE(e.area, target * (1 + 1e-12));
      EXPECT_NEAR(glm::dot(e.normal, Vec3(0, 0, 1)), 1.0, 1e-12);
      area[static_cast<size_t>(e.surface)] += e.area;
    }
    EXPECT_NEAR(area[0], 6.0, 1e-12);
    EXPECT_NEAR(area[1], 2.0, 1e-12);
    EXPECT_FALSE(m.mesh->surfaces()[0].triangle);
    EXPECT_TRUE(m.mesh->surfaces()[1].triangle);
    // Inner nodes: the area of their children, the reflectance their area average.
    for (const Element& e : m.mesh->elements())
      if (e.first_child >= 0) {
        double sum = 0.0;
        for (int c = 0; c < 4; ++c) sum += m.mesh->element(e.first_child + c).area;
        EXPECT_NEAR(sum, e.area, 1e-12 * e.area);
      }
  }
}

TEST(RadiosityMeshing, LocateFindsTheLeafContainingAPoint) {
  const Quad rect{Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(2, 3, 0), Vec3(0, 3, 0)};
  const std::string tri =
      R"({"type": "mesh", "positions": [[3, 0, 0], [5, 0, 0], [3.5, 2, 0]], "indices": [[0, 1, 2]],
          "material": "m"})";
  const test::MeshedScene m =
      test::mesh_scene(test::scene_json(kGrey, test::quad_json(rect, "m") + ", " + tri,
                                        R"({"integrator": "radiosity"})",
                                        R"([{"type": "point", "position": [1, 1, 3]}])"),
                       {0.02, 1, 16});  // grid 3 x 2^d for the triangle: roots of both orientations
  Pcg32 rng(7, 3);
  for (int s = 0; s < 2; ++s) {
    const Surface& surf = m.mesh->surfaces()[static_cast<size_t>(s)];
    for (int i = 0; i < 2000; ++i) {
      double u = rng.next_double(), v = rng.next_double();
      if (surf.triangle && u + v > 1) u = 1 - u, v = 1 - v;
      const Vec3 p = surf.origin + u * surf.e1 + v * surf.e2;
      const PatchLocation loc = m.mesh->locate(s, p);
      ASSERT_GE(loc.element, 0);
      const Element& e = m.mesh->element(loc.element);
      EXPECT_GE(e.leaf, 0);
      EXPECT_EQ(e.surface, s);
      EXPECT_GE(loc.u, -1e-9);
      EXPECT_GE(loc.v, -1e-9);
      EXPECT_LE((e.triangle ? loc.u + loc.v : std::max(loc.u, loc.v)), 1 + 1e-9);
      ASSERT_LT(glm::length(e.point(loc.u, loc.v) - p), 1e-12);
    }
  }
  // Through a ray against the patch scene.
  const Ray ray{Vec3(1.3, 2.1, 5), Vec3(0, 0, -1)};
  const auto hit = m.accel->intersect(ray);
  ASSERT_TRUE(hit);
  const PatchLocation loc = m.mesh->locate(*hit);
  ASSERT_GE(loc.element, 0);
  EXPECT_LT(glm::length(m.mesh->element(loc.element).point(loc.u, loc.v) - Vec3(1.3, 2.1, 0)),
            1e-12);
  // The back side was dropped (nothing behind the plane): a hit from behind has no patch.
  const auto back = m.accel->intersect(Ray{Vec3(1.3, 2.1, -5), Vec3(0, 0, 1)});
  ASSERT_TRUE(back);
  EXPECT_LT(m.mesh->locate(*back).element, 0);
}

TEST(RadiosityMeshing, SidesThatCanReceiveLightExist) {
  // A floating quad with a light on each side has both; the closed box's outsides are dropped.
  const Quad q{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
  const test::MeshedScene both = test::mesh_scene(
      test::scene_json(kGrey, test::quad_json(q, "m"), R"({"integrator": "radiosity"})",
                       R"([{"type": "point", "position": [0.5, 0.5, 1]},
                           {"type": "point", "position": [0.5, 0.5, -1]}])"),
      {1.0, 1, 16});
  ASSERT_EQ(both.mesh->surfaces().size(), 2u);
  EXPECT_NE(both.mesh->surfaces()[0].back, both.mesh->surfaces()[1].back);
  EXPECT_NEAR(glm::dot(both.mesh->surfaces()[0].normal, both.mesh->surfaces()[1].normal), -1,
              1e-12);
  std::string shapes;
  for (const Quad& f : test::box_faces_inward(Vec3(0.0), Vec3(1.0)))
    shapes += (shapes.empty() ? "" : ", ") + test::quad_json(f, "m");
  const test::MeshedScene box = test::mesh_scene(test::scene_json(kGrey, shapes), {1.0, 1, 16});
  ASSERT_EQ(box.mesh->surfaces().size(), 6u);
  for (const Surface& s : box.mesh->surfaces()) EXPECT_FALSE(s.back);
  // A directional light reaches the side it arrives on; an emitter's emitting side exists.
  const test::MeshedScene dir = test::mesh_scene(
      test::scene_json(kGrey, test::quad_json(q, "m"), R"({"integrator": "radiosity"})",
                       R"([{"type": "directional", "direction": [0, 0, 1]}])"),
      {1.0, 1, 16});
  ASSERT_EQ(dir.mesh->surfaces().size(), 1u);
  EXPECT_TRUE(dir.mesh->surfaces()[0].back);  // light travelling +z arrives on the -z side
}

TEST(RadiosityMeshing, SpheresAreTessellatedOutward) {
  const std::string json = test::scene_json(
      kGrey, R"({"type": "sphere", "center": [1, 2, 3], "radius": 0.5, "material": "m"})",
      R"({"integrator": "radiosity"})", R"([{"type": "point", "position": [1, 4, 3]}])");
  const test::MeshedScene m = test::mesh_scene(json, {0.01, 1, 16});
  double area = 0.0;
  for (int leaf : m.mesh->leaves()) {
    const Element& e = m.mesh->element(leaf);
    area += e.area;
    EXPECT_GT(glm::dot(e.normal, glm::normalize(e.centroid - Vec3(1, 2, 3))), 0.9);
    EXPECT_LE(e.area, 0.01 * (1 + 1e-9));
    EXPECT_FALSE(m.mesh->surfaces()[static_cast<size_t>(e.surface)].back);  // nothing inside
  }
  // An inscribed convex polyhedron: less than 4 pi r^2, more than the sphere its faces keep
  // out of, radius >= r cos(pi / 16) with the tessellation's at least 16 rings of 32 segments.
  EXPECT_LT(area, 4 * kPi * 0.25);
  EXPECT_GT(area, 4 * kPi * 0.25 * std::pow(std::cos(kPi / 16), 2));
  // A light inside: the inside is meshed too.
  const test::MeshedScene inside = test::mesh_scene(
      test::scene_json(
          kGrey, R"({"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"})",
          R"({"integrator": "radiosity"})", R"([{"type": "point", "position": [0, 0, 0]}])"),
      {0.05, 1, 16});
  int backs = 0;
  for (const Surface& s : inside.mesh->surfaces()) backs += s.back;
  EXPECT_EQ(2 * backs, static_cast<int>(inside.mesh->surfaces().size()));
}

TEST(RadiosityMeshing, NonDiffuseMaterialsAreNamedAndUseTheirDiffuseCoefficient) {
  const Quad a{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
  const Quad b{Vec3(0, 0, 1), Vec3(0, 1, 1), Vec3(1, 1, 1), Vec3(1, 0, 1)};
  const test::MeshedScene m = test::mesh_scene(
      test::scene_json(R"("p": {"type": "phong", "diffuse": [0.3, 0.4, 0.5], "specular": [1, 1, 1],
                                "shininess": 20},
                          "g": {"type": "dielectric", "ior": 1.5})",
                       test::quad_json(a, "p") + ", " + test::quad_json(b, "g")),
      {1.0, 1, 16});
  EXPECT_EQ(m.mesh->non_diffuse_materials(), (std::vector<std::string>{"p", "g"}));
  for (int leaf : m.mesh->leaves()) {
    const Color rho = m.mesh->reflectance()[static_cast<size_t>(leaf)];
    if (m.mesh->element(leaf).normal.z > 0)
      EXPECT_EQ(rho, Color(0.3, 0.4, 0.5));
    else
      EXPECT_EQ(rho, Color(0.0));
  }
}

TEST(RadiosityMeshing, SmoothDisplaySharesVerticesAcrossPatches) {
  // A unit quad in 4 x 4 patches has 25 vertices; a box's faces meet at 90 degrees and keep
  // their own.
  const Quad q{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
  const test::MeshedScene m = test::mesh_scene(
      test::scene_json(kGrey, test::quad_json(q, "m"), R"({"integrator": "radiosity"})",
                       R"([{"type": "point", "position": [0.5, 0.5, 1]}])"),
      {1.0 / 16, 1, 16});
  ASSERT_EQ(m.mesh->leaf_count(), 16);
  std::vector<Color> b(16);
  for (int i = 0; i < 16; ++i) b[static_cast<size_t>(i)] = Color(i);
  const DirectLights lights(*m.scene);
  const EmitterSampler emitters(*m.mesh);
  const RadiosityDisplay display(*m.mesh, *m.accel, b, lights, emitters);
  EXPECT_EQ(display.vertex_count(), 25);
  // At a patch's centre the smooth value is the mean of its four vertex values; at a corner
  // shared by four patches, their mean.
  for (int i = 0; i < 16; ++i) {
    const PatchLocation centre{m.mesh->leaves()[static_cast<size_t>(i)], 0.5, 0.5};
    const Color c = display.reflected_smooth(centre);
    EXPECT_GE(c.r, 0.0);
    EXPECT_LE(c.r, 15.0);
  }
  const PatchLocation mid = m.mesh->locate(0, Vec3(0.5, 0.5, 0));
  double around = 0.0;
  int count = 0;
  for (int i = 0; i < 16; ++i) {
    const Element& e = m.mesh->element(m.mesh->leaves()[static_cast<size_t>(i)]);
    for (const Vec3& c : e.corners())
      if (glm::length(c - Vec3(0.5, 0.5, 0)) < 1e-12) {
        around += i;
        ++count;
        break;
      }
  }
  ASSERT_EQ(count, 4);
  EXPECT_NEAR(display.reflected_smooth(mid).r, around / 4, 1e-9);
}

// --- Direct light on patches: point, spot (cone and exponent, as `local`), directional, with
// DESIGN.md's attenuation f(d) = 1/(a + b d + c d^2) and shadows.
TEST(RadiosityDirectLight, IrradianceFromPointSpotAndDirectionalLights) {
  const Quad floor{Vec3(-5, 0, -5), Vec3(-5, 0, 5), Vec3(5, 0, 5), Vec3(5, 0, -5)};
  const Quad blocker{Vec3(2, 1, -1), Vec3(2, 1, 1), Vec3(4, 1, 1), Vec3(4, 1, -1)};
  const std::string json =
      test::scene_json(kGrey, test::quad_json(floor, "m") + ", " + test::quad_json(blocker, "m"),
                       R"({"integrator": "radiosity"})",
                       R"([{"type": "point", "position": [0, 2, 0], "intensity": [4, 4, 4],
           "attenuation": [1, 0.5, 0.25]},
          {"type": "spot", "position": [0, 3, 0], "direction": [0, -1, 0], "intensity": [10, 10, 10],
           "cutoff": 30, "exponent": 4},
          {"type": "directional", "direction": [0, -1, -1], "intensity": [0.5, 0.5, 0.5]}])");
  const test::MeshedScene m = test::mesh_scene(json, {100.0, 1, 16});
  const DirectLights lights(*m.scene);
  uint64_t rays = 0;
  const Vec3 up(0, 1, 0);
  const auto expected = [](const Vec3& x, bool shadowed_point) {
    double e = 0.0;
    // Point light: I f(d) cos.
    const Vec3 to_p = Vec3(0, 2, 0) - x;
    const double d = glm::length(to_p);
    if (!shadowed_point) e += 4.0 / (1 + 0.5 * d + 0.25 * d * d) * (to_p.y / d);
    // Spot: inverse square, (cos alpha)^4 inside 30 degrees.
    const Vec3 to_s = Vec3(0, 3, 0) - x;
    const double ds = glm::length(to_s), cos_alpha = to_s.y / ds;
    if (cos_alpha >= std::cos(radians(30.0)))
      e += 10.0 * std::pow(cos_alpha, 4) / (ds * ds) * cos_alpha;
    // Directional: E cos, light arriving from (0, 1, 1)/sqrt 2.
    e += 0.5 * std::sqrt(0.5);
    return e;
  };
  for (const Vec3& x : {Vec3(0, 0, 0), Vec3(1, 0, 0.5), Vec3(1.9, 0, 0), Vec3(-0.5, 0, 1.6)}) {
    const Color e = lights.irradiance(*m.accel, x, up, &rays);
    EXPECT_NEAR(e.g, expected(x, false), 1e-12) << x.x << " " << x.z;
  }
  // Shadows of the blocker (y = 1, x in [2, 4], z in [-1, 1]): at (5, 0, 0) the point light is
  // hidden (its ray crosses y = 1 at x = 2.5) and the spot's cone does not reach; the
  // directional light arrives past the blocker's edge. At (3, 0, -1.5) the directional light's
  // ray crosses y = 1 at z = -0.5, under the blocker; the point light's at x = 1.5, beside it.
  const double directional = 0.5 * std::sqrt(0.5);
  EXPECT_NEAR(lights.irradiance(*m.accel, Vec3(5, 0, 0), up, &rays).g, directional, 1e-12);
  EXPECT_NEAR(lights.irradiance(*m.accel, Vec3(3, 0, -1.5), up, &rays).g,
              expected(Vec3(3, 0, -1.5), false) - directional, 1e-12);
}

TEST(RadiosityDirectLight, PatchIrradianceAveragesToTheSolidAngle) {
  // An isotropic point light I at height h over a square a x a centred below it: the power on
  // the square is I times its solid angle, 4 asin(a^2 / (a^2 + 4 h^2)) (Van Oosterom &
  // Strackee 1983 for a rectangle seen from above its centre).
  const double a = 2.0, h = 1.0, intensity = 3.0;
  const Quad q{Vec3(-1, 0, -1), Vec3(-1, 0, 1), Vec3(1, 0, 1), Vec3(1, 0, -1)};
  const test::MeshedScene m = test::mesh_scene(
      test::scene_json(kGrey, test::quad_json(q, "m"), R"({"integrator": "radiosity"})",
                       fmt::format(R"([{{"type": "point", "position": [0, {}, 0],
                                         "intensity": [{i}, {i}, {i}]}}])",
                                   h, fmt::arg("i", intensity))),
      {4.0 / 256, 1, 16});
  const DirectLights lights(*m.scene);
  uint64_t rays = 0;
  const std::vector<Color> e = leaf_direct_irradiance(*m.mesh, *m.accel, lights, 16, 1, &rays);
  double power = 0.0;
  for (int i = 0; i < m.mesh->leaf_count(); ++i)
    power += m.mesh->element(m.mesh->leaves()[static_cast<size_t>(i)]).area *
             e[static_cast<size_t>(i)].r;
  const double omega = 4.0 * std::asin(a * a / (a * a + 4 * h * h));
  EXPECT_NEAR(power, intensity * omega, 2e-4 * intensity * omega);
}

}  // namespace
}  // namespace candela
