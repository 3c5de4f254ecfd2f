// Tungsten's "camera", "integrator" and "renderer" objects -> candela "camera" and "render".
#pragma once

#include "candela/scene/importers/tungsten/tungsten_context.h"

namespace candela::tungsten {

// `camera` may be absent (Tungsten's default: a pinhole at the origin looking along +z, fov 60,
// 1000 x 563 pixels; src/core/cameras/Camera.cpp, PinholeCamera.cpp).
Json convert_camera(const std::optional<Node>& camera, Context& context);

// The candela "render" object from "integrator" and "renderer" (either may be absent).
Json convert_render_settings(const std::optional<Node>& integrator,
                             const std::optional<Node>& renderer, Context& context);

// Tungsten's fov is the full horizontal angle (PinholeCamera::precompute: the image plane spans
// x in [-1, 1] at distance 1/tan(fov/2), y in [-H/W, H/W]); candela's is vertical:
// tan(v/2) = tan(h/2) H / W.
double vertical_fov_degrees(double horizontal_degrees, int width, int height);

}  // namespace candela::tungsten
