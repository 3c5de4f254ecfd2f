#include "candela/film/film.h"

#include <istream>
#include <limits>
#include <ostream>
#include <stdexcept>

#include <fmt/format.h>

#include "candela/core/error.h"
#include "candela/core/memory_budget.h"

namespace candela {

namespace {

// Checks the film's memory before the buffers are mapped (the Film constructor's initialiser).
size_t checked_pixel_count(int width, int height, const std::string& where) {
  CANDELA_CHECK(width > 0 && height > 0);
  require_memory(Film::bytes_needed(width, height, 0, false), where,
                 fmt::format("the pixels of a {} x {} film", width, height),
                 "lower the resolution");
  return static_cast<size_t>(width) * static_cast<size_t>(height);
}

}  // namespace

double Film::bytes_needed(int width, int height, size_t layers, bool aovs) {
  // Per pixel: the sums (Pixel), each layer's sum and its resolved float RGB, the AOV sums and
  // their EXR layers (albedo, normal and variance RGB, depth and samples), and the float RGB
  // image of resolve().
  constexpr double kRgb = 3.0 * sizeof(float);
  const double per_pixel = sizeof(Pixel) + kRgb +
                           static_cast<double>(layers) * (sizeof(Color) + kRgb) +
                           (aovs ? sizeof(Aov) + 3.0 * kRgb + 2.0 * sizeof(float) : 0.0);
  return static_cast<double>(width) * static_cast<double>(height) * per_pixel;
}

Film::Film(int width, int height, std::string where)
    : width_(width),
      height_(height),
      where_(std::move(where)),
      pixels_(checked_pixel_count(width, height, where_)) {}

void Film::enable_aovs() {
  if (aovs_.size() != 0) return;
  const size_t layers = layer_names_.size();
  require_memory(
      bytes_needed(width_, height_, layers, true), where_,
      fmt::format("the pixels of a {} x {} film with AOVs and {} layers", width_, height_, layers),
      "lower the resolution");
  aovs_ = LargeBuffer<Aov>(pixels_.size());
}

void Film::enable_traversal() {
  if (traversal_.size() != 0) return;
  require_memory(bytes_needed(width_, height_, layer_names_.size(), has_aovs()) +
                     static_cast<double>(pixels_.size()) * (sizeof(Traversal) + 2 * sizeof(float)),
                 where_,
                 fmt::format("the pixels of a {} x {} film with traversal counts", width_, height_),
                 "lower the resolution");
  traversal_ = LargeBuffer<Traversal>(pixels_.size());
}

double Film::traversal_nodes(int x, int y) const {
  const Traversal& t = traversal_[index(x, y)];
  return t.samples ? static_cast<double>(t.nodes) / static_cast<double>(t.samples) : 0.0;
}

double Film::traversal_primitives(int x, int y) const {
  const Traversal& t = traversal_[index(x, y)];
  return t.samples ? static_cast<double>(t.primitives) / static_cast<double>(t.samples) : 0.0;
}

void Film::enable_layers(std::vector<std::string> names) {
  require_memory(
      bytes_needed(width_, height_, names.size(), has_aovs()), where_,
      fmt::format("the pixels of a {} x {} film with {} layers", width_, height_, names.size()),
      "lower the resolution or use fewer --lpe layers");
  layer_names_ = std::move(names);
  layers_ = LargeBuffer<Color>(layer_names_.empty() ? 0 : pixels_.size() * layer_names_.size());
}

Color Film::layer_pixel(int x, int y, size_t layer) const {
  const uint32_t n = pixels_[index(x, y)].count;
  return n ? layers_[index(x, y) * layer_names_.size() + layer] / static_cast<double>(n)
           : Color(0.0);
}

Color Film::pixel(int x, int y) const {
  const Pixel& p = pixels_[index(x, y)];
  return p.count ? p.sum / static_cast<double>(p.count) : Color(0.0);
}

Color Film::pixel_variance(int x, int y) const {
  const Pixel& p = pixels_[index(x, y)];
  if (p.count < 2) return Color(0.0);
  const double n = p.count;
  const Color mean = p.sum / n;
  // s^2 = (sum x^2 - n mean^2) / (n - 1); the variance of the mean is s^2 / n.
  const Color s2 = glm::max(Color(0.0), (p.sum_sq - n * mean * mean) / (n - 1.0));
  return s2 / n;
}

uint64_t Film::total_samples() const {
  uint64_t n = 0;
  for (const Pixel& p : pixels_) n += p.count;
  return n;
}

Image Film::resolve() const {
  Image img(width_, height_);
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) img.set(x, y, pixel(x, y));
  return img;
}

