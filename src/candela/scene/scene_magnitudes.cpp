// The magnitude limits of a loaded scene (scene_limits.h, docs/SCENE_FORMAT.md "Limits"),
// checked in world space after every transform, so that no ray built from them is non-finite in
// Embree's float arithmetic and no emitted or reflected value overflows a float film.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "candela/core/error.h"
#include "candela/scene/scene.h"
#include "candela/scene/scene_limits.h"

namespace candela::limits {

namespace {

constexpr const char* kLimits = "(docs/SCENE_FORMAT.md \"Limits\")";

std::string vec_text(const Vec3& v) {
  return fmt::format("[{:.6g}, {:.6g}, {:.6g}]", v.x, v.y, v.z);
}

[[noreturn]] void fail(const Scene& scene, const std::string& where, const std::string& message) {
  throw InputError(fmt::format("{}: {}: {}", scene.path, quote(where), message));
}

void check_point(const Scene& scene, const std::string& where, const Vec3& p,
                 const char* what = "a position") {
  if (!representable_point(p))
    fail(scene, where,
         fmt::format("expected {} with every coordinate in [-{:g}, {:g}] scene units {}, found {}",
                     what, kMaxCoordinate, kMaxCoordinate, kLimits, vec_text(p)));
}

void check_length(const Scene& scene, const std::string& where, double v, const char* what) {
  if (!(v <= kMaxCoordinate))
    fail(scene, where,
         fmt::format("expected {} <= {:g} scene units {}, found {:g}", what, kMaxCoordinate,
                     kLimits, v));
}

void check_colour(const Scene& scene, const std::string& where, const Color& c, double limit,
                  const char* what) {
  if (!(max_component(c) <= limit))
    fail(scene, where,
         fmt::format("expected {} with every component <= {:g} {}, found {}", what, limit, kLimits,
                     vec_text(c)));
}

// The vertices of a mesh: "vertex 17" names the index in the shape's own vertex list (the
// `positions` array or the mesh file's vertex order).
void check_mesh(const Scene& scene, const std::string& where, const TriangleMeshShape& mesh,
                bool from_file) {
  for (std::size_t i = 0; i < mesh.positions.size(); ++i)
    if (!representable_point(mesh.positions[i]))
      fail(scene, where,
           fmt::format("vertex {}{} is at {} after the shape's transform; expected every "
                       "coordinate in [-{:g}, {:g}] scene units {}",
                       i, from_file ? " of its mesh file" : "", vec_text(mesh.positions[i]),
                       kMaxCoordinate, kMaxCoordinate, kLimits));
}

void check_shape(const Scene& scene, const Shape& shape) {
  const bool from_file = shape.type == "obj" || shape.type == "ply" || shape.type == "gltf";
  if (const auto* s = std::get_if<SphereShape>(&shape.geometry)) {
    check_point(scene, shape.pointer + "/center", s->center, "a centre (after the transform)");
    check_length(scene, shape.pointer + "/radius", s->radius, "a radius (after the transform)");
    // Every point of the sphere, not only its centre, must be representable.
    check_point(scene, shape.pointer, s->center + Vec3(s->radius),
                "a sphere (centre + radius)");
    check_point(scene, shape.pointer, s->center - Vec3(s->radius),
                "a sphere (centre - radius)");
  } else {
    check_mesh(scene, shape.pointer, std::get<TriangleMeshShape>(shape.geometry), from_file);
  }
}

// The object-space bounding box of an object's shapes.
std::array<Vec3, 2> object_bounds(const SceneObject& object) {
  Vec3 lo(kInfinity), hi(-kInfinity);
  for (const Shape& shape : object.shapes) {
    if (const auto* s = std::get_if<SphereShape>(&shape.geometry)) {
      lo = glm::min(lo, s->center - Vec3(s->radius));
      hi = glm::max(hi, s->center + Vec3(s->radius));
    } else {
      for (const Vec3& p : std::get<TriangleMeshShape>(shape.geometry).positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
      }
    }
  }
  return {lo, hi};
}

// The 8 corners of box [lo, hi] under an affine matrix: the image of the box is their convex hull.
void check_box(const Scene& scene, const std::string& where, const Vec3& lo, const Vec3& hi,
               const Mat4& m, const char* what) {
  if (!(lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z)) return;  // empty
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3 p((corner & 1) ? hi.x : lo.x, (corner & 2) ? hi.y : lo.y,
                 (corner & 4) ? hi.z : lo.z);
    check_point(scene, where, Vec3(m * Vec4(p, 1.0)), what);
  }
}

void check_camera(const Scene& scene) {
  const CameraDesc& c = scene.camera;
  check_point(scene, "/camera/position", c.position);
  check_point(scene, "/camera/look_at", c.look_at);
  check_length(scene, "/camera/lens_radius", c.lens_radius, "a lens radius");
  check_length(scene, "/camera/focus_distance", c.focus_distance, "a focus distance");
  check_length(scene, "/camera/height", c.ortho_height, "an orthographic height");
}

template <class L>
void check_local_light(const Scene& scene, const std::string& where, const L& light) {
  check_point(scene, where + "/position", light.position);
  // The intensity at unit distance, I f(1) = I / (a + b + c) (f of OpenGL 2.1 section 2.14.1).
  const Vec3& abc = light.attenuation;
  const double largest = std::max(max_component(light.intensity), max_component(light.specular));
  if (!(largest / (abc.x + abc.y + abc.z) <= kMaxRadiance))
    fail(
        scene, where + "/attenuation",
        fmt::format("expected [a, b, c] with intensity / (a + b + c) <= {:g} (the intensity at "
                    "distance 1 under f(d) = 1/(a + b d + c d^2)) {}, found {} with intensity {:g}",
                    kMaxRadiance, kLimits, vec_text(abc), largest));
}

template <class L>
void check_light_colours(const Scene& scene, const std::string& where, const L& light) {
  check_colour(scene, where + "/intensity", light.intensity, kMaxRadiance, "an intensity");
  check_colour(scene, where + "/ambient", light.ambient, kMaxRadiance, "an ambient colour");
  check_colour(scene, where + "/specular", light.specular, kMaxRadiance, "a specular colour");
}

void check_light(const Scene& scene, const std::string& where, const Light& light) {
  if (const auto* env = std::get_if<EnvironmentLight>(&light)) {
    check_colour(scene, where + "/radiance", env->radiance, kMaxRadiance, "a radiance");
    return;
  }
  if (const auto* d = std::get_if<DirectionalLight>(&light)) check_light_colours(scene, where, *d);
  if (const auto* p = std::get_if<PointLight>(&light)) {
    check_light_colours(scene, where, *p);
    check_local_light(scene, where, *p);
  }
  if (const auto* s = std::get_if<SpotLight>(&light)) {
    check_light_colours(scene, where, *s);
    check_local_light(scene, where, *s);
  }
}

// A reflectance-like colour (albedo, diffuse, specular, ...): its value, or every value its
// texture can take.
void check_reflectance(const Scene& scene, const std::string& where, const ColorParam& c) {
  const char* what = "a reflectance";
  if (!c.textured()) return check_colour(scene, where, c.value, kMaxAlbedo, what);
  const Texture& t = scene.textures[static_cast<std::size_t>(c.texture)];
  if (!(std::max(t.scale.x, t.scale.y) <= kMaxRadiance))
    fail(scene, where + "/scale",
         fmt::format("expected a texture scale <= {:g} {}, found [{:g}, {:g}]", kMaxRadiance,
                     kLimits, t.scale.x, t.scale.y));
  if (!(std::max(std::abs(t.offset.x), std::abs(t.offset.y)) <= kMaxCoordinate))
    fail(scene, where + "/offset",
         fmt::format("expected a texture offset within +-{:g} {}, found [{:g}, {:g}]",
                     kMaxCoordinate, kLimits, t.offset.x, t.offset.y));
  if (t.type == Texture::Type::kChecker) {
    check_colour(scene, where + "/even", t.even, kMaxAlbedo, what);
    return check_colour(scene, where + "/odd", t.odd, kMaxAlbedo, what);
  }
  const std::vector<float>& rgb = scene.texture_images[static_cast<std::size_t>(t.image)].rgb;
  const float largest = rgb.empty() ? 0.0f : *std::max_element(rgb.begin(), rgb.end());
  if (!(largest <= kMaxAlbedo))
    fail(scene, where + "/file",
         fmt::format("expected a reflectance image with every value <= {:g} {}, found {:g}",
                     kMaxAlbedo, kLimits, largest));
}

void check_material(const Scene& scene, const std::string& where, const Material& m) {
  check_colour(scene, where + "/emission", m.emission, kMaxRadiance, "an emitted radiance");
  const auto r = [&](const char* key, const ColorParam& c) {
    check_reflectance(scene, where + "/" + key, c);
  };
  if (const auto* d = std::get_if<DiffuseMaterial>(&m.model)) r("albedo", d->albedo);
  if (const auto* p = std::get_if<PhongMaterial>(&m.model)) {
    r("ambient", p->ambient);
    r("diffuse", p->diffuse);
    r("specular", p->specular);
    r("reflect", p->reflect);
  }
  if (const auto* mi = std::get_if<MirrorMaterial>(&m.model)) r("reflectance", mi->reflectance);
  if (const auto* d = std::get_if<DielectricMaterial>(&m.model)) r("tint", d->tint);
  if (const auto* ro = std::get_if<RoughMaterial>(&m.model)) r("base", ro->base);
}

}  // namespace

