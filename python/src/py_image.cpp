#include "py_image.h"

#include <fmt/format.h>

#include <set>

#include "candela/core/error.h"
#include "candela/film/film_stats.h"
#include "candela/image/image_format.h"
#include "candela/image/image_io.h"
#include "candela/job/render_job.h"

namespace py = pybind11;

namespace candela::python {

namespace {

// The layers of Film::aov_layers() that are AOVs (the rest are light path expressions and the
// traversal counts).
const std::set<std::string>& aov_names() {
  static const std::set<std::string> names = {"albedo", "normal", "depth", "samples", "variance"};
  return names;
}

py::dict layer_views(const PyImage& image, py::handle owner, bool aovs) {
  py::dict views;
  for (const ImageLayer& layer : image.layers)
    if (aov_names().count(layer.name) == (aovs ? 1u : 0u))
      views[py::str(layer.name)] = float_view(layer.data.data(), image.rgb.width, image.rgb.height,
                                              static_cast<int>(layer.channels.size()), owner);
  return views;
}

}  // namespace

py::tuple color_tuple(const Color& c) {
  return py::make_tuple(c.r, c.g, c.b);
}

std::shared_ptr<PyImage> make_image(RenderResult&& result) {
  auto image = std::make_shared<PyImage>();
  image->rgb = result.film->resolve();
  image->layers = result.film->aov_layers();
  image->integrator = result.integrator;
  image->spp = achieved_spp(result);
  image->spp_requested = result.spp;
  image->prepare_s = result.prepare_s;
  image->render_s = result.render_s;
  image->interrupted = result.interrupted;
  image->out_of_time = result.out_of_time;
  image->complete = result.complete;
  image->display_referred = result.display_referred;
  image->film = std::move(result.film);
  return image;
}

py::array float_view(const float* data, int width, int height, int channels, py::handle owner) {
  const auto f = static_cast<py::ssize_t>(sizeof(float));
  if (channels == 1)
    return py::array(py::dtype::of<float>(), {height, width}, {f * width, f}, data, owner);
  return py::array(py::dtype::of<float>(), {height, width, channels},
                   {f * width * channels, f * channels, f}, data, owner);
}

void bind_image(py::module_& m) {
  py::class_<PyImage, std::shared_ptr<PyImage>>(m, "Image", py::buffer_protocol(), R"doc(
A render: float32 linear radiance, height x width x 3 (numpy.asarray(image) is a view, no copy).
.aov holds the AOVs (albedo, normal, depth, samples, variance) and .layers the light path
expression layers, each a view of height x width (x channels).)doc")
      .def_buffer([](PyImage& image) {
        const auto f = static_cast<py::ssize_t>(sizeof(float));
        return py::buffer_info(image.rgb.rgb.data(), f, py::format_descriptor<float>::format(), 3,
                               {static_cast<py::ssize_t>(image.rgb.height),
                                static_cast<py::ssize_t>(image.rgb.width), py::ssize_t{3}},
                               {f * 3 * image.rgb.width, f * 3, f}, /*readonly=*/true);
      })
      .def_property_readonly(
          "array",
          [](py::object self) {
            const PyImage& image = self.cast<const PyImage&>();
            return float_view(image.rgb.rgb.data(), image.rgb.width, image.rgb.height, 3, self);
          },
          "the image as a numpy array (a read-only view, H x W x 3 float32)")
      .def_property_readonly(
          "aov",
          [](py::object self) { return layer_views(self.cast<const PyImage&>(), self, true); },
          "dict: albedo, normal, depth, samples, variance (those the integrator writes)")
      .def_property_readonly(
          "layers",
          [](py::object self) { return layer_views(self.cast<const PyImage&>(), self, false); },
          "dict: the light path expression layers (render(lpe=...)) and 'traversal'")
      .def_property_readonly("width", [](const PyImage& i) { return i.rgb.width; })
      .def_property_readonly("height", [](const PyImage& i) { return i.rgb.height; })
      .def_property_readonly(
          "shape", [](const PyImage& i) { return py::make_tuple(i.rgb.height, i.rgb.width, 3); })
      .def_readonly("integrator", &PyImage::integrator)
      .def_readonly("spp", &PyImage::spp, "samples per pixel the render took")
      .def_readonly("spp_requested", &PyImage::spp_requested)
      .def_readonly("prepare_time", &PyImage::prepare_s, "seconds")
      .def_readonly("render_time", &PyImage::render_s, "seconds")
      .def_readonly("interrupted", &PyImage::interrupted)
      .def_readonly("out_of_time", &PyImage::out_of_time)
      .def_readonly("complete", &PyImage::complete)
      .def_property_readonly(
          "mean",
          [](const PyImage& i) {
            return color_tuple(region_stats(*i.film, 0, 0, i.rgb.width, i.rgb.height).mean);
          },
          "the image mean (R, G, B)")
      .def_property_readonly(
          "standard_error",
          [](const PyImage& i) {
            return color_tuple(
                region_stats(*i.film, 0, 0, i.rgb.width, i.rgb.height).standard_error);
          },
          "the Monte Carlo standard error of the image mean (R, G, B), from the pixel variances")
      .def(
          "write",
          [](const PyImage& i, const std::string& path, double exposure) {
            WriteOptions options;
            options.exposure = exposure;
            options.srgb = !i.display_referred;
            write_image(path, i.rgb, options,
                        image_format_for_writing(path) == ImageFormat::kExr
                            ? i.layers
                            : std::vector<ImageLayer>{});
          },
          py::arg("path"), py::arg("exposure") = 0.0,
          "writes the image as the CLI does: .exr (linear float, with every layer), .pfm, .png "
          "(sRGB, after exposure in stops)")
      .def("__repr__", [](const PyImage& i) {
        return fmt::format("<candela.Image {}x{} {} {:.4g} spp{}>", i.rgb.width, i.rgb.height,
                           i.integrator, i.spp, i.interrupted ? " (interrupted)" : "");
      });
}

}  // namespace candela::python
