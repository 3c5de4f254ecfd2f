#include "candela/gl/gl_geometry.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "candela/core/overloaded.h"
#include "candela/geometry/intersect.h"
#include "candela/gl/gl_api.h"
#include "candela/gl/gl_program.h"
#include "candela/materials/opengl_coefficients.h"
#include "candela/scene/instances.h"

namespace candela {

namespace {

bool is_textured(const Material& m) {
  return std::visit(Overloaded{[](const DiffuseMaterial& d) { return d.albedo.textured(); },
                               [](const PhongMaterial& p) {
                                 return p.ambient.textured() || p.diffuse.textured() ||
                                        p.specular.textured();
                               },
                               [](const RoughMaterial& r) { return r.base.textured(); },
                               [](const auto&) { return false; }},
                    m.model);
}

// Emits the material state of the next vertices: glMaterialfv for both sides and the same values
// as generic attributes.
class MaterialEmitter {
 public:
  MaterialEmitter(const Scene& scene, double max_shininess)
      : scene_(scene), max_shininess_(max_shininess) {}

  void set(const Material& m, const Vec2& uv) {
    const OpenGLCoefficients front = opengl_coefficients(m, scene_, uv, true);
    const OpenGLCoefficients back = opengl_coefficients(m, scene_, uv, false);
    const auto v4 = [](const Color& c) {
      return std::array<float, 4>{static_cast<float>(c.r), static_cast<float>(c.g),
                                  static_cast<float>(c.b), 1.0f};
    };
    const float shininess = static_cast<float>(std::min(front.shininess, max_shininess_));
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, v4(front.ambient).data());
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, v4(front.diffuse).data());
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, v4(front.specular).data());
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, shininess);
    glMaterialfv(GL_FRONT, GL_EMISSION, v4(front.emission).data());
    glMaterialfv(GL_BACK, GL_EMISSION, v4(back.emission).data());
    glVertexAttrib3fv(kAttrAmbient, v4(front.ambient).data());
    glVertexAttrib3fv(kAttrDiffuse, v4(front.diffuse).data());
    const auto s = v4(front.specular);
    glVertexAttrib4f(kAttrSpecular, s[0], s[1], s[2], static_cast<float>(front.shininess));
    glVertexAttrib3fv(kAttrEmissionFront, v4(front.emission).data());
    glVertexAttrib3fv(kAttrEmissionBack, v4(back.emission).data());
  }

 private:
  const Scene& scene_;
  double max_shininess_;
};

void vertex(const Vec3& p, const Vec3& n) {
  glNormal3d(n.x, n.y, n.z);
  glVertex3d(p.x, p.y, p.z);
}

size_t emit_sphere(const SphereShape& s, const Material& m, bool textured, int stacks,
                   MaterialEmitter& material) {
  const int slices = 2 * stacks;
  const auto normal = [&](int i, int j) {
    const double theta = kPi * i / stacks;  // from +y
    const double phi = 2.0 * kPi * j / slices;
    return Vec3(std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi));
  };
  material.set(m, Vec2(0.5));
  glBegin(GL_TRIANGLES);
  size_t count = 0;
  for (int i = 0; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      // Counter-clockwise seen from outside: theta grows downward, phi counter-clockwise from +y.
      const Vec3 n[4] = {normal(i, j), normal(i + 1, j), normal(i + 1, j + 1), normal(i, j + 1)};
      const int tris[2][3] = {{0, 1, 2}, {0, 2, 3}};
      for (const auto& t : tris) {
        if ((i == 0 && t[0] == 0 && t[2] == 3) || (i == stacks - 1 && t[1] == 1)) continue;
        for (int k : t) {
          if (textured) material.set(m, sphere_uv(n[k]));
          vertex(s.center + s.radius * n[k], n[k]);
        }
        ++count;
      }
    }
  glEnd();
  return count;
}

// Which lights stand for the emitter region of triangle `primitive` of `shape` (bit l for light
// l): they do not light it (local_shading.cpp leaves out the same ones).
unsigned own_lights(const std::vector<LocalLight>& lights, const EmitterRegions& regions, int shape,
                    int primitive) {
  unsigned mask = 0;
  for (size_t l = 0; l < lights.size(); ++l)
    if (regions.is_own(lights[l], shape, primitive)) mask |= 1u << l;
  return mask;
}

// Switches off the lights of `mask` for the fixed-function pipeline and passes the mask to the
// per-fragment program; `previous` is the mask in force (its lights are switched back on).
// Outside glBegin/glEnd only (glEnable is not allowed inside, OpenGL 2.1 section 2.6.3).
void set_own_lights(unsigned mask, unsigned previous, size_t light_count) {
  for (size_t l = 0; l < light_count; ++l) {
    const unsigned bit = 1u << l;
    if ((mask & bit) == (previous & bit)) continue;
    if (mask & bit)
      glDisable(GL_LIGHT0 + static_cast<GLenum>(l));
    else
      glEnable(GL_LIGHT0 + static_cast<GLenum>(l));
  }
  glVertexAttrib1f(kAttrSkipLights, static_cast<float>(mask));
}

