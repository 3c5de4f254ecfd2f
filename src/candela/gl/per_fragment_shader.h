// GLSL 1.20 (compatibility profile) sources of the per-fragment mode (`gl.per_pixel`): the
// OpenGL 2.1 lighting equation (spec section 2.14.1; the seed chapter's section 6.3.4) evaluated
// per fragment from the same GL light state the fixed-function pipeline uses (gl_LightSource[],
// gl_LightModel), with the material of each vertex as generic attributes (gl_program.h).
#pragma once

#include <string>

namespace candela {

std::string per_fragment_vertex_source();
// `light_count` lights (GL_LIGHT0 ..), `local_viewer` and `two_sided` as
// GL_LIGHT_MODEL_LOCAL_VIEWER and GL_LIGHT_MODEL_TWO_SIDE; `fog` is the GLSL of gl_fog.h's
// fog_glsl() (the function fogged()).
std::string per_fragment_fragment_source(int light_count, bool local_viewer, bool two_sided,
                                         const std::string& fog);

}  // namespace candela
