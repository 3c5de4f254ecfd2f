// The parts of the Mitsuba 3 XML importer (mitsuba_importer.cpp drives them). The conventions
// (parameter substitution, transform order, plugin defaults) are those of Mitsuba 3's own
// parser and plugins: src/core/parser.cpp, src/shapes/*.cpp, src/bsdfs/*.cpp,
// src/emitters/*.cpp, src/sensors/perspective.cpp, include/mitsuba/core/transform.h.
#pragma once

#include <pugixml.hpp>

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "candela/core/math.h"
#include "candela/core/spectrum.h"
#include "candela/scene/importers/imported_scene.h"

namespace candela::mitsuba {

using Json = scene_json::Json;

// One parsed XML file (the scene or an <include>d file).
struct XmlFile {
  std::string path;  // as given (used in messages)
  std::string text;
  pugi::xml_document document;
  std::vector<std::size_t> line_starts;  // byte offset of each line
  bool legacy = false;                   // version < 2.0: camelCase names (parser.cpp upgrade)
  int line_of(std::ptrdiff_t offset) const;
};

// Everything the walk shares: the files, the $parameters, the ids, the document being built.
class Context {
 public:
  explicit Context(const std::string& path);

  const XmlFile& load(const std::string& path, const XmlFile* from, pugi::xml_node at);
  const XmlFile& file_of(pugi::xml_node node) const;

  // "file:line: /scene/shape[3]/bsdf: " for messages about `node`.
  std::string where(pugi::xml_node node) const;
  [[noreturn]] void fail(pugi::xml_node node, const std::string& what) const;
  void note(pugi::xml_node node, const std::string& what);

  // An attribute's value after $parameter substitution (parser.cpp substitute_parameters).
  std::optional<std::string> attribute(pugi::xml_node node, const char* name) const;
  std::string required_attribute(pugi::xml_node node, const char* name) const;

  // The children of <scene> with every <include> replaced by the included file's children.
  std::vector<pugi::xml_node> scene_children(pugi::xml_node scene);
  // Throws (fail) when elements under `root` nest deeper than limits::kMaxXmlDepth.
  void check_depth(pugi::xml_node root) const;

  std::string absolute_path(pugi::xml_node node, const std::string& file) const;

  ImportedScene out;
  std::map<std::string, std::string> parameters;  // name -> value (<default>)
  std::map<std::string, pugi::xml_node> ids;      // id -> object element
  std::map<const void*, std::string> materials;   // bsdf element -> candela material name
  std::set<std::string> material_names;
  std::string root_path;

 private:
  std::vector<std::unique_ptr<XmlFile>> files_;
  std::vector<std::string> include_stack_;  // absolute paths of the files being included
};

// The named properties of one plugin element (<float name=...>, <rgb>, <ref>, nested objects).
// Every property read is marked used; report_unused() notes the rest, as Mitsuba reports
// unused parameters (parser.cpp).
class Props {
 public:
  Props(Context& context, pugi::xml_node element);

  const std::string& type() const { return type_; }
  pugi::xml_node element() const { return element_; }
  Context& context() const { return *context_; }
  bool has(const std::string& name) const;
  pugi::xml_node node(const std::string& name) const;  // the property's element (or null)

  double number(const std::string& name, double fallback);
  int integer(const std::string& name, int fallback);
  bool boolean(const std::string& name, bool fallback);
  std::string string(const std::string& name, const std::string& fallback);
  Vec3 point(const std::string& name, const Vec3& fallback);
  Color colour(const std::string& name, const Color& fallback);  // rgb or spectrum
  Mat4 transform(const std::string& name);                       // identity if absent
  // A nested or referenced object with this name (e.g. a texture), after resolving <ref>.
  pugi::xml_node object(const std::string& name);
  void mark_used(const std::string& name);
  void report_unused();

  // Objects without a name attribute (a shape's <bsdf>, <emitter>), <ref>s resolved.
  std::vector<pugi::xml_node> children(const char* tag);

 private:
  Context* context_;
  pugi::xml_node element_;
  std::string type_;
  std::map<std::string, pugi::xml_node> named_;
  std::set<std::string> used_;
};

// Values (mitsuba_values.cpp).
double parse_number(const Context& c, pugi::xml_node node, const std::string& text);
std::vector<double> parse_numbers(const Context& c, pugi::xml_node node, const std::string& text);
Mat4 parse_transform(const Context& c, pugi::xml_node transform);
Json colour_json(const Color& c);
Json matrix_json(const Mat4& m);
double named_ior(const Context& c, pugi::xml_node node, const std::string& name);

// Materials (mitsuba_materials.cpp): the candela material name for a <bsdf> element.
std::string convert_bsdf(Context& c, pugi::xml_node bsdf);
std::string default_material(Context& c);
// A copy of `base` that also emits `radiance` (an area emitter on a shape).
std::string emissive_material(Context& c, const std::string& base, const Color& radiance);

// Shapes (mitsuba_shapes.cpp): appends to c.out.document["shapes"] (and c.out.meshes).
void convert_shape(Context& c, pugi::xml_node shape, int index);

// Sensor, integrator, emitters (mitsuba_sensor.cpp, mitsuba_emitters.cpp).
void convert_sensor(Context& c, pugi::xml_node sensor);
void convert_integrator(Context& c, pugi::xml_node integrator);
void convert_emitter(Context& c, pugi::xml_node emitter);

// Mitsuba's .serialized mesh (mitsuba_serialized.cpp, after src/shapes/serialized.cpp):
// versions 3 and 4 (float or double) and 5. uv v is flipped to candela's convention.
TriangleMeshShape read_serialized(const std::string& path, int shape_index,
                                  const std::string& where);

}  // namespace candela::mitsuba
