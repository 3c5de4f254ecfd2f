// Renders of imported Mitsuba 3 scenes checked against another path: a Mitsuba `point` light
// against the same scene written by hand in candela's format, and the image position of a sphere
// against Mitsuba's own projection formulas (camera handedness).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>

#include "../analytic/render_util.h"
#include "candela/core/math.h"
#include "candela/image/image_io.h"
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

// Where a point of a rectangle lands in Mitsuba's image (its camera formulas, inverted) and which
// texel Mitsuba looks up there (rectangle.cpp uv, to_uv, checkerboard.cpp; bitmap v = 0 at the
// top row), against candela's render of the imported scene under a light that shows the albedo.
struct MitsubaView {
  int width = 48, height = 32;
  double tan_half = std::tan(20 * kPi / 180);  // fov 40 along x
  // The camera at (0, 0, 5) looks at the origin, up +y: Mitsuba's frame is left = -x, up = +y,
  // dir = -z. Returns the point of z = 0 seen through the centre of pixel (px, py).
  Vec2 hit(int px, int py) const {
    const double sx = (px + 0.5) / width, sy = (py + 0.5) / height, aspect = double(width) / height;
    const double cx = 1 - 2 * sx, cy = (1 - 2 * sy) / aspect;  // inverse of perspective_projection
    const Vec3 d = cx * tan_half * Vec3(-1, 0, 0) + cy * tan_half * Vec3(0, 1, 0) + Vec3(0, 0, -1);
    return Vec2(5 * d.x, 5 * d.y);
  }
};

constexpr const char* kTextureScene = R"(<scene version="3.0.0">
  <sensor type="perspective"><float name="fov" value="40"/>
    <transform name="to_world"><lookat origin="0, 0, 5" target="0, 0, 0" up="0, 1, 0"/></transform>
    <film type="hdrfilm"><integer name="width" value="48"/><integer name="height" value="32"/></film></sensor>
  <shape type="rectangle"><transform name="to_world"><scale x="2" y="2"/></transform>
    <bsdf type="diffuse">{}</bsdf></shape>
  <emitter type="directional"><vector name="direction" x="0" y="0" z="-1"/><rgb name="irradiance" value="3.14159265358979"/></emitter>
</scene>)";

