// Python values <-> the scene document (candela's JSON format, DESIGN.md section 2): dict, list
// or tuple, str, int, float, bool, None, and numpy arrays and scalars (through .tolist()).
#pragma once

#include <pybind11/pybind11.h>

#include <string>

#include "candela/scene/json_reader.h"

namespace candela::python {

// Throws InputError "<where>: <pointer>: expected ..., found ..." (the form of the loader's
// messages) for a value JSON cannot hold: a key that is not a str, a set, an arbitrary object,
// an int beyond 64 bits.
scene_json::Json to_json(pybind11::handle value, const std::string& where,
                         const std::string& pointer = "");

pybind11::object to_python(const scene_json::Json& value);

}  // namespace candela::python
