// candela.compare (render one scene with several integrators and compare every pair) and
// candela.compare_images (two renders), as data.
#pragma once

#include <pybind11/pybind11.h>

namespace candela::python {

void bind_compare(pybind11::module_& m);

}  // namespace candela::python