TEST(ImportMitsubaRender, CheckerboardLandsWhereMitsubaPutsIt) {
  const std::string path = write_file("checker.xml", fmt::format(kTextureScene, R"(
    <texture type="checkerboard" name="reflectance"><rgb name="color0" value="0.8, 0.1, 0.1"/>
      <rgb name="color1" value="0.1, 0.1, 0.8"/><transform name="to_uv"><scale x="3" y="2"/></transform></texture>)"));
  const MitsubaView view;
  const Rendered r = render(load(path), "local", 1, {"local.model=brdf"});
  int checked = 0;
  for (int py = 0; py < view.height; ++py)
    for (int px = 0; px < view.width; ++px) {
      const Vec2 p = view.hit(px, py) / 2.0;                          // rectangle-local
      const double u = 3 * (p.x / 2 + 0.5), v = 2 * (p.y / 2 + 0.5);  // uv, then to_uv
      const double fu = u - std::floor(u), fv = v - std::floor(v);
      auto near_edge = [](double f) { return f < 0.03 || f > 0.97 || std::abs(f - 0.5) < 0.03; };
      if (near_edge(fu) || near_edge(fv)) continue;
      const bool colour0 = (fu > 0.5) == (fv > 0.5);
      const Color c = r.film().pixel(px, py);
      EXPECT_EQ(c.r > c.b, colour0) << px << "," << py << " " << c.r << " " << c.b;
      ++checked;
    }
  EXPECT_GT(checked, view.width * view.height / 2);
}

TEST(ImportMitsubaRender, BitmapLandsWhereMitsubaPutsIt) {
  // A 2 x 2 PFM (rows stored bottom to top): top row red, green; bottom row blue, white.
  std::string pfm = "PF\n2 2\n-1.0\n";
  const float rows[2][2][3] = {{{0, 0, 1}, {1, 1, 1}}, {{1, 0, 0}, {0, 1, 0}}};  // bottom, top
  pfm.append(reinterpret_cast<const char*>(rows), sizeof(rows));
  write_file("quads.pfm", pfm);
  const std::string path = write_file("bitmap.xml", fmt::format(kTextureScene, R"(
    <texture type="bitmap" name="reflectance"><string name="filename" value="quads.pfm"/></texture>)"));
  const MitsubaView view;
  const Rendered r = render(load(path), "local", 1, {"local.model=brdf"});
  // Mitsuba's texel (i, j) of the 2 x 2 image, row j = 0 at the top, sits at uv = ((i + .5) / 2,
  // (j + .5) / 2), i.e. at rectangle-local (2 uv - 1) and world 2 (2 uv - 1) = (-1 or 1, -1 or 1).
  const Color texel[2][2] = {{Color(1, 0, 0), Color(0, 1, 0)}, {Color(0, 0, 1), Color(1, 1, 1)}};
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      const Vec2 world(2 * (2 * (i + 0.5) / 2 - 1), 2 * (2 * (j + 0.5) / 2 - 1));
      int best_x = 0, best_y = 0;
      double best = 1e9;
      for (int py = 0; py < view.height; ++py)
        for (int px = 0; px < view.width; ++px)
          if (const double d = glm::length(view.hit(px, py) - world); d < best) {
            best = d;
            best_x = px;
            best_y = py;
          }
      const Color c = r.film().pixel(best_x, best_y);
      for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(c[k], texel[j][i][k], 0.15)
            << "texel " << i << "," << j << " at pixel " << best_x << "," << best_y;
    }
}

// Bitterli's Cornell box (CC0) written as a Mitsuba 3 scene (rectangles, cubes with to_world
// matrices, an area emitter, lookat camera, max_depth 65) against the Tungsten render shipped with
// the scene (../shared/verify/cornell): the image mean within 1 % and every 8 x 8 block of a
// 64 x 64 render within 3 % of the reference averaged over the same pixels, each plus 5 standard
// errors.
TEST(ImportMitsubaRender, BitterliCornellBoxMatchesTheTungstenReference) {
  const std::string reference_path = std::string(CANDELA_SHARED_DIR) +
                                     "/verify/cornell/bitterli_cc0/cornell-box_TungstenRender.exr";
  if (!std::filesystem::exists(reference_path)) GTEST_SKIP() << reference_path << " not found";
  auto scene = load(kData + "cornell/cornell-box.xml");
  EXPECT_EQ(scene->render.max_depth, 64);  // Tungsten's max_bounces 64
  const int size = 64;
  scene->camera.width = scene->camera.height = size;
  const Rendered r = render(std::move(scene), "path", 64);
  const Image reference = read_image(reference_path);
  ASSERT_EQ(reference.width, 1024);
  const int f = reference.width / size;
  auto reference_mean = [&](int x0, int y0, int x1, int y1) {
    Color sum(0.0);
    for (int y = y0 * f; y < y1 * f; ++y)
      for (int x = x0 * f; x < x1 * f; ++x) sum += reference.at(x, y);
    return sum / double((x1 - x0) * (y1 - y0) * f * f);
  };
  const RegionEstimate all = image_estimate(r.film());
  const Color ref_all = reference_mean(0, 0, size, size);
  std::printf("cornell: mean (%.5f, %.5f, %.5f) vs Tungsten (%.5f, %.5f, %.5f)\n", all.mean.r,
              all.mean.g, all.mean.b, ref_all.r, ref_all.g, ref_all.b);
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(all.mean[c], ref_all[c], 0.01 * ref_all[c] + 5 * all.standard_error[c]) << c;
  double worst = 0;
  for (int by = 0; by < size; by += 8)
    for (int bx = 0; bx < size; bx += 8) {
      const RegionEstimate b = region_estimate(r.film(), bx, by, bx + 8, by + 8);
      const Color ref = reference_mean(bx, by, bx + 8, by + 8);
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(b.mean[c], ref[c], 0.03 * ref[c] + 5 * b.standard_error[c])
            << "block " << bx << "," << by << " channel " << c;
        worst = std::max(worst, std::abs(b.mean[c] / ref[c] - 1));
      }
    }
  std::printf("cornell: largest block difference %.2f %%\n", 100 * worst);
}

}  // namespace
}  // namespace candela::test
