// Scene: plain data, filled by scene_json.cpp from a file in the format of DESIGN.md section 2.
// Nothing in here knows about JSON, Embree or any integrator.
#pragma once

#include <glm/vec3.hpp>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "candela/core/math.h"
#include "candela/core/spectrum.h"
#include "candela/image/image.h"
#include "candela/scene/density_grid.h"

namespace candela {

// ---------------------------------------------------------------------------------------------
// Camera (DESIGN.md section 2). fov is the full vertical angle in degrees; an orthographic camera
// shows `height` scene units vertically. Pixel (x, y), row 0 at the top, has its centre at NDC
// ((x+0.5)/W*2-1, 1-(y+0.5)/H*2).
struct CameraDesc {
  enum class Type { kPerspective, kOrthographic };
  Type type = Type::kPerspective;
  Vec3 position{0.0, 0.0, 0.0};
  Vec3 look_at{0.0, 0.0, -1.0};
  Vec3 up{0.0, 1.0, 0.0};
  double fov_deg = 40.0;
  double ortho_height = 2.0;
  double lens_radius = 0.0;     // thin lens (perspective only); 0 = pinhole
  double focus_distance = 0.0;  // 0 = distance to look_at
  int width = 512;
  int height = 512;
};

// ---------------------------------------------------------------------------------------------
// Render settings. Common keys sit under "render"; each integrator's own keys in an object named
// after it. The loader does not know which integrators exist: it keeps every such object as the
// file gave it (given_settings), and the render job checks them against the integrator registry's
// schemas before prepare() (job/settings_check.h; the schemas: integrators/settings_schema.h).
using SettingValue = std::variant<bool, double, std::string>;

// The values of one integrator's settings that the file or a --set override gave; the setting_*
// readers (integrators/settings_schema.h) fall back to the schema's defaults for the others.
struct IntegratorSettings {
  std::map<std::string, SettingValue> values;
  std::map<std::string, std::string> pointers;  // key -> JSON pointer where it was given
};

// One key of a render.NAME object as the file gave it, before any schema has seen it.
struct GivenSetting {
  std::string key;
  bool scalar = false;  // a boolean, number or string (held in `value`); not an array or object
  SettingValue value;
  std::string pointer;  // e.g. /render/path/rr_depth
  std::string text;     // the JSON value as compact text for messages, e.g. [1,2]
};

// A render.NAME object (NAME: any key of "render" other than the common ones) as the file gave
// it, unchecked: NAME may be no integrator at all.
struct GivenIntegratorSettings {
  std::string name;
  std::string pointer;  // /render/NAME
  bool is_object = true;
  std::string text;                    // the JSON value as compact text when it is not an object
  std::vector<GivenSetting> settings;  // in file order
};

// render.accel's default: "embree", or the environment variable CANDELA_ACCEL when it is set
// (to run a test suite or a script with another structure; checked when the Accel is built).
std::string default_accel();

struct RenderSettings {
  std::string integrator = "local";
  std::string integrator_pointer;  // "/render/integrator" if given in the file, else empty
  std::optional<int> spp;          // unset: the integrator's default
  std::optional<double> time_budget_s;
  std::optional<int> max_depth;
  uint64_t seed = 0;
  // The ray-query structure (docs/SCENE_FORMAT.md section 4, docs/ACCELERATION.md): "embree",
  // or candela's own "bvh", "kdtree", "grid", "brute" (geometry/accel/). The default is
  // default_accel().
  std::string accel = default_accel();
  // The scalar values of every render.NAME object (also those not yet checked) and --set
  // overrides, by NAME.
  std::map<std::string, IntegratorSettings> per_integrator;
  std::vector<GivenIntegratorSettings> given_settings;  // every render.NAME object, in file order
  // Light path expressions (docs/LPE.md), given on the command line: `paths` keeps only the
  // contributions of matching paths in the image; each lpe_layers entry (name, expression) adds
  // an EXR layer of its own.
  std::string paths;
  std::vector<std::pair<std::string, std::string>> lpe_layers;
};

// ---------------------------------------------------------------------------------------------
// Textures (docs/SCENE_FORMAT.md, "Textures"): a colour that varies with the surface's uv.
// Both kinds look up at (u Su + ou, v Sv + ov), repeating in both directions. To add a kind: a
// Type and its fields here, a case in eval_texture (materials/texture.cpp) and in read_texture
// (scene/scene_json_textures.cpp).
struct Texture {
  enum class Type { kChecker, kImage };
  Type type = Type::kChecker;
  Color even{1.0};   // checker: where floor(u Su + ou) + floor(v Sv + ov) is even
  Color odd{0.0};    // checker: where it is odd
  int image = -1;    // image: index into Scene::texture_images
  std::string file;  // image: absolute path, so that each file is loaded once
  Vec2 scale{1.0};
  Vec2 offset{0.0};
};

// A material colour: `value`, or Scene::textures[texture] evaluated at the hit's uv when
// texture >= 0 (materials/texture.h, eval_color). Converts implicitly from a plain Color.
struct ColorParam {
  Color value{0.0};
  int texture = -1;

