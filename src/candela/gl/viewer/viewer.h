// `candela view SCENE`: the scene in a GLFW window through OpenGL (the `gl` backend's renderer,
// fixed-function or per fragment) with Dear ImGui panels: orbit / pan / zoom camera, every light
// movable (drag with shift in the view, or sliders) and animatable on a circle (the seed
// chapter's exercise 6.3), every material's k_a, k_d, k_s, n_s editable, a progressive CPU
// render of the current view with any CPU integrator, and Save (scene JSON with the edits + the
// image). `--screenshot F --frames N` renders N frames and writes the window's content, for tests
// under xvfb-run.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace candela {

struct ViewerOptions {
  std::string scene;
  std::vector<std::string> set;  // NAME.KEY=VALUE overrides (gl.per_pixel=true, ...)
  int width = 0, height = 0;     // window size; 0: the camera's resolution
  int frames = 0;                // > 0: stop after this many frames
  std::string screenshot;        // with frames: write the window's content after the last frame
  std::string save;              // with frames: save the scene (PATH) and image (PATH.png) at exit
  std::optional<int> orbit_light;
  double orbit_degrees_per_frame = 2.0;
  bool hide_ui = false;
  std::string cpu;  // start with this CPU integrator's progressive render shown
};

// Returns the exit status; throws InputError for bad options, a bad scene, or no window.
int run_viewer(const ViewerOptions& options);

}  // namespace candela