size_t emit_mesh(const TriangleMeshShape& mesh, const Scene& scene, MaterialEmitter& material,
                 const std::vector<LocalLight>& lights, const EmitterRegions& regions, int shape) {
  int current = -1;
  unsigned skip = 0;
  set_own_lights(skip, skip, lights.size());
  glBegin(GL_TRIANGLES);
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    // A run of triangles ends where the set of lights that do not light them changes.
    const unsigned own = own_lights(lights, regions, shape, static_cast<int>(t));
    if (own != skip) {
      glEnd();
      set_own_lights(own, skip, lights.size());
      skip = own;
      glBegin(GL_TRIANGLES);
    }
    const int mi = material_of_triangle(mesh, static_cast<int>(t));
    const Material& m = scene.materials[static_cast<size_t>(mi)];
    const bool textured = is_textured(m);
    if (mi != current && !textured) material.set(m, Vec2(0.0));
    current = textured ? -1 : mi;
    const glm::ivec3 tri = mesh.triangles[t];
    const Vec3 face = glm::normalize(glm::cross(mesh.positions[tri[1]] - mesh.positions[tri[0]],
                                                mesh.positions[tri[2]] - mesh.positions[tri[0]]));
    // Without uvs a triangle's texture coordinates are its barycentrics (geometry/accel.cpp).
    const Vec2 default_uv[3] = {Vec2(0.0), Vec2(1.0, 0.0), Vec2(0.0, 1.0)};
    for (int k = 0; k < 3; ++k) {
      const auto v = static_cast<size_t>(tri[k]);
      if (textured) material.set(m, mesh.uvs.empty() ? default_uv[k] : mesh.uvs[v]);
      vertex(mesh.positions[v], mesh.normals.empty() ? face : mesh.normals[v]);
    }
  }
  glEnd();
  set_own_lights(0, skip, lights.size());
  return mesh.triangles.size();
}

}  // namespace

GlGeometry::GlGeometry(const Scene& scene, const std::vector<LocalLight>& lights, int stacks,
                       double max_shininess) {
  MaterialEmitter material(scene, max_shininess);
  const EmitterRegions regions(scene);
  list_ = glGenLists(1);
  glNewList(list_, GL_COMPILE);
  for (size_t i = 0; i < scene.shapes.size(); ++i) {
    const Shape& shape = scene.shapes[i];
    const int id = static_cast<int>(i);
    if (const auto* s = std::get_if<SphereShape>(&shape.geometry)) {
      // A sphere is one emitter region: its lights do not light it.
      const unsigned skip = own_lights(lights, regions, id, 0);
      set_own_lights(skip, 0, lights.size());
      const Material& m = scene.materials[static_cast<size_t>(s->material)];
      triangles_ += emit_sphere(*s, m, is_textured(m), stacks, material);
      set_own_lights(0, skip, lights.size());
    } else {
      triangles_ += emit_mesh(std::get<TriangleMeshShape>(shape.geometry), scene, material, lights,
                              regions, id);
    }
  }
  // Instances go into the display list as world-space copies (scene/instances.h), one at a time:
  // fixed-function OpenGL would need GL_NORMALIZE and a flipped glFrontFace per mirroring
  // instance to draw one list per object under a model matrix. No light stands for their
  // emission (emissive objects were loaded as copies), so every light lights them.
  glVertexAttrib1f(kAttrSkipLights, 0.0f);
  for (const ShapeInstance& instance : scene.instances) {
    const Transform t = make_transform(instance.matrix);
    for (const Shape& object_shape : scene.objects[static_cast<size_t>(instance.object)].shapes) {
      const Shape shape = instanced_shape(object_shape, t, instance.pointer);
      if (const auto* s = std::get_if<SphereShape>(&shape.geometry)) {
        const Material& m = scene.materials[static_cast<size_t>(s->material)];
        triangles_ += emit_sphere(*s, m, is_textured(m), stacks, material);
      } else {
        // Shape -1: no emitter region, so every light lights it.
        triangles_ += emit_mesh(std::get<TriangleMeshShape>(shape.geometry), scene, material, lights,
                                regions, -1);
      }
    }
  }
  glEndList();
}

GlGeometry::~GlGeometry() {
  if (list_) glDeleteLists(list_, 1);
}

void GlGeometry::draw() const {
  glCallList(list_);
}

std::vector<std::string> materials_above_shininess(const Scene& scene, double max_shininess) {
  std::vector<std::string> names;
  for (const Material& m : scene.materials) {
    const double s = opengl_coefficients(m, scene, Vec2(0.5), true).shininess;
    if (s > max_shininess) names.push_back(fmt::format("'{}' (n_s = {:g})", m.name, s));
  }
  return names;
}

}  // namespace candela
