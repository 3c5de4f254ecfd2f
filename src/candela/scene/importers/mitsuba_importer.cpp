// Mitsuba 3 XML scenes -> candela's format (DESIGN.md section 6). The walk follows Mitsuba 3's
// own parser (src/core/parser.cpp): <default> parameters and $name substitution (command-line
// -D overrides do not exist here), <include>, ids and <ref>, version < 2.0 names upgraded from
// camelCase. The parts are in importers/mitsuba/; docs/IMPORT.md lists what is
// supported, mapped approximately (with a note) or refused.
#include "candela/scene/importers/mitsuba_importer.h"

#include <fmt/format.h>

#include "candela/scene/importers/mitsuba/mitsuba_parts.h"

namespace candela {

ImportedScene import_mitsuba(const std::string& path) {
  using namespace mitsuba;
  Context c(path);
  const pugi::xml_node root = c.file_of(pugi::xml_node()).document.document_element();
  // <default name value>: the first definition of a name wins (parser.cpp). Those of the main
  // file first, so that an <include filename="$dir/..."> can use them.
  auto add_defaults = [&c](const std::vector<pugi::xml_node>& nodes) {
    for (pugi::xml_node n : nodes) {
      if (std::string(n.name()) != "default") continue;
      const std::string name = c.required_attribute(n, "name");
      if (name.empty()) c.fail(n, "<default>: name must be non-empty");
      c.parameters.emplace(name, c.required_attribute(n, "value"));
    }
  };
  std::vector<pugi::xml_node> top;
  for (pugi::xml_node n : root.children("default")) top.push_back(n);
  add_defaults(top);
  const std::vector<pugi::xml_node> children = c.scene_children(root);
  add_defaults(children);
  for (pugi::xml_node n : children) {
    if (const auto id = c.attribute(n, "id")) {
      if (c.ids.count(*id)) c.fail(n, fmt::format("id '{}' is defined twice", *id));
      c.ids[*id] = n;
    }
    // Nested objects may carry ids too (a texture inside a bsdf).
    for (const pugi::xpath_node& inner : n.select_nodes(".//*[@id]")) {
      pugi::xml_node e = inner.node();
      if (std::string(e.name()) == "ref") continue;
      c.ids.emplace(c.attribute(e, "id").value_or(""), e);
    }
  }
  c.out.document["camera"] = nullptr;
  c.out.document["render"] = {{"integrator", "path"}, {"max_depth", -1}};
  c.out.document["materials"] = scene_json::Json::object();
  c.out.document["lights"] = scene_json::Json::array();
  c.out.document["shapes"] = scene_json::Json::array();
  bool have_sensor = false;
  int shape_index = 0;
  for (pugi::xml_node n : children) {
    const std::string tag = n.name();
    if (tag == "default" || tag == "bsdf" || tag == "texture") continue;  // used where named
    if (tag == "sensor") {
      if (have_sensor) {
        c.note(n, "a second <sensor>: candela renders the first one only");
        continue;
      }
      convert_sensor(c, n);
      have_sensor = true;
    } else if (tag == "integrator") {
      convert_integrator(c, n);
    } else if (tag == "shape") {
      convert_shape(c, n, shape_index++);
    } else if (tag == "emitter") {
      convert_emitter(c, n);
    } else if (tag == "medium" || tag == "phase") {
      c.note(n, fmt::format("<{}>: participating media are not supported (skipped)", tag));
    } else {
      c.fail(n, fmt::format("unexpected <{}> in <scene>; expected one of: sensor, integrator, "
                            "shape, emitter, bsdf, texture, default, include",
                            tag));
    }
  }
  if (!have_sensor)
    c.fail(root,
           "the scene has no <sensor>; candela needs a camera (add <sensor type=\"perspective\">)");
  if (c.out.document["lights"].empty()) c.out.document.erase("lights");
  return std::move(c.out);
}

}  // namespace candela
