// `candela view SCENE`: the interactive OpenGL viewer (src/candela/gl/viewer/viewer.h).
#include "candela/gl/viewer/viewer.h"
#include "commands.h"

namespace candela::cli {

void add_view_command(CLI::App& app, ViewOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "view",
      "open the scene in an OpenGL window with panels for the camera, lights and materials");
  cmd->add_option("scene", o.viewer.scene, "scene file (JSON, DESIGN.md section 2)")->required();
  cmd->add_option("--set", o.viewer.set,
                  "integrator setting NAME.KEY=VALUE, e.g. gl.per_pixel=true");
  cmd->add_flag("--gl-per-pixel", o.per_pixel, "start with per-fragment (GLSL) lighting");
  cmd->add_option("--size", o.size, "window size WIDTH,HEIGHT (default: the camera's resolution)")
      ->delimiter(',')
      ->expected(2)
      ->check(CLI::Range(16, 16384));
  cmd->add_option("--frames", o.viewer.frames, "render this many frames, then exit")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--screenshot", o.viewer.screenshot,
                  "with --frames: write the window's content after the last frame (PNG)");
  cmd->add_option("--save", o.viewer.save,
                  "with --frames: save the edited scene to this JSON file and the image beside it "
                  "(.png), as the Save button does");
  cmd->add_option("--orbit-light", o.viewer.orbit_light,
                  "move light N (index in /lights) on a circle about the scene's vertical axis "
                  "(exercise 6.3)");
  cmd->add_option("--orbit-speed", o.viewer.orbit_degrees_per_frame,
                  "degrees per frame of --orbit-light (default 2)");
  cmd->add_flag("--hide-ui", o.viewer.hide_ui, "no panels (the window shows the scene only)");
  cmd->add_option("--cpu", o.viewer.cpu,
                  "show the progressive CPU render of this integrator (local, whitted, path, ...)");
}

int run_view(ViewOptions& o) {
  if (o.per_pixel) o.viewer.set.push_back("gl.per_pixel=true");
  if (o.size.size() == 2) {
    o.viewer.width = o.size[0];
    o.viewer.height = o.size[1];
  }
  if ((!o.viewer.screenshot.empty() || !o.viewer.save.empty()) && o.viewer.frames == 0)
    o.viewer.frames = 1;
  return run_viewer(o.viewer);
}

}  // namespace candela::cli
