#include "candela/gl/gl_radiosity.h"

#include "candela/gl/gl_api.h"
#include "candela/gl/headless_context.h"

namespace candela {

namespace {

const char* const kVertexSource = R"(#version 120
attribute vec3 a_corner0;
attribute vec3 a_corner1;
attribute vec3 a_corner2;
attribute vec3 a_corner3;
attribute vec3 a_patch_uv;
varying vec3 v_corner0;
varying vec3 v_corner1;
varying vec3 v_corner2;
varying vec3 v_corner3;
varying vec3 v_patch_uv;
void main() {
  v_corner0 = a_corner0;
  v_corner1 = a_corner1;
  v_corner2 = a_corner2;
  v_corner3 = a_corner3;
  v_patch_uv = a_patch_uv;
  gl_Position = ftransform();
}
)";

// The corner values are the same at every vertex of a patch, so their interpolation is constant;
// (u, v) is interpolated perspective-correctly, i.e. it is the point's (u, v) in the patch.
const char* const kFragmentSource = R"(#version 120
varying vec3 v_corner0;
varying vec3 v_corner1;
varying vec3 v_corner2;
varying vec3 v_corner3;
varying vec3 v_patch_uv;
void main() {
  float u = clamp(v_patch_uv.x, 0.0, 1.0);
  float v = clamp(v_patch_uv.y, 0.0, 1.0);
  vec3 c;
  if (v_patch_uv.z > 0.5) {
    float w0 = max(0.0, 1.0 - u - v);
    c = (w0 * v_corner0 + u * v_corner1 + v * v_corner2) / (w0 + u + v);
  } else {
    c = (1.0 - u) * (1.0 - v) * v_corner0 + u * (1.0 - v) * v_corner1 + u * v * v_corner2 +
        (1.0 - u) * v * v_corner3;
  }
  gl_FragColor = vec4(c, 1.0);
}
)";

void attribute(GlAttribute a, const Color& c) {
  glVertexAttrib3d(a, c.r, c.g, c.b);
}

void patch_vertex(const Vec3& p, double u, double v, bool triangle) {
  glVertexAttrib3d(kAttrPatchUv, u, v, triangle ? 1.0 : 0.0);
  glVertex3d(p.x, p.y, p.z);
}

}  // namespace

GlRadiosityGeometry::GlRadiosityGeometry(const RadiosityIntegrator& radiosity, bool smooth) {
  program_ = std::make_unique<GlProgram>(kVertexSource, kFragmentSource);
  const PatchMesh& mesh = radiosity.mesh();
  const RadiosityDisplay& display = radiosity.display();
  const Scene& scene = mesh.scene();
  list_ = glGenLists(1);
  glNewList(list_, GL_COMPILE);
  glBegin(GL_TRIANGLES);
  for (int leaf = 0; leaf < mesh.leaf_count(); ++leaf) {
    const Element& e = mesh.element(mesh.leaves()[static_cast<size_t>(leaf)]);
    const Surface& s = mesh.surfaces()[static_cast<size_t>(e.surface)];
    const Material& m = scene.materials[static_cast<size_t>(s.material)];
    // Emission leaves the front side only unless two-sided (DESIGN.md section 2), as in
    // RadiosityDisplay::radiance.
    const Color le = (!s.back || m.two_sided) ? m.emission : Color(0.0);
    const GlAttribute corners[4] = {kAttrCorner0, kAttrCorner1, kAttrCorner2, kAttrCorner3};
    for (int k = 0; k < 4; ++k) {
      const int corner = k < e.corner_count() ? k : 0;
      const Color b = smooth ? display.corner_value(leaf, corner) : display.reflected_flat(leaf);
      attribute(corners[k], le + b * kInvPi);
    }
    const auto c = e.corners();
    if (e.triangle) {
      patch_vertex(c[0], 0, 0, true);
      patch_vertex(c[1], 1, 0, true);
      patch_vertex(c[2], 0, 1, true);
    } else {
      const double uv[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
      for (int k : {0, 1, 2, 0, 2, 3}) patch_vertex(c[k], uv[k][0], uv[k][1], false);
    }
  }
  // Sides of the patch scene that have no patches (they cannot receive light) show only their
  // emission, as RadiosityDisplay::radiance does for hits without a patch.
  const Scene& patch_scene = mesh.patch_scene();
  for (size_t shape = 0; shape < patch_scene.shapes.size(); ++shape) {
    const auto& tris = std::get<TriangleMeshShape>(patch_scene.shapes[shape].geometry);
    for (size_t t = 0; t < tris.triangles.size(); ++t) {
      const Material& m =
          scene.materials[static_cast<size_t>(material_of_triangle(tris, static_cast<int>(t)))];
      for (const bool front : {true, false}) {
        if (mesh.surface_of(static_cast<int>(shape), static_cast<int>(t), front) >= 0) continue;
        const Color le = (front || m.two_sided) ? m.emission : Color(0.0);
        for (GlAttribute a : {kAttrCorner0, kAttrCorner1, kAttrCorner2, kAttrCorner3})
          attribute(a, le);
        const glm::ivec3 tri = tris.triangles[t];
        // Counter-clockwise seen from the side drawn.
        const int order[2][3] = {{0, 1, 2}, {0, 2, 1}};
        for (int k : order[front ? 0 : 1])
          patch_vertex(tris.positions[static_cast<size_t>(tri[k])], 0, 0, true);
      }
    }
  }
  glEnd();
  glEndList();
  check_gl_error("building the radiosity patches");
}

GlRadiosityGeometry::~GlRadiosityGeometry() {
  if (list_) glDeleteLists(list_, 1);
}

void GlRadiosityGeometry::draw(const GlView& view) const {
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_LIGHTING);
  // Each patch is seen only from its own side; the other side is another surface (or the
  // emission-only triangles above).
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  load_gl_view(view);
  glUseProgram(program_->id());
  glCallList(list_);
  glUseProgram(0);
  glDisable(GL_CULL_FACE);
}

}  // namespace candela
