// One render from Python (docs/PYTHON.md, "Rendering"): the render runs on a thread of its own
// with the GIL released, so other Python threads go on; the calling (main) thread wakes every
// 50 ms to call the progress callback with the fraction done (core/progress.h) and to let
// Python see signals (PyErr_CheckSignals). Ctrl-C, or a KeyboardInterrupt the callback raises,
// cancels the render (RenderControl::cancel: within a second, render_control.h) and raises
// candela.RenderInterrupted, a KeyboardInterrupt that carries the image so far as `.image`.
#pragma once

#include <pybind11/pybind11.h>

#include <memory>

#include "candela/scene/scene.h"
#include "py_image.h"

namespace candela::python {

// threads: 0 = all cores. progress: None or a callable taking a float in [0, 1].
std::shared_ptr<PyImage> render_from_python(const Scene& scene, int threads,
                                            const pybind11::object& progress);

// Declares candela.RenderInterrupted in `m`.
void bind_render(pybind11::module_& m);

}  // namespace candela::python
