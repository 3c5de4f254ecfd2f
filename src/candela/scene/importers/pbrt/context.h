// The state of one pbrt-v4 import: pbrt-v4's graphics state (src/pbrt/scene.h, GraphicsState and
// BasicSceneBuilder), the candela document being written, and the world mirror.
//
// Handedness (pbrt-v4 transform.cpp LookAt, cameras.cpp CameraBase): pbrt's camera space has x
// to the right of the image, y up and z forward, and raster x grows with camera x. With a camera
// from LookAt, world-from-camera is a rotation (det > 0), so seen in a right-handed world, where a
// viewer looking along z with y up has -x on their right, pbrt's image is the mirror image of what
// a right-handed camera sees. candela's camera is OpenGL's (right = view x up), which cannot be
// mirrored. So when det(world-from-camera) > 0 the importer mirrors the whole world by
// F = diag(-1, 1, 1) (x -> -x): the candela camera in the mirrored world sees exactly pbrt's image,
// and every position, direction and shape transform is written as F * (pbrt's matrix); instances
// get F * M * F. When det < 0 (a file that already flips, e.g. Bitterli's exports or
// "Scale -1 1 1" before LookAt) no mirror is needed. Front sides follow: candela's loader reverses
// the winding under a mirroring transform (scene/transform.h) just as pbrt-v4 flips the normal
// when Transform::SwapsHandedness.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "candela/core/math.h"
#include "candela/core/spectrum.h"
#include "candela/scene/importers/imported_scene.h"
#include "candela/scene/importers/pbrt/params.h"
#include "candela/scene/importers/pbrt/tokenizer.h"

namespace candela::pbrt {

using Json = scene_json::Json;

struct AreaLight {
  Color radiance{1.0};  // already multiplied by "scale"
  bool two_sided = false;
  double power = -1;  // "power" (W): the shape's area sets the radiance
  std::string where;
};

struct GraphicsState {
  Mat4 ctm{1.0};  // world from object (pbrt's ctm after WorldBegin)
  bool reverse_orientation = false;
  std::string material;  // candela material name; "" = pbrt-v4's default (diffuse 0.5)
  std::optional<AreaLight> area_light;
};

struct CameraInfo {
  Mat4 camera_from_world{1.0};
  std::optional<ParamList> params;  // the Camera directive's, if any
  std::string type = "perspective";
  std::string where;
};

struct Context {
  ImportedScene* out = nullptr;
  std::string main_file;  // absolute
  std::string main_dir;   // pbrt-v4 resolves file names against it (ResolveFilename)
  TokenStream tokens;
  GraphicsState gs;
  std::vector<std::pair<char, GraphicsState>> stack;  // 'a' AttributeBegin, 't' TransformBegin
  std::map<std::string, Mat4> coordinate_systems;
  std::map<std::string, std::string> named_materials;  // pbrt name -> candela material name
  std::map<std::string, Json> textures;                // spectrum texture -> colour or texture
  std::map<std::string, double> float_textures;        // constant float textures
  std::map<std::string, std::string> emissive_copies;  // key -> candela material name
  CameraInfo camera;
  std::optional<ParamList> film, sampler, integrator;
  std::string film_where, sampler_where, integrator_where;
  bool in_world = false;
  bool mirror = false;                // world mirrored by F = diag(-1, 1, 1), see above
  std::optional<std::string> object;  // inside ObjectBegin NAME
  std::string object_where;
  std::set<std::string> objects;
  int mesh_count = 0;
  bool default_material_made = false;

  Json& document() { return out->document; }
  // Records "file:line: construct: what changes".
  void note(const std::string& where, const std::string& construct, const std::string& what);
  // Notes every parameter of `params` that no handler read.
  void report_unused(const ParamList& params, const std::string& construct);
  // F * m: a pbrt world-space matrix in candela's (possibly mirrored) world.
  Mat4 to_candela(const Mat4& m) const;
  Vec3 point_to_candela(const Vec3& p) const;
  Vec3 vector_to_candela(const Vec3& v) const;
  // A file named in the scene: absolute, against the main file's folder (pbrt-v4) or else the
  // including file's; InputError "where: construct: file ... not found" if neither exists.
  std::string resolve(const std::string& name, const std::string& where,
                      const std::string& construct) const;
  // The array new shapes go to: "shapes", or "objects"/NAME inside ObjectBegin.
  Json& shape_list();
  // The current material's candela name (making pbrt-v4's default diffuse when needed).
  std::string current_material();
};

// A number for messages: up to 6 significant digits ("5.93187", "10", "0.5").
std::string num(double v);

// {"matrix": rows} of a 4x4 matrix, row-major as docs/SCENE_FORMAT.md section 7.2 says.
Json matrix_json(const Mat4& m);
Json vec3_json(const Vec3& v);

// The directive loop (directives.cpp).
void parse_file(Context& ctx);
// Camera, Film, Sampler, Integrator -> "camera" and "render" (camera.cpp); called at WorldBegin.
void write_camera(Context& ctx);
// Handlers (shapes.cpp, lights.cpp, materials.cpp).
void shape_directive(Context& ctx, const std::string& type, const ParamList& params,
                     const std::string& where);
void light_directive(Context& ctx, const std::string& type, const ParamList& params,
                     const std::string& where);
void area_light_directive(Context& ctx, const std::string& type, const ParamList& params,
                          const std::string& where);
// A material from its type and parameters, written under "materials" as `name`.
void material_directive(Context& ctx, const std::string& name, const std::string& type,
                        const ParamList& params, const std::string& where);
void texture_directive(Context& ctx, const std::string& name, const std::string& value_type,
                       const std::string& texture_class, const ParamList& params,
                       const std::string& where);
// The candela material of the current material with the current area light's emission.
std::string emissive_material(Context& ctx, const AreaLight& light, double area);

// pbrt-v4's spot falloff as the nearest OpenGL spot exponent (lights.cpp).
double closest_spot_exponent(double cone_deg, double delta_deg);

// A colour-or-texture parameter of a material (a "texture NAME" or a spectrum) as candela JSON;
// `fallback` when absent (materials.cpp).
Json colour_or_texture(Context& ctx, const ParamList& params, const std::string& name,
                       const Color& fallback, const std::string& construct);

enum class SpectrumUse { kIlluminant, kReflectance, kUnbounded };
// A spectrum parameter (rgb, blackbody, spectrum) as linear sRGB; nullopt if absent.
std::optional<Color> get_spectrum(Context& ctx, const ParamList& params, const std::string& name,
                                  SpectrumUse use, const std::string& construct);

}  // namespace candela::pbrt