void check_scene_magnitudes(const Scene& scene, std::size_t file_materials,
                            std::size_t file_lights) {
  check_camera(scene);
  for (std::size_t i = 0; i < scene.materials.size(); ++i) {
    const Material& m = scene.materials[i];
    check_material(scene,
                   i < file_materials ? "/materials/" + m.name
                                      : fmt::format("material '{}' of a mesh file", m.name),
                   m);
  }
  for (std::size_t i = 0; i < scene.lights.size(); ++i)
    check_light(scene,
                i < file_lights ? fmt::format("/lights/{}", i)
                                : fmt::format("light {} (of a glTF file)", i - file_lights),
                scene.lights[i]);
  for (const Shape& shape : scene.shapes) check_shape(scene, shape);
  for (const SceneObject& object : scene.objects)
    for (const Shape& shape : object.shapes) check_shape(scene, shape);
  for (const ShapeInstance& instance : scene.instances) {
    const auto [lo, hi] = object_bounds(scene.objects[static_cast<std::size_t>(instance.object)]);
    check_box(scene, instance.pointer, lo, hi, instance.matrix,
              "an instance (its bounds after its transform)");
  }
  for (const Medium& medium : scene.media)
    if (!medium.density.empty())
      check_box(scene, medium.pointer, medium.density.lo, medium.density.hi, medium.to_world,
                "a medium whose bounds (after its transform)");
}

}  // namespace candela::limits
