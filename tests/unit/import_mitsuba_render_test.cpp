// Renders of imported Mitsuba 3 scenes checked against another path: a Mitsuba `point` light
// against the same scene written by hand in candela's format, and the image position of a sphere
// against Mitsuba's own projection formulas (camera handedness).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "../analytic/render_util.h"
#include "candela/core/math.h"
#include "candela/scene/scene_json.h"
#include "import_mitsuba_test_util.h"

namespace candela::test {
namespace {

const std::string kData = std::string(CANDELA_SOURCE_DIR) + "/tests/data/import/mitsuba/";

std::unique_ptr<Scene> load(const std::string& path) {
  return std::make_unique<Scene>(load_scene(path));
}

// point_light.xml (Mitsuba: intensity 10 W/sr, max_depth 3, fov 50 along y) and point_light.json
// (candela: intensity 10, max_depth 2, vertical fov 50) describe the same scene.
TEST(ImportMitsubaRender, PointLightIntensityEqualsCandelasOwnScene) {
  const Scene imported = load_scene(kData + "point_light.xml");
  const Scene native = load_scene(kData + "point_light.json");
  EXPECT_EQ(imported.render.max_depth, native.render.max_depth);
  EXPECT_EQ(imported.render.spp, native.render.spp);
  EXPECT_NEAR(imported.camera.fov_deg, native.camera.fov_deg, 1e-12);
  EXPECT_EQ(imported.format, "mitsuba3");

  // Deterministic: local's physical model with shadows through the pixel centres (spp 1) is the
  // direct light of a point light, f_r I cos / d^2, pixel for pixel.
  const std::vector<std::string> brdf = {"local.model=brdf", "local.shadows=true"};
  const Rendered a = render(load(kData + "point_light.xml"), "local", 1, brdf);
  const Rendered b = render(load(kData + "point_light.json"), "local", 1, brdf);
  ASSERT_EQ(a.film().width(), 32);
  double total = 0;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      const Color pa = a.film().pixel(x, y), pb = b.film().pixel(x, y);
      total += pb.r;
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(pa[c], pb[c], 1e-9 * std::max(1.0, pb[c])) << x << "," << y;
    }
  EXPECT_GT(total, 1.0);  // the light does reach the floor

  // Monte Carlo: path with interreflection, same seed, within 1 % of the mean and 3 % per 8 x 8
  // block, plus 5 standard errors.
  const Rendered pa = render(load(kData + "point_light.xml"), "path", 64);
  const Rendered pb = render(load(kData + "point_light.json"), "path", 64);
  expect_agreement(pb.film(), pa.film(), "mitsuba point light vs candela");
}

// Mitsuba's camera looks along +z of to_world with +y up; perspective_projection maps the
// camera's +x to the LEFT of the image (scale -0.5): a point p in camera space lands at
//   sample = (1/2 - p.x / (2 p.z tan(fx/2)),  1/2 - aspect p.y / (2 p.z tan(fx/2)))
// (sensor.h perspective_projection, transform.h perspective), sample (0, 0) the top left.
TEST(ImportMitsubaRender, CameraHandednessPutsTheSphereWhereMitsubaDoes) {
  const int width = 48, height = 32;
  const double fov_x = 40;
  const Vec3 origin(1, 1, 5), target(0, 0, 0), up(0.3, 1, 0), centre(1.2, 0.6, 0);
  const std::string path = write_file("hand.xml", fmt::format(R"(<scene version="3.0.0">
    <sensor type="perspective"><float name="fov" value="{}"/>
      <transform name="to_world"><lookat origin="1, 1, 5" target="0, 0, 0" up="0.3, 1, 0"/></transform>
      <film type="hdrfilm"><integer name="width" value="{}"/><integer name="height" value="{}"/></film></sensor>
    <shape type="sphere"><point name="center" x="1.2" y="0.6" z="0"/><float name="radius" value="0.15"/>
      <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.1, 0.1"/></bsdf></shape>
    <emitter type="point"><point name="position" x="1" y="1" z="5"/><rgb name="intensity" value="20"/></emitter>
    </scene>)",
                                                              fov_x, width, height));
  // Mitsuba's frame (transform.h look_at), by hand.
  const Vec3 dir = glm::normalize(target - origin);
  const Vec3 left = glm::normalize(glm::cross(up, dir));
  const Vec3 new_up = glm::cross(dir, left);
  const Vec3 q = centre - origin;
  const Vec3 p(glm::dot(q, left), glm::dot(q, new_up), glm::dot(q, dir));
  const double t = std::tan(fov_x / 2 * kPi / 180), aspect = double(width) / height;
  const double expect_x = (0.5 - p.x / (2 * p.z * t)) * width;
  const double expect_y = (0.5 - aspect * p.y / (2 * p.z * t)) * height;
  ASSERT_GT(expect_x, width / 2.0 + 3);  // an asymmetric test: right of centre, above it
  ASSERT_LT(expect_y, height / 2.0 - 3);

  const Rendered r = render(load(path), "local", 1);
  double sx = 0, sy = 0, n = 0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const Color c = r.film().pixel(x, y);
      if (c.r > 0 && c.r > 3 * c.g) {
        sx += x + 0.5;
        sy += y + 0.5;
        ++n;
      }
    }
  ASSERT_GT(n, 4);
  EXPECT_NEAR(sx / n, expect_x, 1.0);
  EXPECT_NEAR(sy / n, expect_y, 1.0);
}

}  // namespace
}  // namespace candela::test
