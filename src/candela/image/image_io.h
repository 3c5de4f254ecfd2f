// Image files: .exr (OpenEXR, 32-bit float, linear), .pfm (linear float RGB), .png (sRGB,
// clamped 8-bit, after exposure). Readers for .exr, .pfm, .png/.jpg and .hdr (linear for EXR,
// PFM, HDR; 8-bit images decoded from sRGB).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "candela/image/image.h"

namespace candela {

struct WriteOptions {
  double exposure = 0.0;  // stops: the image is multiplied by 2^exposure before PNG encoding
  // PNG: encode with the sRGB curve (linear radiance). False for display-referred values such as
  // the OpenGL model's colours, which OpenGL writes to its framebuffer as they are.
  bool srgb = true;
};

// Chooses the format from the extension; throws InputError for an unknown extension (naming
// the valid ones) or an unwritable file.
// `layers` (AOVs) go into EXR files beside R, G, B as "<layer>.<channel>"; the other formats
// hold the beauty image alone.
void write_image(const std::string& path, const Image& image, const WriteOptions& options = {},
                 const std::vector<ImageLayer>& layers = {});
// An 8-bit image as a PNG file (`path` must end in .png); throws InputError like write_image.
void write_image(const std::string& path, const Image8& image);
Image read_image(const std::string& path);
// Layer `layer` of an EXR file (channels "<layer>.R", ".G", ".B"), e.g. the "variance" layer
// candela writes; an empty optional if the file is not an EXR or has no such layer.
std::optional<Image> read_image_layer(const std::string& path, const std::string& layer);

// "texel (x, y) channel c is nan" for the first texel (row 0 at the top, channel 0 = R) that is
// NaN or infinite, else empty. Renders may hold such values, so the readers keep them; a texture
// must not (scene_json_textures.cpp refuses it).
std::string first_non_finite_texel(const Image& image);

// sRGB transfer function (IEC 61966-2-1) and its inverse.
double linear_to_srgb(double v);
double srgb_to_linear(double v);
// A linear value as an 8-bit PNG code: clamp to [0, 1], the sRGB curve if `srgb`, round to
// nearest; non-finite values give 0.
unsigned char encode_srgb8(double v, bool srgb);
// The 8-bit codes write_image puts in a PNG of `image`: each value times 2^exposure, then
// encode_srgb8 (the sRGB curve unless options.srgb is false).
Image8 to_8bit(const Image& image, const WriteOptions& options = {});

}  // namespace candela
