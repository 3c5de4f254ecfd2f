// Top-level "fog" (DESIGN.md section 5): OpenGL 2.1's GL_FOG (specification section 3.10) for the
// OpenGL model of `local`, `whitted` and `gl`. Every key is optional and defaults to OpenGL's
// initial state (section 3.10 and table 6.8): mode exp, density 1, start 0, end 1, colour
// (0, 0, 0).
#include <fmt/format.h>

#include "candela/scene/scene_json_parts.h"

namespace candela::scene_json {

void read_fog(const Node& node, Scene& scene) {
  node.expect_object();
  node.check_keys({"mode", "color", "density", "start", "end"});
  Fog fog;
  if (const auto mode = node.optional("mode")) {
    const std::string m = mode->choice({"linear", "exp", "exp2"}, "fog mode");
    fog.mode = m == "linear" ? Fog::Mode::kLinear : m == "exp" ? Fog::Mode::kExp : Fog::Mode::kExp2;
  }
  // OpenGL clamps GL_FOG_COLOR to [0, 1] when it is set (section 3.10); a colour outside is
  // refused here rather than clamped silently.
  fog.color = node.colour_or("color", fog.color, closed(0.0, 1.0));
  // GL_FOG_DENSITY < 0 is GL_INVALID_VALUE (section 3.10).
  fog.density = node.number_or("density", fog.density, at_least(0.0));
  fog.start = node.number_or("start", fog.start);
  fog.end = node.number_or("end", fog.end);
  // Linear fog divides by end - start; OpenGL leaves end = start undefined.
  if (fog.mode == Fog::Mode::kLinear && fog.end == fog.start) {
    const Node at = node.has("end") ? node.child("end") : node;
    at.fail(
        fmt::format("linear fog needs end != start (both are {:g}): f = (end - z) / (end - "
                    "start)",
                    fog.start));
  }
  scene.fog = fog;
}

}  // namespace candela::scene_json
