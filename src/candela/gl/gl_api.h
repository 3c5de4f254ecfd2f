// The OpenGL headers, with every entry point declared. On Linux with glvnd, libOpenGL / libGL
// export all of them (GL 2.1 core + ARB extensions), so no loader is needed
// (../shared/notes/opengl.md, "GL loaders").
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