std::vector<ImageLayer> Film::aov_layers() const {
  const size_t n = pixels_.size();
  std::vector<ImageLayer> layers;
  const auto layer = [&](const char* name, std::vector<std::string> channels) -> ImageLayer& {
    layers.push_back(ImageLayer{name, std::move(channels), {}});
    layers.back().data.reserve(n * layers.back().channels.size());
    return layers.back();
  };
  const auto push3 = [](ImageLayer& l, const Vec3& v) {
    for (int c = 0; c < 3; ++c) l.data.push_back(static_cast<float>(v[c]));
  };
  if (has_aovs()) {
    ImageLayer& albedo = layer("albedo", {"R", "G", "B"});
    for (size_t i = 0; i < n; ++i)
      push3(albedo, pixels_[i].count ? aovs_[i].albedo / double(pixels_[i].count) : Color(0.0));
    ImageLayer& normal = layer("normal", {"X", "Y", "Z"});
    for (size_t i = 0; i < n; ++i) {
      const double len = glm::length(aovs_[i].normal);
      push3(normal, len > 0.0 ? aovs_[i].normal / len : Vec3(0.0));
    }
    ImageLayer& depth = layer("depth", {"Z"});
    for (size_t i = 0; i < n; ++i)
      depth.data.push_back(aovs_[i].hits ? static_cast<float>(aovs_[i].depth / aovs_[i].hits)
                                         : std::numeric_limits<float>::infinity());
  }
  ImageLayer& samples = layer("samples", {"Y"});
  for (size_t i = 0; i < n; ++i) samples.data.push_back(static_cast<float>(pixels_[i].count));
  ImageLayer& variance = layer("variance", {"R", "G", "B"});
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) push3(variance, pixel_variance(x, y));
  for (size_t l = 0; l < layer_names_.size(); ++l) {
    ImageLayer& extra = layer(layer_names_[l].c_str(), {"R", "G", "B"});
    for (int y = 0; y < height_; ++y)
      for (int x = 0; x < width_; ++x) push3(extra, layer_pixel(x, y, l));
  }
  if (has_traversal()) {
    ImageLayer& traversal = layer("traversal", {"nodes", "primitives"});
    for (int y = 0; y < height_; ++y)
      for (int x = 0; x < width_; ++x) {
        traversal.data.push_back(static_cast<float>(traversal_nodes(x, y)));
        traversal.data.push_back(static_cast<float>(traversal_primitives(x, y)));
      }
  }
  return layers;
}

namespace {
template <typename T>
void write_raw(std::ostream& out, const T* data, size_t count) {
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(count * sizeof(T)));
}
template <typename T>
void read_raw(std::istream& in, T* data, size_t count) {
  const auto bytes = static_cast<std::streamsize>(count * sizeof(T));
  if (!in.read(reinterpret_cast<char*>(data), bytes) || in.gcount() != bytes)
    throw std::runtime_error("film data is truncated");
}
}  // namespace

void Film::save(std::ostream& out) const {
  const int32_t header[4] = {width_, height_, has_aovs() ? 1 : 0,
                             static_cast<int32_t>(layer_names_.size())};
  write_raw(out, header, 4);
  write_raw(out, pixels_.begin(), pixels_.size());
  if (has_aovs()) write_raw(out, aovs_.begin(), aovs_.size());
  if (!layer_names_.empty()) write_raw(out, layers_.begin(), layers_.size());
}

void Film::load(std::istream& in) {
  int32_t header[4];
  read_raw(in, header, 4);
  if (header[0] != width_ || header[1] != height_)
    throw std::runtime_error("film is " + std::to_string(header[0]) + "x" +
                             std::to_string(header[1]) + ", expected " + std::to_string(width_) +
                             "x" + std::to_string(height_));
  read_raw(in, pixels_.begin(), pixels_.size());
  if (header[2]) {
    enable_aovs();
    read_raw(in, aovs_.begin(), aovs_.size());
  }
  if (header[3] != static_cast<int32_t>(layer_names_.size()))
    throw std::runtime_error("film has " + std::to_string(header[3]) + " extra layers, expected " +
                             std::to_string(layer_names_.size()));
  if (header[3] > 0) read_raw(in, layers_.begin(), layers_.size());
}

}  // namespace candela
