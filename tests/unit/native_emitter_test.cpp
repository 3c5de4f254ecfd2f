// Emissive faces light every other face of their own mesh in `local` and `whitted`: Morgan
// McGuire's OBJ Cornell box has its light in the same object as its walls. Only the emitter's
// own region (its flat panel) is left out (lights/local_lights.h, EmitterRegions).
//
// Checked two ways: a floor pixel against the closed form of the stand-in light that `local`
// uses for a flat emitter (docs/SCENE_FORMAT.md section 4.1: a spot light at the panel's
// centroid, I(theta) = L_e A cos(theta), attenuation 1/d^2), and the whole image against the
// same box written as two files (walls + light), which must agree bit for bit.
#include <cmath>

#include "candela/camera/camera.h"
#include "candela/geometry/accel.h"
#include "candela/job/render_job.h"
#include "candela/lights/local_lights.h"
#include "scene_test_util.h"

namespace candela::test {
namespace {

const std::string kData = CANDELA_SOURCE_DIR "/tests/data/obj/";

// The box (tests/data/obj/cornell_one.obj): the light panel is 0.5 x 0.5 at y = 1.5 facing
// down, L_e = 4; the walls are phong with k_d = 0.5 (white), k_s = 0, k_a = 0.
constexpr double kPanelY = 1.5, kPanelArea = 0.25, kLe = 4.0, kWhite = 0.5;

J cornell_scene(const std::vector<std::string>& files, const std::string& integrator,
                const std::string& settings) {
  J scene = J::parse(R"({
    "camera": {"position": [0, 1, 3.4], "look_at": [0, 1, 0], "fov": 45, "resolution": [32, 32]},
    "render": {"spp": 1},
    "ambient": 0,
    "shapes": []
  })");
  scene["render"]["integrator"] = integrator;
  scene["render"][integrator] = J::parse(settings);
  for (const std::string& f : files) scene["shapes"].push_back({{"type", "obj"}, {"file", f}});
  return scene;
}

std::unique_ptr<Film> render(const J& json) {
  Scene scene = load(json, kData + "scene.json");
  RenderControl control;
  return std::move(render_scene(scene, control).film);
}

// The floor point seen through the centre of pixel (x, y), from the camera ray and the plane
// y = 0 (not from the renderer's intersector).
Vec3 floor_point(const J& json, int x, int y) {
  const Scene scene = load(json, kData + "scene.json");
  const Ray ray = Camera(scene.camera).generate_ray(x + 0.5, y + 0.5);
  const double t = -ray.origin.y / ray.direction.y;
  return ray.origin + t * ray.direction;
}

// `local`'s stand-in of the panel seen from floor point p (brdf model: L = f_r E with
// f_r = k_d / pi and E = I cos(theta_l) cos(theta_i) / d^2, I = L_e A; both cosines are
// panel height / d).
double closed_form_floor(const Vec3& p) {
  const Vec3 centroid(0.0, kPanelY, 0.0);
  const double d = glm::length(centroid - p);
  const double cos_l = kPanelY / d, cos_i = kPanelY / d;
  return kWhite / kPi * kLe * kPanelArea * cos_l * cos_i / (d * d);
}

void expect_identical(const Film& a, const Film& b) {
  int differing = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x)
      if (a.pixel(x, y) != b.pixel(x, y)) ++differing;
  EXPECT_EQ(differing, 0);
}

