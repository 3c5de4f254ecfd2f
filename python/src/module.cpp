// The Python module `candela` (docs/PYTHON.md): pybind11 bindings of the library, the shape of
// DESIGN.md section 7. Each file binds one thing: py_scene (Scene, load), py_render (the render
// loop: GIL, progress, Ctrl-C), py_image (Image), py_compare (compare), py_json (dict <-> JSON).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <fmt/format.h>

#include <cstring>
#include <optional>
#include <variant>

#include "candela/core/error.h"
#include "candela/core/log.h"
#include "candela/image/image_io.h"
#include "candela/job/registry.h"
#include "py_compare.h"
#include "py_image.h"
#include "py_render.h"
#include "py_scene.h"

namespace py = pybind11;

namespace {

py::object setting_value(const candela::SettingValue& v) {
  if (const bool* b = std::get_if<bool>(&v)) return py::bool_(*b);
  if (const double* d = std::get_if<double>(&v)) return py::float_(*d);
  return py::str(std::get<std::string>(v));
}

const char* setting_type(candela::SettingSpec::Type t) {
  using T = candela::SettingSpec::Type;
  switch (t) {
    case T::kBool:
      return "bool";
    case T::kInteger:
      return "int";
    case T::kString:
      return "str";
    case T::kNumber:
      break;
  }
  return "float";
}

py::list integrator_list() {
  py::list list;
  for (const candela::IntegratorInfo& info : candela::integrator_registry()) {
    py::list settings;
    for (const candela::SettingSpec& s : info.settings) {
      py::dict d;
      d["key"] = s.key;
      d["type"] = setting_type(s.type);
      d["default"] = setting_value(s.default_value);
      d["doc"] = s.doc;
      if (!s.choices.empty()) d["choices"] = s.choices;
      if (s.type == candela::SettingSpec::Type::kNumber ||
          s.type == candela::SettingSpec::Type::kInteger) {
        d["min"] = s.min;
        d["max"] = s.max;
      }
      settings.append(d);
    }
    py::dict d;
    d["name"] = info.name;
    d["summary"] = info.summary;
    d["settings"] = settings;
    d["light_path_expressions"] = info.supports_lpe;
    d["ray_tree"] = info.has_ray_tree;
    list.append(d);
  }
  return list;
}

}  // namespace

PYBIND11_MODULE(candela, m) {
  m.doc() =
      "candela: one scene, every classic lighting algorithm (docs/PYTHON.md). "
      "candela.load(path) or candela.Scene(dict), then scene.render(integrator=..., spp=...).";
  // Every InputError of the library (a bad scene, setting, argument or file) is a SceneError;
  // its message is the CLI's: file, JSON pointer, what was expected, what was found.
  py::register_exception<candela::InputError>(m, "SceneError", PyExc_ValueError);
  candela::python::bind_image(m);
  candela::python::bind_render(m);
  candela::python::bind_scene(m);
  candela::python::bind_compare(m);
  m.def("integrators", &integrator_list,
        "every integrator: name, summary, settings (key, type, default, doc, range or choices)");
  m.def(
      "read_image",
      [](const std::string& path, std::optional<std::string> layer) {
        candela::Image image;
        if (layer) {
          std::optional<candela::Image> found = candela::read_image_layer(path, *layer);
          if (!found)
            throw candela::InputError(
                fmt::format("{}: no layer '{}' (an EXR file's "
                            "<layer>.R, .G, .B channels)",
                            path, layer->substr(0, 100)));
          image = std::move(*found);
        } else {
          image = candela::read_image(path);
        }
        py::array_t<float> array({image.height, image.width, 3});
        std::memcpy(array.mutable_data(), image.rgb.data(), image.rgb.size() * sizeof(float));
        return array;
      },
      py::arg("path"), py::arg("layer") = py::none(),
      "an image file (.exr, .pfm, .hdr: linear; .png, .jpg: sRGB decoded to linear) as numpy "
      "H x W x 3 float32, read as the CLI reads textures and references; `layer`: an EXR layer "
      "with R, G, B channels (e.g. 'variance' or a light path expression's)");
  m.def(
      "set_log_level",
      [](const std::string& level) {
        using candela::LogLevel;
        const std::pair<const char*, LogLevel> levels[] = {{"debug", LogLevel::kDebug},
                                                           {"info", LogLevel::kInfo},
                                                           {"warning", LogLevel::kWarning},
                                                           {"error", LogLevel::kError},
                                                           {"quiet", LogLevel::kQuiet}};
        for (const auto& [name, value] : levels)
          if (level == name) return candela::set_log_level(value);
        throw candela::InputError("set_log_level('" + level.substr(0, 100) +
                                  "'): expected debug, info, warning, error or quiet");
      },
      py::arg("level"),
      "what candela logs to stderr: debug, info (default), warning, error, quiet");
}
