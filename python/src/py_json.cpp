#include "py_json.h"

#include <fmt/format.h>

#include "candela/core/error.h"

namespace py = pybind11;

namespace candela::python {

namespace {

std::string type_name(py::handle value) {
  return py::str(py::type::handle_of(value).attr("__name__")).cast<std::string>();
}

}  // namespace

scene_json::Json to_json(py::handle value, const std::string& where, const std::string& pointer) {
  using scene_json::Json;
  const std::string at = pointer.empty() ? "/" : pointer;
  if (value.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
  if (py::isinstance<py::int_>(value)) {
    try {
      return value.cast<long long>();
    } catch (const py::cast_error&) {
      throw InputError(fmt::format("{}: {}: expected a number that fits in 64 bits, found {}",
                                   where, at, py::str(value).cast<std::string>().substr(0, 100)));
    }
  }
  if (py::isinstance<py::float_>(value)) return value.cast<double>();
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::dict>(value)) {
    Json object = Json::object();
    for (const auto& [key, item] : value.cast<py::dict>()) {
      if (!py::isinstance<py::str>(key))
        throw InputError(fmt::format("{}: {}: expected keys that are str, found the key {} ({})",
                                     where, at, py::repr(key).cast<std::string>().substr(0, 100),
                                     type_name(key)));
      const std::string k = key.cast<std::string>();
      object[k] = to_json(item, where, scene_json::child_pointer(pointer, k));
    }
    return object;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    Json array = Json::array();
    size_t i = 0;
    for (const py::handle item : value)
      array.push_back(to_json(item, where, fmt::format("{}/{}", pointer, i++)));
    return array;
  }
  // numpy arrays and scalars (float32, int64, bool_ ...): their Python equivalents.
  if (py::hasattr(value, "tolist") && py::hasattr(value, "dtype"))
    return to_json(value.attr("tolist")(), where, pointer);
  throw InputError(fmt::format(
      "{}: {}: expected a JSON value (dict, list, tuple, str, int, float, bool or None), found "
      "a Python {}",
      where, at, type_name(value)));
}

py::object to_python(const scene_json::Json& value) {
  using scene_json::Json;
  switch (value.type()) {
    case Json::value_t::null:
      return py::none();
    case Json::value_t::boolean:
      return py::bool_(value.get<bool>());
    case Json::value_t::number_integer:
      return py::int_(value.get<long long>());
    case Json::value_t::number_unsigned:
      return py::int_(value.get<unsigned long long>());
    case Json::value_t::number_float:
      return py::float_(value.get<double>());
    case Json::value_t::string:
      return py::str(value.get_ref<const std::string&>());
    case Json::value_t::array: {
      py::list list;
      for (const Json& item : value) list.append(to_python(item));
      return list;
    }
    case Json::value_t::object: {
      py::dict dict;
      for (const auto& [key, item] : value.items()) dict[py::str(key)] = to_python(item);
      return dict;
    }
    default:  // binary and discarded values: a parsed scene has none
      return py::none();
  }
}

}  // namespace candela::python
