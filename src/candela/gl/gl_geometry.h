// The scene's shapes as OpenGL geometry, compiled into a display list: triangles with normals,
// and before each run of them the material as glMaterialfv (front and back, for the
// fixed-function pipeline) and as generic attributes (gl_program.h, for the per-fragment
// program). Spheres are tessellated into `stacks` x 2 `stacks` quads of a UV sphere with their
// exact normals; meshes keep their vertex normals (or the face normal when they have none).
// Textured colours are evaluated at each vertex (OpenGL interpolates them).
#pragma once

#include <vector>

#include "candela/lights/local_lights.h"
#include "candela/scene/scene.h"

namespace candela {

class GlGeometry {
 public:
  // `lights`: light i is switched off while drawing the faces of the emitter region it stands
  // for (local_lights.h, EmitterRegions; the `local` integrator does the same), and lights the
  // other faces of that shape. `max_shininess`: materials with
  // a larger OpenGL exponent are drawn with this one (fixed-function OpenGL accepts [0, 128]).
  GlGeometry(const Scene& scene, const std::vector<LocalLight>& lights, int stacks,
             double max_shininess);
  ~GlGeometry();
  GlGeometry(const GlGeometry&) = delete;
  GlGeometry& operator=(const GlGeometry&) = delete;

  void draw() const;
  size_t triangle_count() const { return triangles_; }

 private:
  unsigned list_ = 0;
  size_t triangles_ = 0;
};

// Materials whose OpenGL shininess exceeds `max_shininess`, as "'name' (n_s = 1e4)", for a
// warning.
std::vector<std::string> materials_above_shininess(const Scene& scene, double max_shininess);

}  // namespace candela
