// The accumulation film: per pixel the sum of radiance samples, the sum of their squares (for
// the variance estimate) and their count (box filter), plus optional arbitrary output variables
// (AOVs: albedo, shading normal, depth of the first hit). Tiles write disjoint pixels, so the
// add_* calls need no locking. The whole state can be saved and loaded exactly (checkpoints).
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "candela/core/large_buffer.h"
#include "candela/core/spectrum.h"
#include "candela/image/image.h"

namespace candela {

// What the first hit of one camera sample saw, for the AOV layers.
struct AovSample {
  Color albedo{0.0};   // directional albedo of the BSDF towards the camera (emission excluded)
  Vec3 normal{0.0};    // unit shading normal on the camera's side (0 for a miss)
  double depth = 0.0;  // distance along the camera ray; only counted when `hit`
  bool hit = false;
};

class Film {
 public:
  // Refuses (InputError, core/memory_budget.h) a film larger than the memory available: `where`
  // names the setting that sized it in the message (e.g. "scene.json: /camera/resolution").
  // enable_aovs and enable_layers check their buffers likewise.
  Film(int width, int height, std::string where = "/camera/resolution");
  // The bytes a width x height film holds with `layers` extra layers and optionally the AOVs,
  // plus the float image resolve() makes of it (and one float RGB image per layer and AOV for
  // the EXR output): what the checks compare.
  static double bytes_needed(int width, int height, size_t layers, bool aovs);

  int width() const { return width_; }
  int height() const { return height_; }

  void add_sample(int x, int y, const Color& radiance) {
    Pixel& p = pixels_[index(x, y)];
    p.sum += radiance;
    p.sum_sq += radiance * radiance;
    p.count += 1;
  }
  // Sets pixel (x, y) to `value` as if it were the mean of `count` samples, with variance 0: for
  // progressive estimators whose image is not a mean of independent samples (`sppm`).
  void set_pixel(int x, int y, const Color& value, uint32_t count) {
    Pixel& p = pixels_[index(x, y)];
    p.sum = value * static_cast<double>(count);
    p.sum_sq = value * value * static_cast<double>(count);
    p.count = count;
  }
  // The same with `variance` (per channel) as the variance of that mean, so that
  // pixel_variance(x, y) returns it for count >= 2: for progressive estimators that estimate their
  // own variance (`sppm`, from the spread of its passes). Stored as the sum of squares that gives
  // it: sum x^2 = n mean^2 + variance n (n - 1).
  void set_pixel(int x, int y, const Color& value, uint32_t count, const Color& variance) {
    set_pixel(x, y, value, count);
    const double n = count;
    if (count >= 2) pixels_[index(x, y)].sum_sq += variance * (n * (n - 1.0));
  }
  // Turns on the AOV buffers (albedo, normal, depth); call before the first add_aov.
  void enable_aovs();
  bool has_aovs() const { return aovs_.size() != 0; }
  void add_aov(int x, int y, const AovSample& s) {
    Aov& a = aovs_[index(x, y)];
    a.albedo += s.albedo;
    a.normal += s.normal;
    if (s.hit) {
      a.depth += s.depth;
      a.hits += 1;
    }
  }

  // Traversal counts of candela's own acceleration structures (render.accel other than
  // "embree"; docs/ACCELERATION.md): per pixel, the nodes visited and the primitives tested by
  // all the rays of each camera sample. Written as the EXR layer "traversal" (channels nodes,
  // primitives: means per sample) and by --accel-heatmap.
  void enable_traversal();
  bool has_traversal() const { return traversal_.size() != 0; }
  void add_traversal(int x, int y, uint64_t nodes, uint64_t primitives) {
    Traversal& t = traversal_[index(x, y)];
    t.nodes += nodes;
    t.primitives += primitives;
    t.samples += 1;
  }
  // Means per sample of pixel (x, y) (0 for a pixel without counted samples).
  double traversal_nodes(int x, int y) const;
  double traversal_primitives(int x, int y) const;

  // Extra RGB layers with the same sample counts as the beauty image (light path expression
  // layers): add_layer_sample adds to layer i of pixel (x, y); call it before or after that
  // pixel's add_sample for the same sample.
  void enable_layers(std::vector<std::string> names);
  const std::vector<std::string>& layer_names() const { return layer_names_; }
  void add_layer_sample(int x, int y, size_t layer, const Color& c) {
    layers_[index(x, y) * layer_names_.size() + layer] += c;
  }
  Color layer_pixel(int x, int y, size_t layer) const;
  // Sets layer i of pixel (x, y) to `value` for the pixel's current count (after set_pixel).
  void set_layer_pixel(int x, int y, size_t layer, const Color& value) {
    layers_[index(x, y) * layer_names_.size() + layer] =
        value * static_cast<double>(pixels_[index(x, y)].count);
  }

  uint32_t sample_count(int x, int y) const { return pixels_[index(x, y)].count; }
  // Mean of the samples so far; black for a pixel with none (an interrupted render).
  Color pixel(int x, int y) const;
  // Estimated variance of that mean, per channel: s^2 / n with the unbiased sample variance s^2
  // (0 for fewer than 2 samples).
  Color pixel_variance(int x, int y) const;
  uint64_t total_samples() const;

  Image resolve() const;
  // The AOV layers for an EXR file: "albedo" (R,G,B), "normal" (X,Y,Z), "depth" (Z; +inf where
  // no sample hit), "samples" (Y: sample count), "variance" (R,G,B: pixel_variance), then each
  // enabled extra layer (R,G,B: its pixel means). Albedo and normal only if enable_aovs() was
  // called; "traversal" (nodes, primitives) only if enable_traversal() was.
  std::vector<ImageLayer> aov_layers() const;

  // Exact binary state (every sum bit for bit), for checkpoints (render/checkpoint.h).
  void save(std::ostream& out) const;
  // Replaces this film's state; throws std::runtime_error on a size mismatch or short data.
  void load(std::istream& in);

 private:
  size_t index(int x, int y) const { return static_cast<size_t>(y) * width_ + x; }
  struct Pixel {  // all-zero bytes = no samples (LargeBuffer)
    Color sum;
    Color sum_sq;
    uint32_t count;
  };
  struct Aov {
    Color albedo;
    Vec3 normal;
    double depth;
    uint32_t hits;
  };
  struct Traversal {
    uint64_t nodes;
    uint64_t primitives;
    uint64_t samples;
  };
  int width_;
  int height_;
  std::string where_;
  LargeBuffer<Pixel> pixels_;
  LargeBuffer<Aov> aovs_;
  LargeBuffer<Traversal> traversal_;
  std::vector<std::string> layer_names_;
  LargeBuffer<Color> layers_;  // pixel-major: layers_[pixel * layer count + layer]
};

}  // namespace candela
