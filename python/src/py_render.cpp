#include "py_render.h"

#include <fmt/format.h>

#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

#include "candela/core/parallel.h"
#include "candela/core/progress.h"
#include "candela/job/render_job.h"

namespace py = pybind11;

namespace candela::python {

namespace {

// candela.RenderInterrupted, made once by bind_render.
py::handle g_interrupted_type;

[[noreturn]] void raise_interrupted(RenderResult&& result) {
  const bool has_image = result.film && result.film->total_samples() > 0;
  const std::string message =
      has_image ? fmt::format(
                      "render interrupted after {:.4g} of {} samples per pixel; the image "
                      "so far is in .image",
                      achieved_spp(result), result.spp)
                : std::string("render interrupted before any pass was finished: no image");
  py::object exception = py::reinterpret_borrow<py::object>(g_interrupted_type)(message);
  exception.attr("image") =
      has_image ? py::cast(make_image(std::move(result))) : py::object(py::none());
  PyErr_SetObject(g_interrupted_type.ptr(), exception.ptr());
  throw py::error_already_set();
}

}  // namespace

std::shared_ptr<PyImage> render_from_python(const Scene& scene, int threads,
                                            const py::object& progress) {
  using namespace std::chrono_literals;
  RenderControl control;
  control.time_budget_s = scene.render.time_budget_s;
  ThreadLimit limit(threads);

  RenderResult result;
  std::exception_ptr failure;
  std::mutex mutex;
  std::condition_variable finished;
  bool done = false;
  std::thread worker([&] {
    try {
      result = render_scene(scene, control);
    } catch (...) {
      failure = std::current_exception();
    }
    const std::lock_guard lock(mutex);
    done = true;
    finished.notify_all();
  });

  // A Python error (Ctrl-C, or the callback's own) waits here until the render has stopped.
  std::optional<py::error_already_set> pending;
  double reported = -1.0;
  for (bool stopped = false; !stopped;) {
    {
      py::gil_scoped_release release;
      std::unique_lock lock(mutex);
      stopped = finished.wait_for(lock, 50ms, [&] { return done; });
    }
    if (pending) continue;
    if (PyErr_CheckSignals() != 0) {
      pending.emplace();
      control.cancel = true;
      continue;
    }
    if (progress.is_none() || stopped) continue;
    const double fraction = progress_fraction(control);
    if (fraction <= reported) continue;
    reported = fraction;
    try {
      progress(fraction);
    } catch (py::error_already_set& e) {
      pending.emplace(std::move(e));
      control.cancel = true;
    }
  }
  worker.join();

  if (failure) std::rethrow_exception(failure);
  if (pending) {
    if (pending->matches(PyExc_KeyboardInterrupt)) raise_interrupted(std::move(result));
    throw std::move(*pending);
  }
  if (!progress.is_none() && result.complete && reported < 1.0) progress(1.0);
  return make_image(std::move(result));
}

void bind_render(py::module_& m) {
  g_interrupted_type = PyErr_NewExceptionWithDoc(
      "candela.RenderInterrupted",
      "Ctrl-C (KeyboardInterrupt) during Scene.render: the render stopped; .image is the image "
      "so far (None if no pass was finished).",
      PyExc_KeyboardInterrupt, nullptr);
  m.attr("RenderInterrupted") = py::reinterpret_borrow<py::object>(g_interrupted_type);
}

}  // namespace candela::python
