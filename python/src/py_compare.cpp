// candela.compare and candela.compare_images: `candela compare` as data (job/compare.h): image
// means, standard errors, the grid of blocks, the verdict and the false-colour difference image.
#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cstring>

#include "candela/core/error.h"
#include "candela/job/compare.h"
#include "py_compare.h"
#include "py_image.h"
#include "py_render.h"
#include "py_scene.h"

namespace py = pybind11;

namespace candela::python {

namespace {

py::array owned_rgb(const Image& image) {
  py::array_t<float> array({image.height, image.width, 3});
  std::memcpy(array.mutable_data(), image.rgb.data(), image.rgb.size() * sizeof(float));
  return array;
}

py::dict comparison(const PyImage& a, const PyImage& b, const CompareOptions& options) {
  if (a.rgb.width != b.rgb.width || a.rgb.height != b.rgb.height)
    throw InputError(
        fmt::format("compare: the images are {}x{} and {}x{}: they must have the "
                    "same size",
                    a.rgb.width, a.rgb.height, b.rgb.width, b.rgb.height));
  const FilmComparison c = compare_films(*a.film, *b.film, options);
  py::dict d;
  d["mean_a"] = color_tuple(c.mean_a);
  d["mean_b"] = color_tuple(c.mean_b);
  d["standard_error_a"] = color_tuple(c.se_a);
  d["standard_error_b"] = color_tuple(c.se_b);
  d["relative_difference"] = color_tuple(c.relative_difference);
  d["mean_agrees"] = c.mean_agrees;
  d["blocks"] = c.blocks;
  d["blocks_outside"] = c.blocks_outside;
  py::dict worst;
  worst["x"] = c.worst_block_x;
  worst["y"] = c.worst_block_y;
  worst["ratio"] = c.worst_block_ratio;
  d["worst_block"] = worst;
  d["agree"] = c.agree();
  d["difference"] = owned_rgb(difference_image(*a.film, *b.film));
  return d;
}

CompareOptions options_of(int grid, double mean_tolerance, double block_tolerance, double sigmas) {
  if (grid < 1) throw InputError(fmt::format("compare(grid={}): expected 1 or more", grid));
  CompareOptions o;
  o.grid = grid;
  o.mean_tolerance = mean_tolerance;
  o.block_tolerance = block_tolerance;
  o.sigmas = sigmas;
  return o;
}

}  // namespace

void bind_compare(py::module_& m) {
  m.def(
      "compare_images",
      [](const PyImage& a, const PyImage& b, int grid, double mean_tolerance,
         double block_tolerance, double sigmas) {
        return comparison(a, b, options_of(grid, mean_tolerance, block_tolerance, sigmas));
      },
      py::arg("a"), py::arg("b"), py::arg("grid") = 8, py::arg("mean_tolerance") = 0.01,
      py::arg("block_tolerance") = 0.03, py::arg("sigmas") = 5.0, R"doc(
Compares two renders of one scene as `candela compare` does: they agree when
|a - b| <= tolerance |b| + sigmas sqrt(se_a^2 + se_b^2) for the image mean and for each of
grid x grid blocks. Returns a dict: mean_a, mean_b, standard_error_a, standard_error_b,
relative_difference, mean_agrees, blocks, blocks_outside, worst_block {x, y, ratio}, agree, and
difference (numpy H x W x 3: luminance of a - b in false colour, red where a is brighter).)doc");

  m.def(
      "compare",
      [](const PyScene& scene, const std::vector<std::string>& integrators, std::optional<int> spp,
         std::optional<unsigned long long> seed, int threads, py::object settings,
         std::optional<double> time, std::optional<std::pair<long long, long long>> resolution,
         int grid) {
        if (integrators.size() < 2)
          throw InputError(
              "compare: expected at least two integrators, e.g. [\"path\", \"radiosity\"]");
        const CompareOptions options = options_of(grid, 0.01, 0.03, 5.0);
        std::vector<std::string> labels;
        std::vector<Scene> scenes;
        for (size_t i = 0; i < integrators.size(); ++i) {
          const auto count = std::count(integrators.begin(), integrators.end(), integrators[i]);
          labels.push_back(count > 1 ? fmt::format("{}#{}", integrators[i], i + 1)
                                     : integrators[i]);
          RenderArgs args;
          args.overrides.integrator = integrators[i];
          args.overrides.spp = spp;
          args.overrides.seed = seed;
          args.overrides.time_s = time;
          args.resolution = resolution;
          args.settings = settings;
          scenes.push_back(scene.build(args));  // every scene checks before any work
        }
        py::dict images;
        std::vector<std::shared_ptr<PyImage>> rendered;
        for (size_t i = 0; i < scenes.size(); ++i) {
          rendered.push_back(render_from_python(scenes[i], threads, py::none()));
          images[py::str(labels[i])] = rendered.back();
        }
        py::list pairs;
        bool all_agree = true;
        for (size_t i = 0; i < rendered.size(); ++i)
          for (size_t j = i + 1; j < rendered.size(); ++j) {
            py::dict pair = comparison(*rendered[i], *rendered[j], options);
            pair["a"] = labels[i];
            pair["b"] = labels[j];
            all_agree = all_agree && pair["agree"].cast<bool>();
            pairs.append(pair);
          }
        py::dict report;
        report["images"] = images;
        report["pairs"] = pairs;
        report["agree"] = all_agree;
        return report;
      },
      py::arg("scene"), py::arg("integrators"), py::arg("spp") = py::none(),
      py::arg("seed") = py::none(), py::arg("threads") = 0, py::arg("settings") = py::none(),
      py::arg("time") = py::none(), py::arg("resolution") = py::none(), py::arg("grid") = 8,
      R"doc(
Renders `scene` with each integrator (same camera, seed and budget) and compares every pair, as
`candela compare` does. Returns {"images": {name: Image}, "pairs": [dict of compare_images with
"a" and "b"], "agree": bool}.)doc");
}

}  // namespace candela::python
