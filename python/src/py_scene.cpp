#include "py_scene.h"

#include <fmt/format.h>
#include <pybind11/stl.h>

#include <cmath>
#include <fstream>

#include "candela/core/error.h"
#include "candela/job/render_job.h"
#include "candela/job/render_overrides.h"
#include "candela/job/settings_check.h"
#include "candela/scene/load_scene.h"
#include "candela/scene/scene_json.h"
#include "py_json.h"
#include "py_render.h"

namespace py = pybind11;

namespace candela::python {

PyScene::PyScene(py::dict document, std::string path, std::string format,
                 std::shared_ptr<const MeshTable> meshes, std::vector<std::string> notes)
    : document_(std::move(document)),
      path_(std::move(path)),
      format_(std::move(format)),
      meshes_(std::move(meshes)),
      notes_(std::move(notes)) {}

PyScene PyScene::from_file(const std::string& path) {
  ImportedScene imported = import_scene(path);
  py::dict document = to_python(imported.document);
  return PyScene(std::move(document), path, imported.format,
                 std::make_shared<const MeshTable>(std::move(imported.meshes)),
                 std::move(imported.notes));
}

PyScene PyScene::from_dict(const py::dict& document, const std::string& path) {
  return PyScene(to_python(to_json(document, path)), path, "candela", nullptr, {});
}

Scene PyScene::build(const RenderArgs& args) const {
  scene_json::Json document = to_json(document_, path_);
  // settings={"path": {...}}: merged into render.NAME, so the loader and the settings check
  // report a bad one at /render/NAME/KEY as they would in a file.
  if (!args.settings.is_none()) {
    if (!py::isinstance<py::dict>(args.settings))
      throw InputError(fmt::format(
          "render(settings=...): expected a dict of integrator name -> dict of settings, e.g. "
          "{{\"path\": {{\"max_depth\": 4}}}}, found a {}",
          py::str(py::type::handle_of(args.settings).attr("__name__")).cast<std::string>()));
    const scene_json::Json settings = to_json(args.settings, "render(settings=...)");
    if (!document.contains("render")) document["render"] = scene_json::Json::object();
    for (const auto& [name, values] : settings.items()) {
      if (!values.is_object())
        throw InputError(fmt::format(
            "render(settings=...): /{}: expected a dict of settings, e.g. {{\"max_depth\": 4}}, "
            "found {}",
            name, values.dump().substr(0, 100)));
      scene_json::Json& target = document["render"][name];
      if (target.is_null()) target = scene_json::Json::object();
      if (!target.is_object()) target = scene_json::Json::object();  // the loader reports it
      for (const auto& [key, value] : values.items()) target[key] = value;
    }
  }
  Scene scene = load_scene_document(document, path_, meshes_.get());
  validate_integrator_settings(scene);
  const RenderOverrides& o = args.overrides;
  if (o.spp && *o.spp < 1)
    throw InputError(
        fmt::format("render(spp={}): expected a positive number of samples per pixel", *o.spp));
  if (o.time_s && !(std::isfinite(*o.time_s) && *o.time_s > 0.0))
    throw InputError(
        fmt::format("render(time={}): expected a positive finite number of seconds", *o.time_s));
  apply_render_overrides(scene, o, "render(accel=...):");
  if (args.resolution)
    apply_resolution(scene, args.resolution->first, args.resolution->second,
                     "render(resolution=...)");
  if (args.paths) scene.render.paths = *args.paths;
  if (!args.lpe.is_none()) {
    if (!py::isinstance<py::dict>(args.lpe))
      throw InputError(
          "render(lpe=...): expected a dict of layer name -> expression, e.g. "
          "{\"direct\": \"L D E\"}");
    for (const auto& [name, expression] : args.lpe.cast<py::dict>()) {
      const std::string what =
          fmt::format("render(lpe={{{}: {}}})", py::repr(name).cast<std::string>().substr(0, 60),
                      py::repr(expression).cast<std::string>().substr(0, 100));
      if (!py::isinstance<py::str>(name) || !py::isinstance<py::str>(expression))
        throw InputError(what + ": expected str names and str expressions");
      add_lpe_layer(scene, name.cast<std::string>(), expression.cast<std::string>(), what);
    }
  }
  check_light_path_expressions(scene);
  resolve_integrator(scene);  // an unknown integrator fails before any work
  return scene;
}

std::string PyScene::to_json_text(int indent) const {
  return to_json(document_, path_).dump(indent);
}

namespace {

py::object item_of(PyScene& scene, const std::string& key) {
  py::dict& d = scene.document();
  if (!d.contains(key)) throw py::key_error(key);
  return d[py::str(key)];
}

}  // namespace

void bind_scene(py::module_& m) {
  py::class_<PyScene>(m, "Scene", R"doc(
A scene: its document (candela's JSON format) as a dict you can read and edit, e.g.
scene["materials"]["red"]["albedo"] = [0.7, 0.1, 0.1]. Edits are checked when the scene is
rendered or validated, with the loader's messages (candela.SceneError).)doc")
      .def(py::init([](const py::dict& document, const std::string& path) {
             return PyScene::from_dict(document, path);
           }),
           py::arg("document"), py::arg("path") = "<dict>",
           "a scene from a dict in candela's JSON format (a deep copy); `path` is used in "
           "messages and relative file names are relative to its folder")
      .def("__getitem__", &item_of)
      .def("__setitem__", [](PyScene& s, const std::string& key,
                             py::object value) { s.document()[py::str(key)] = std::move(value); })
      .def("__delitem__",
           [](PyScene& s, const std::string& key) {
             if (!s.document().contains(key)) throw py::key_error(key);
             PyDict_DelItemString(s.document().ptr(), key.c_str());
           })
      .def("__contains__",
           [](PyScene& s, const std::string& key) { return s.document().contains(key); })
      .def("__iter__", [](PyScene& s) { return py::iter(s.document()); })
      .def("__len__", [](PyScene& s) { return py::len(s.document()); })
      .def("keys", [](PyScene& s) { return s.document().attr("keys")(); })
      .def_property_readonly(
          "document", [](PyScene& s) { return s.document(); },
          "the scene's dict itself (edits change the scene)")
      .def_property_readonly("path", &PyScene::path)
      .def_property_readonly("format", &PyScene::format,
                             "the file's format: candela, pbrt-v4, mitsuba3 or tungsten")
      .def_property_readonly("notes", &PyScene::notes,
                             "what an importer could not map exactly, one line each")
      .def(
          "validate", [](const PyScene& s) { s.build({}); },
          "loads the document as render() would: raises candela.SceneError if it is not valid")
      .def("to_json", &PyScene::to_json_text, py::arg("indent") = 2, "the document as JSON text")
      .def(
          "save",
          [](const PyScene& s, const std::string& path) {
            std::ofstream out(path);
            out << s.to_json_text(2) << "\n";
            if (!out.flush()) throw py::value_error(fmt::format("cannot write '{}'", path));
          },
          py::arg("path"), "writes the document as a candela JSON file")
      .def(
          "render",
          [](const PyScene& s, std::optional<std::string> integrator, std::optional<int> spp,
             std::optional<unsigned long long> seed, int threads, py::object settings,
             std::optional<std::string> paths, py::object lpe, py::object progress,
             std::optional<double> time, std::optional<int> max_depth,
             std::optional<std::pair<long long, long long>> resolution,
             std::optional<std::string> accel) {
            RenderArgs args{
                {integrator, spp, time, max_depth, seed, accel}, resolution, settings, paths, lpe};
            if (threads < 0)
              throw InputError(
                  fmt::format("render(threads={}): expected 0 (all cores) or more", threads));
            return render_from_python(s.build(args), threads, progress);
          },
          py::arg("integrator") = py::none(), py::arg("spp") = py::none(),
          py::arg("seed") = py::none(), py::arg("threads") = 0, py::arg("settings") = py::none(),
          py::arg("paths") = py::none(), py::arg("lpe") = py::none(),
          py::arg("progress") = py::none(), py::arg("time") = py::none(),
          py::arg("max_depth") = py::none(), py::arg("resolution") = py::none(),
          py::arg("accel") = py::none(), R"doc(
Renders the scene and returns a candela.Image. Arguments override the scene's render settings as
the CLI's options do: integrator (-i), spp, seed, threads (0 = all cores), settings
({"path": {"max_depth": 4}}, like render.NAME in the file), paths (--paths "L D? S* E"), lpe
({"direct": "L D E"}: layers in .layers), progress (called with the fraction done, from this
thread), time (a budget in seconds), max_depth, resolution ((width, height)), accel.
The GIL is released while rendering; Ctrl-C raises candela.RenderInterrupted (a
KeyboardInterrupt) whose .image is the image so far.)doc")
      .def("__repr__", [](PyScene& s) {
        return fmt::format("<candela.Scene '{}' ({})>", s.path(), s.format());
      });

  m.def(
      "load", [](const std::string& path) { return PyScene::from_file(path); }, py::arg("path"),
      "loads a scene file: candela's JSON, pbrt-v4 (.pbrt), Mitsuba 3 (.xml) or Tungsten (.json)");
}

}  // namespace candela::python