  ColorParam() = default;
  ColorParam(const Color& c) : value(c) {}
  bool textured() const { return texture >= 0; }
  friend bool operator==(const ColorParam&, const ColorParam&) = default;
};

// ---------------------------------------------------------------------------------------------
// Materials: std::variant of plain structs. To add a type: add the struct, add it to
// MaterialModel, and the compiler lists every std::visit that needs a case
// (materials/opengl_coefficients.cpp, materials/brdf.cpp, scene/scene_json_materials.cpp).
struct DiffuseMaterial {
  ColorParam albedo{Color(0.8)};
};
// The seed's Phong material: OpenGL glMaterial coefficients. Defaults are OpenGL's (Table 2.11).
struct PhongMaterial {
  ColorParam ambient{Color(0.2)};
  ColorParam diffuse{Color(0.8)};
  ColorParam specular{Color(0.0)};
  double shininess = 0.0;
  ColorParam reflect{Color(0.0)};  // Whitted k_r
};
struct MirrorMaterial {
  ColorParam reflectance{Color(1.0)};
};
enum class FresnelMode { kExact, kSchlick };
struct DielectricMaterial {
  double ior = 1.5;
  ColorParam tint{Color(1.0)};
  FresnelMode fresnel = FresnelMode::kExact;
  Color absorption{0.0};  // Beer-Lambert coefficient inside, per scene unit: T = exp(-a d)
};
struct ConductorMaterial {
  Color eta{0.2, 0.92, 1.1};  // copper (see scene/conductor_presets.cpp)
  Color k{3.9, 2.45, 2.14};
  double roughness = 0.0;  // GGX alpha = roughness^2; 0 = smooth (delta)
  std::string preset;      // name of the preset eta/k came from, if any
};
// glTF 2.0 metallic-roughness (Khronos glTF 2.0 specification, Appendix B).
struct RoughMaterial {
  ColorParam base{Color(0.8)};
  double roughness = 0.5;
  double metallic = 0.0;
};
// An index-matched, invisible boundary of a medium (DESIGN.md section 5, `interface`): light
// passes straight through with weight 1; `path` skips it like pbrt-v4's null-BSDF surfaces
// (SkipIntersection), so it is no scattering event. Other integrators see a smooth dielectric
// of ior 1 (straight delta transmission).
struct InterfaceMaterial {};
// Subsurface scattering (DESIGN.md section 5, `subsurface`; docs/SCENE_FORMAT.md,
// "Subsurface"): a smooth dielectric boundary of index `ior` around a homogeneous scattering
// interior (sigma_a, sigma_s per scene unit, Henyey-Greenstein g). `random_walk` traces the
// interior as a medium (media/scene_media.h gives the shape an implicit interior medium);
// `dipole` is Jensen et al. 2001 with sigma_s the reduced sigma_s' (render/dipole_lighting.h;
// closed shapes). `thin`: an open sheet taken as a slab of `thickness` (materials/
// thin_slab.h) instead of a closed shape.
struct SubsurfaceMaterial {
  enum class Method { kRandomWalk, kDipole };
  double ior = 1.5;
  Color sigma_a{0.0};
  Color sigma_s{1.0};
  double g = 0.0;
  double roughness = 0.0;  // 0: smooth boundary (the only one implemented)
  Method method = Method::kRandomWalk;
  bool thin = false;
  double thickness = 0.0;  // thin only, scene units, > 0
};
using MaterialModel =
    std::variant<DiffuseMaterial, PhongMaterial, MirrorMaterial, DielectricMaterial,
                 ConductorMaterial, RoughMaterial, InterfaceMaterial, SubsurfaceMaterial>;

struct Material {
  std::string name;
  MaterialModel model;
  Color emission{0.0};  // radiance leaving the front side (both sides if two_sided); untextured
  bool two_sided = false;
};

const char* material_type_name(const MaterialModel& m);

// ---------------------------------------------------------------------------------------------
// Lights. Colours: `intensity` is W/sr for point and spot (irradiance for directional) and the
// OpenGL diffuse colour; `ambient` and `specular` are OpenGL-model-only colours.
// attenuation = (a, b, c): f(d) = 1/(a + b d + c d^2), the seed chapter's eq. for point sources.
struct PointLight {
  Vec3 position{0.0};
  Color intensity{1.0};
  Color ambient{0.0};
  Color specular{1.0};
  Vec3 attenuation{0.0, 0.0, 1.0};
};
// cutoff: half-angle of the cone in degrees, 180 = point light, otherwise in [0, 90].
struct SpotLight {
  Vec3 position{0.0};
  Vec3 direction{0.0, 0.0, -1.0};  // unit
  Color intensity{1.0};
  Color ambient{0.0};
  Color specular{1.0};
  Vec3 attenuation{0.0, 0.0, 1.0};
  double cutoff_deg = 180.0;
  double exponent = 0.0;
};
// Light travels along `direction` (unit); OpenGL position (x, y, z, 0) = direction -(x, y, z).
struct DirectionalLight {
  Vec3 direction{0.0, 0.0, -1.0};
  Color intensity{1.0};
  Color ambient{0.0};
  Color specular{1.0};
};
// Constant radiance, or an equirectangular image (EXR/HDR) scaled by `radiance`.
struct EnvironmentLight {
  Color radiance{1.0};
  std::string file;  // absolute path, empty for a constant environment
};
using Light = std::variant<PointLight, SpotLight, DirectionalLight, EnvironmentLight>;

const char* light_type_name(const Light& l);

// ---------------------------------------------------------------------------------------------
// Shapes. quad, polygon, mesh and obj are all triangle meshes after loading (transform applied,
// polygons triangulated); spheres stay analytic. Front side: vertices counter-clockwise, i.e.
// n = normalize((v1-v0) x (v2-v0)); a sphere's front is its outside.
struct SphereShape {
  Vec3 center{0.0};
  double radius = 1.0;
  int material = 0;
};

struct TriangleMeshShape {
  std::vector<Vec3> positions;
  std::vector<glm::ivec3> triangles;
  std::vector<Vec3> normals;        // per vertex, or empty (flat shading)
  std::vector<Vec2> uvs;            // per vertex, or empty
  std::vector<int> face_materials;  // per triangle (OBJ MTL), or empty: all use `material`
  int material = 0;
};

// Meshes held in memory by an importer, by the absolute path its `ply` shapes name
// (scene/importers/imported_scene.h).
using MeshTable = std::map<std::string, TriangleMeshShape>;

inline constexpr int kNoMedium = -1;         // vacuum / not given
inline constexpr int kEnclosingMedium = -2;  // exterior: the medium around the shape

struct Shape {
  std::string type;     // as written: sphere, quad, polygon, mesh, obj
  std::string pointer;  // JSON pointer, e.g. /shapes/3
  std::variant<SphereShape, TriangleMeshShape> geometry;
  // Participating media (DESIGN.md section 5): indices into Scene::media. interior: inside the
  // closed shape; exterior: outside it, kEnclosingMedium = whatever medium encloses the shape.
  int interior = kNoMedium;
  int exterior = kEnclosingMedium;
};

// Instancing (docs/SCENE_FORMAT.md, "Objects and instances"; pbrt-v4 ObjectBegin/ObjectInstance,
// Mitsuba 3 shapegroup/instance): an object is a named group of ordinary shapes, in the object's
// own coordinates, that renders only through instances; each instance places it with an affine
// matrix. geometry/accel.cpp traces them as Embree instances (the object's triangles stored
// once); what needs world-space copies instead (radiosity patches, the OpenGL display list,
// emissive objects) flattens them with scene/instances.h.
struct SceneObject {
  std::string name;
  std::string pointer;        // /objects/NAME
  std::vector<Shape> shapes;  // object coordinates; never an instance
  bool emissive = false;      // has an emissive material: its instances are loaded as copies
};

struct ShapeInstance {
  int object = 0;       // index into Scene::objects
  Mat4 matrix{1.0};     // object -> world, column-major (glm), affine and invertible
  std::string pointer;  // JSON pointer of the instance shape, e.g. /shapes/3
};

// ---------------------------------------------------------------------------------------------
// Participating media (DESIGN.md section 5; docs/SCENE_FORMAT.md, "Media"). Coefficients in
// 1/scene-unit, linear RGB per channel; Henyey-Greenstein phase function with mean cosine g.
// A `grid` medium scales sigma_a and sigma_s by the density at each point: the density lives on
// `density` (medium space, from the VDB file or inline) and `to_world` places it.
struct Medium {
  enum class Type { kHomogeneous, kGrid };
  std::string name;
  std::string pointer;  // /media/NAME
  Type type = Type::kHomogeneous;
  Color sigma_a{0.0};
  Color sigma_s{0.0};
  double g = 0.0;
  // grid only
  std::string file;  // absolute path of the .vdb file, empty when inline
  std::string grid_name = "density";
  DensityGrid density;
  Mat4 to_world{1.0};  // medium -> world ("transform"), affine and invertible
};

// OpenGL 2.1 fog (spec section 3.10, GL_FOG) for the OpenGL model: `local`, `whitted` (model
// opengl) and `gl`. f = (end - z)/(end - start) (linear), exp(-density z) (exp),
// exp(-(density z)^2) (exp2), clamped to [0, 1]; C = f C_r + (1 - f) C_f, z the eye distance.
struct Fog {
  enum class Mode { kLinear, kExp, kExp2 };
  Mode mode = Mode::kExp;
  Color color{0.0};
  double density = 1.0;
  double start = 0.0;
  double end = 1.0;
};

// ---------------------------------------------------------------------------------------------
struct Scene {
  std::string path;  // the file it was loaded from
  CameraDesc camera;
  RenderSettings render;
  Color ambient{0.2};  // OpenGL LIGHT_MODEL_AMBIENT
  std::vector<Material> materials;
  std::vector<Light> lights;
  std::vector<Shape> shapes;
  std::vector<SceneObject> objects;      // instanced groups of shapes (not rendered themselves)
  std::vector<ShapeInstance> instances;  // placements of objects, besides `shapes`
  std::vector<Texture> textures;         // indexed by ColorParam::texture
  std::vector<Image> texture_images;     // indexed by Texture::image; linear RGB
  std::vector<Medium> media;             // named media, indexed by Shape::interior etc.
  int medium = kNoMedium;                // top-level "medium": around the camera and everything
  std::optional<Fog> fog;                // OpenGL fog (OpenGL model only)
  // Imported scenes (scene/importers/): the format read, and what could not be mapped exactly.
  std::string format = "candela";
  std::vector<std::string> import_notes;
};

int material_of_triangle(const TriangleMeshShape& mesh, int triangle);

}  // namespace candela
