// candela.Image: a finished (or interrupted) render as numpy sees it. The beauty image is the
// film's resolve(), float32 H x W x 3, the same floats the CLI writes to an EXR; numpy views it
// without a copy (the buffer protocol; the array keeps the Image alive). The AOVs and layers of
// Film::aov_layers() are views too: H x W x C, or H x W for one channel.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <string>
#include <vector>

#include "candela/film/film.h"
#include "candela/image/image.h"
#include "candela/job/render_job.h"

namespace candela::python {

struct PyImage {
  std::shared_ptr<const Film> film;  // for compare() and the statistics
  Image rgb;                         // film->resolve()
  std::vector<ImageLayer> layers;    // film->aov_layers()
  std::string integrator;
  double spp = 0.0;       // samples per pixel the render took
  int spp_requested = 0;  // the budget asked for
  double prepare_s = 0.0, render_s = 0.0;
  bool interrupted = false, out_of_time = false, complete = false;
  bool display_referred = false;  // written to PNG without the sRGB curve (Integrator)
};

// What a RenderResult becomes (its film is moved).
std::shared_ptr<PyImage> make_image(RenderResult&& result);

// A float32 view of `data` (rows of `width` pixels of `channels` floats) that keeps `owner`
// alive; H x W for one channel, H x W x C otherwise.
pybind11::array float_view(const float* data, int width, int height, int channels,
                           pybind11::handle owner);

// (r, g, b) as a Python tuple of floats.
pybind11::tuple color_tuple(const Color& c);

void bind_image(pybind11::module_& m);

}  // namespace candela::python