TEST(NativeEmitter, OneObjCornellBoxIsLitInLocalAndWhitted) {
  for (const std::string integrator : {"local", "whitted"}) {
    SCOPED_TRACE(integrator);
    // whitted with one area sample is `local` plus shadow rays (none blocked here).
    const std::string brdf =
        integrator == "local" ? R"({"model": "brdf"})" : R"({"model": "brdf", "area_samples": 1})";
    const J one = cornell_scene({"cornell_one.obj"}, integrator, brdf);
    const auto film = render(one);
    // A floor pixel in the bottom rows, in front of the panel's foot.
    const int x = 16, y = 29;
    const Vec3 p = floor_point(one, x, y);
    ASSERT_NEAR(p.y, 0.0, 1e-12);
    ASSERT_LT(std::abs(p.x), 1.0);
    ASSERT_LT(std::abs(p.z), 1.0);
    const double expected = closed_form_floor(p);
    const Color got = film->pixel(x, y);
    std::printf("%s: floor pixel (%d, %d) at (%.4f, 0, %.4f): %.7g, closed form %.7g\n",
                integrator.c_str(), x, y, p.x, p.z, got.r, expected);
    EXPECT_GT(expected, 0.03);  // lit: before, the walls of the light's own mesh were black
    EXPECT_NEAR(got.r, expected, 1e-6 * expected);
    EXPECT_EQ(got.r, got.g);
    EXPECT_EQ(got.r, got.b);

    // The same box as two files gives the same image, bit for bit, in both local models.
    const std::string opengl = integrator == "local" ? R"({"model": "opengl"})"
                                                     : R"({"model": "opengl", "area_samples": 1})";
    for (const std::string& settings : {brdf, opengl}) {
      const auto joined = render(cornell_scene({"cornell_one.obj"}, integrator, settings));
      const auto split =
          render(cornell_scene({"cornell_walls.obj", "cornell_light.obj"}, integrator, settings));
      expect_identical(*joined, *split);
    }
  }
}

TEST(NativeEmitter, WhittedAreaSamplesLightTheirOwnMesh) {
  // With 256 area samples the panel is N points on its surface; the joined and split boxes agree
  // bit for bit, and the floor is lit.
  const std::string settings = R"({"model": "brdf", "area_samples": 256, "shadows": true})";
  const auto joined = render(cornell_scene({"cornell_one.obj"}, "whitted", settings));
  const auto split =
      render(cornell_scene({"cornell_walls.obj", "cornell_light.obj"}, "whitted", settings));
  expect_identical(*joined, *split);
  // N stratified points estimate the area integral of the panel's radiance, whose exact value at
  // a point is Lambert's polygon formula (Cohen & Wallace, Radiosity and Realistic Image
  // Synthesis, 1993, eq. 4.20): E = L_e/2 sum_i angle_i (n . unit(r_i x r_{i+1})), r_i the
  // vectors from the point to the panel's corners, counter-clockwise as seen from the point.
  const J json = cornell_scene({"cornell_one.obj"}, "whitted", settings);
  const Vec3 p = floor_point(json, 16, 29);
  const Vec3 corners[4] = {{-0.25, kPanelY, -0.25},
                           {-0.25, kPanelY, 0.25},
                           {0.25, kPanelY, 0.25},
                           {0.25, kPanelY, -0.25}};
  double sum = 0.0;
  for (int i = 0; i < 4; ++i) {
    const Vec3 a = corners[i] - p, b = corners[(i + 1) % 4] - p;
    const Vec3 c = glm::cross(a, b);
    const double angle = std::acos(glm::dot(a, b) / (glm::length(a) * glm::length(b)));
    sum += angle * glm::dot(Vec3(0, 1, 0), c / glm::length(c));
  }
  const double exact = kWhite / kPi * kLe * std::abs(sum) / 2.0;
  const double got = joined->pixel(16, 29).r;
  std::printf("whitted, 256 area samples: floor pixel %.7g, exact (Lambert) %.7g, point %.7g\n",
              got, exact, closed_form_floor(p));
  EXPECT_NEAR(got, exact, 0.005 * exact);
}

TEST(NativeEmitter, ThePanelDoesNotLightItself) {
  // The panel's own pixels show its emission only: k_d = 0 there anyway, so look at the lights
  // that skip it: none of the panel's stand-ins is counted at a hit on the panel.
  Scene scene = load(cornell_scene({"cornell_one.obj"}, "local", "{}"), kData + "scene.json");
  const EmitterRegions regions(scene);
  const std::vector<LocalLight> lights = make_local_lights(scene);
  ASSERT_EQ(lights.size(), 1u);
  const auto& mesh = std::get<TriangleMeshShape>(scene.shapes[0].geometry);
  int own = 0, lit = 0;
  for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t) {
    const bool emissive = !is_black(scene.materials[material_of_triangle(mesh, t)].emission);
    EXPECT_EQ(regions.is_own(lights[0], 0, t), emissive) << t;
    (emissive ? own : lit) += 1;
  }
  EXPECT_EQ(own, 2);   // the panel's two triangles
  EXPECT_EQ(lit, 10);  // the five walls
}

}  // namespace
}  // namespace candela::test
