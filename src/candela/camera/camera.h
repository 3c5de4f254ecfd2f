// Cameras of DESIGN.md section 2: perspective (pinhole or thin lens) with a full vertical field
// of view, and orthographic. Right-handed like OpenGL's gluLookAt: right = forward x up.
#pragma once

#include "candela/geometry/ray.h"
#include "candela/scene/scene.h"

namespace candela {

class Camera {
 public:
  explicit Camera(const CameraDesc& desc);

  // The ray through film position (px, py) in pixel units (pixel (x, y) spans [x, x+1) x
  // [y, y+1), row 0 at the top; its centre is (x+0.5, y+0.5)). `lens` in [0,1)^2 picks the
  // point on a thin lens (ignored for a pinhole).
  Ray generate_ray(double px, double py, const Vec2& lens = Vec2(0.5)) const;

  const Vec3& position() const { return desc_.position; }
  const Vec3& forward() const { return forward_; }
  // The viewer direction of OpenGL's infinite viewer (LOCAL_VIEWER = FALSE): (0, 0, 1) in eye
  // coordinates, i.e. -forward in world space.
  Vec3 infinite_viewer_direction() const { return -forward_; }
  const CameraDesc& desc() const { return desc_; }

 private:
  CameraDesc desc_;
  Vec3 forward_, right_, up_;
  double half_height_;  // tan(fov/2) (perspective) or height/2 (orthographic)
  double aspect_;
  double focus_distance_;
};

}  // namespace candela
