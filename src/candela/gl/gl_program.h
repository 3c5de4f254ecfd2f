// A linked GLSL program, with the generic vertex attributes candela's geometry carries bound to
// fixed locations (location 0 stays gl_Vertex in the compatibility profile).
#pragma once

#include <string>

namespace candela {

// Generic vertex attributes set by the geometry display lists (gl_geometry.cpp): the OpenGL
// material of each vertex for the per-fragment program, and the radiosity corner values.
enum GlAttribute : unsigned {
  kAttrAmbient = 1,        // a_cm
  kAttrDiffuse = 2,        // d_cm
  kAttrSpecular = 3,       // (s_cm, s_rm)
  kAttrEmissionFront = 4,  // e_cm of the front side
  kAttrEmissionBack = 5,   // e_cm of the back side
  kAttrSkipLights = 6,     // bit i set: light i stands for this shape's own emission
  kAttrCorner0 = 7,        // radiosity display: the patch's corner values and (u, v) in it
  kAttrCorner1 = 8,
  kAttrCorner2 = 9,
  kAttrCorner3 = 10,
  kAttrPatchUv = 11,  // (u, v, 1 if triangle else 0)
};

class GlProgram {
 public:
  // Compiles and links; throws InputError with the GLSL compiler's log on failure.
  GlProgram(const std::string& vertex_source, const std::string& fragment_source);
  ~GlProgram();
  GlProgram(const GlProgram&) = delete;
  GlProgram& operator=(const GlProgram&) = delete;
  unsigned id() const { return program_; }
  void set_int(const char* name, int value) const;

 private:
  unsigned program_ = 0;
};

}  // namespace candela
