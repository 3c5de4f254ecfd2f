// OpenGL projection and modelview matrices from a candela camera, built so that GL's pixel
// centres coincide with the rays Camera::generate_ray shoots through them (DESIGN.md section 2):
// GL window pixel (x, H-1-y) has its centre at NDC ((x+0.5)/W*2-1, 1-(y+0.5)/H*2), which is
// candela's pixel (x, y) once the rows read back bottom-up are flipped (OpenGL 2.1 section
// 2.11.1, the viewport transformation).
#pragma once

#include <glm/mat4x4.hpp>

#include "candela/geometry/accel.h"
#include "candela/scene/scene.h"

namespace candela {

struct GlView {
  glm::dmat4 projection{1.0};
  glm::dmat4 view{1.0};  // world -> eye: gluLookAt(position, look_at, up)
};

// `bounds`: the scene's bounding box, which sets the near and far planes. `offset`: where in each
// pixel the sample falls, in [0,1)^2 (0.5, 0.5 = the centre). A thin lens is ignored (OpenGL is
// a pinhole).
GlView make_gl_view(const CameraDesc& camera, const Bounds3& bounds,
                    const Vec2& offset = Vec2(0.5));

// Loads the view's matrices into GL_PROJECTION and GL_MODELVIEW.
void load_gl_view(const GlView& view);

}  // namespace candela
