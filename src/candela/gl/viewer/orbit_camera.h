// The viewer's camera: orbit about a target (left drag), pan (right or middle drag), zoom
// (scroll), starting from the scene's camera. Spherical coordinates about the target with +y up
// (or the scene camera's up).
#pragma once

#include "candela/scene/scene.h"

namespace candela {

class OrbitCamera {
 public:
  explicit OrbitCamera(const CameraDesc& scene_camera);
  // Drags in pixels of a window `height` pixels tall.
  void orbit(double dx, double dy);
  void pan(double dx, double dy, int height);
  void zoom(double steps);  // > 0: closer
  // The scene's camera moved to the current orbit, with the given image size.
  CameraDesc camera(int width, int height) const;
  Vec3 right() const;
  Vec3 up() const;
  double distance() const { return distance_; }
  void reset() { *this = OrbitCamera(start_); }

 private:
  CameraDesc start_;
  Vec3 target_, world_up_;
  double distance_, yaw_, pitch_;  // radians; yaw about world_up_, pitch above the horizon
  bool moved_ = false;             // false: camera() is the scene's camera exactly
};

}  // namespace candela
