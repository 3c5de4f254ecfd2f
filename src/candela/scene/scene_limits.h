// The limits a scene is checked against when it is loaded (docs/SCENE_FORMAT.md, "Limits").
// Each keeps a hostile or mistyped input from crashing candela or putting a non-finite value in
// an image; each is far above what a physical scene uses, so no real scene meets them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "candela/core/math.h"
#include "candela/core/spectrum.h"

namespace candela {

struct Scene;

namespace limits {

// JSON nesting (objects and arrays) in scene files and glTF files. nlohmann-json's own parser is
// iterative, but copying, dumping and walking a document recurse once per level; 256 is
// RapidJSON's and Python's json default order of magnitude (Python: 1000; Go: 10000), and the
// deepest real candela document nests 5 levels.
inline constexpr std::size_t kMaxJsonDepth = 256;
// Element nesting in Mitsuba XML (pugixml parses without recursion; the importer's walk recurses).
inline constexpr std::size_t kMaxXmlDepth = 256;
// A scene file (JSON, pbrt, XML) is read whole into memory; mesh, image and volume files are
// read by their own readers and are not bound by this.
inline constexpr std::uintmax_t kMaxSceneFileBytes = std::uintmax_t{256} << 20;  // 256 MiB
// pbrt-v4 files hold their meshes inline (trianglemesh "point3 P" [...]), so they may be larger.
inline constexpr std::uintmax_t kMaxPbrtFileBytes = std::uintmax_t{4} << 30;  // 4 GiB

// Positions, sizes, radii, lens and film parameters, in scene units, before and after every
// transform. Embree traces float rays: with |x| <= 1e15, products of two coordinates (1e30, as
// in a ray-sphere or ray-plane test) stay below FLT_MAX = 3.4e38 (Embree's RTCRay is float).
inline constexpr double kMaxCoordinate = 1e15;
// Radiance, intensity, irradiance, texture scale: a float film holds sums of up to 2^24 samples
// of values up to 1e20 times a throughput of up to 1e3^3 with room to spare below FLT_MAX.
inline constexpr double kMaxRadiance = 1e20;
// Albedo / reflectance components. Above 1 a surface creates energy (allowed, with a warning,
// as pbrt-v4 accepts any reflectance); above 1e3 a few bounces overflow a float.
inline constexpr double kMaxAlbedo = 1e3;
// Point and spot light attenuation f(d) = 1/(a + b d + c d^2) (OpenGL 2.1 section 2.14.1, the
// seed chapter's f(d)): the intensity at unit distance, I f(1) = I / (a + b + c), must stay within
// kMaxRadiance, so that [1e-300, 0, 0] (f = 1e300) or [0, 0, 1e-300] is refused. (OpenGL does not
// clamp f; neither does candela: only the product is bound.)
// The linear part of a transform, normalised by its largest entry, must have |det| above this
// (a relative test, scale-independent), and its largest entry must lie in [1e-15, 1e15].
inline constexpr double kMinRelativeDeterminant = 1e-12;
inline constexpr double kMinTransformScale = 1e-15;
inline constexpr double kMaxTransformScale = 1e15;
// Characters of a user's value quoted in an error message.
inline constexpr std::size_t kMaxQuotedChars = 100;

// True when every component is finite and within +-kMaxCoordinate.
bool representable_point(const Vec3& p);

// `text` for an error message: control characters (a NUL in a key) escaped as \n, \t, \u0000,
// and cut to kMaxQuotedChars characters with "... (N characters)" after it.
std::string quote(std::string_view text);

// A whole message made one bounded line: control characters escaped as in quote(), cut to
// `max_chars` (the backstop for messages that quote a value without quote()).
std::string one_line(std::string_view message, std::size_t max_chars = 2000);

// Throws InputError "FILE:LINE:COLUMN: JSON nested deeper than 256 levels ..." when the text of a
// JSON document nests objects/arrays deeper than max_depth (brackets inside strings ignored).
void check_json_depth(std::string_view text, const std::string& file,
                      std::size_t max_depth = kMaxJsonDepth);

// Throws InputError unless `path` is a regular file of at most max_bytes ("what" names it in the
// message: "scene file", "glTF file").
void check_input_file(const std::string& path, std::string_view what,
                      std::uintmax_t max_bytes = kMaxSceneFileBytes);

// Positions, radii, camera, light and material magnitudes of a loaded scene (world space, after
// every transform): values that only become too large when a transform or a mesh file is applied
// are caught here as well. Throws InputError naming the JSON pointer (and the vertex index).
// `file_materials` and `file_lights` are how many of scene.materials / scene.lights the document
// names itself (/materials/NAME, /lights/I); the rest came from mesh files.
void check_scene_magnitudes(const Scene& scene, std::size_t file_materials,
                            std::size_t file_lights);

}  // namespace limits
}  // namespace candela
