// Cameras of DESIGN.md section 2: the pixel-centre convention, the vertical field of view,
// orthographic extent, and the thin lens focusing on its plane of focus.
#include <gtest/gtest.h>

#include "candela/camera/camera.h"

namespace candela {
namespace {

CameraDesc desc() {
  CameraDesc d;
  d.position = Vec3(1, 2, 3);
  d.look_at = Vec3(1, 2, -7);  // forward -z, distance 10
  d.up = Vec3(0, 1, 0);
  d.fov_deg = 60.0;
  d.width = 200;
  d.height = 100;
  return d;
}

TEST(Camera, PerspectiveEdgesSpanTheVerticalFieldOfView) {
  const Camera cam(desc());
  // The top edge of the film (py = 0) at the centre column is at +fov/2 above forward.
  const Ray top = cam.generate_ray(100.0, 0.0);
  EXPECT_NEAR(std::acos(glm::dot(top.direction, Vec3(0, 0, -1))), radians(30.0), 1e-12);
  EXPECT_GT(top.direction.y, 0.0);
  // The right edge (px = W) is at atan(aspect tan(fov/2)) to the right, towards +x
  // (right = forward x up).
  const Ray right = cam.generate_ray(200.0, 50.0);
  EXPECT_NEAR(std::atan2(right.direction.x, -right.direction.z),
              std::atan(2.0 * std::tan(radians(30.0))), 1e-12);
  // Pixel (x, y) has its centre at NDC ((x+0.5)/W*2-1, 1-(y+0.5)/H*2).
  const Ray centre = cam.generate_ray(99.5 + 0.5, 49.5 + 0.5);
  EXPECT_NEAR(glm::length(centre.direction - Vec3(0, 0, -1)), 0.0, 1e-15);
}

TEST(Camera, OrthographicRaysAreParallelAndSpanTheHeight) {
  CameraDesc d = desc();
  d.type = CameraDesc::Type::kOrthographic;
  d.ortho_height = 4.0;
  const Camera cam(d);
  const Ray a = cam.generate_ray(0.0, 0.0), b = cam.generate_ray(200.0, 100.0);
  EXPECT_EQ(a.direction, Vec3(0, 0, -1));
  EXPECT_EQ(b.direction, Vec3(0, 0, -1));
  EXPECT_NEAR(a.origin.y - b.origin.y, 4.0, 1e-12);
  EXPECT_NEAR(b.origin.x - a.origin.x, 8.0, 1e-12);  // aspect 2
}

TEST(Camera, ThinLensRaysThroughOneFilmPointMeetOnThePlaneOfFocus) {
  CameraDesc d = desc();
  d.lens_radius = 0.5;
  d.focus_distance = 6.0;
  const Camera cam(d);
  const Ray pinhole = Camera(desc()).generate_ray(37.25, 81.5);
  const Vec3 focus = pinhole.at(6.0 / glm::dot(pinhole.direction, Vec3(0, 0, -1)));
  for (const Vec2 u : {Vec2(0.1, 0.2), Vec2(0.9, 0.5), Vec2(0.4, 0.95)}) {
    const Ray r = cam.generate_ray(37.25, 81.5, u);
    EXPECT_GT(glm::length(r.origin - d.position), 1e-3);  // leaves from the lens, not the pinhole
    EXPECT_LE(glm::length(r.origin - d.position), 0.5 + 1e-12);
    const double t = (focus.z - r.origin.z) / r.direction.z;
    EXPECT_NEAR(glm::length(r.at(t) - focus), 0.0, 1e-12);
  }
}

}  // namespace
}  // namespace candela
