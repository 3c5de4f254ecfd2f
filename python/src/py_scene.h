// candela.Scene: a scene document (candela's JSON format, DESIGN.md section 2) held as a Python
// dict that scripts read and edit (scene["materials"]["red"]["albedo"] = [0.7, 0.1, 0.1]), the
// in-memory meshes of an imported file, and the path that relative file names and messages use.
// Nothing is checked on an edit: validate() and render() load the document with the same loader
// and messages as a file (candela.SceneError, whose text has the JSON pointer).
#pragma once

#include <pybind11/pybind11.h>

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "candela/job/render_overrides.h"
#include "candela/scene/importers/imported_scene.h"
#include "candela/scene/scene.h"

namespace candela::python {

// The arguments of Scene.render (and of compare) that change the loaded scene: the CLI's
// overrides (job/render_overrides.h) and what the module adds.
struct RenderArgs {
  RenderOverrides overrides;
  std::optional<std::pair<long long, long long>> resolution;
  pybind11::object settings = pybind11::none();  // {"path": {"max_depth": 4}, ...}
  std::optional<std::string> paths;
  pybind11::object lpe = pybind11::none();  // {"direct": "L D E", ...}
};

class PyScene {
 public:
  PyScene(pybind11::dict document, std::string path, std::string format,
          std::shared_ptr<const MeshTable> meshes, std::vector<std::string> notes);
  static PyScene from_file(const std::string& path);
  // A deep copy of `document` (converted to JSON and back, which checks that it is JSON).
  static PyScene from_dict(const pybind11::dict& document, const std::string& path);

  pybind11::dict& document() { return document_; }
  const std::string& path() const { return path_; }
  const std::string& format() const { return format_; }
  const std::vector<std::string>& notes() const { return notes_; }

  // The document with `args` applied, loaded and checked (InputError on any problem).
  Scene build(const RenderArgs& args) const;
  std::string to_json_text(int indent) const;

 private:
  pybind11::dict document_;
  std::string path_;
  std::string format_;
  std::shared_ptr<const MeshTable> meshes_;
  std::vector<std::string> notes_;
};

void bind_scene(pybind11::module_& m);

}  // namespace candela::python
