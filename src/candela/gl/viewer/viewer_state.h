// The viewer's state, shared by its frame loop (viewer.cpp) and its panels (viewer_panels.cpp).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "candela/gl/gl_renderer.h"
#include "candela/gl/viewer/cpu_preview.h"
#include "candela/gl/viewer/orbit_camera.h"

namespace candela {

struct ViewerState {
  Scene scene;  // edited in place; scene.camera follows the orbit camera
  std::unique_ptr<OrbitCamera> orbit;
  std::unique_ptr<GlSceneRenderer> renderer;
  Vec3 centre{0.0};  // of the scene's bounds: the axis lights orbit about
  int selected_light = -1;
  int orbit_light = -1;
  float orbit_degrees_per_frame = 2.0f;
  bool per_pixel = false;
  bool cpu_on = false;
  std::string cpu_integrator = "local";
  CpuPreview preview;
  std::string cpu_status;
  std::string gl_description;
  double frame_ms = 0.0;  // smoothed
  char save_path[512] = "edited_scene.json";
  std::string save_message;
  // Set by the panels, consumed by the frame loop.
  bool lights_changed = false;
  bool materials_changed = false;
  bool view_changed = true;
  bool save_requested = false;
};

// Draws the ImGui panels (inside an ImGui frame) and records what changed in `state`.
void draw_viewer_panels(ViewerState& state);

// Integrators that render on the CPU (every registered one except `gl`).
std::vector<std::string> cpu_integrator_names();

}  // namespace candela
