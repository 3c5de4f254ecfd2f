// Internal to the image module: one encoder/decoder pair per file format, working on bytes in
// memory. image_io.cpp picks the format by extension, does the file I/O (atomic writes) and
// puts the path in front of the reason when one of these throws.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "candela/image/image.h"

namespace candela::image_format {

// Each decoder throws std::exception (std::runtime_error, or Iex::BaseExc from OpenEXR) whose
// what() is the reason without the path.

// OpenEXR, 32-bit float R, G, B (and each layer's "<name>.<channel>"), ZIP compression
// (image_exr.cpp).
std::string encode_exr(const Image& image, const std::vector<ImageLayer>& layers = {});
// Any R, G, B or Y channels, half, float or uint; `name` only appears in OpenEXR's messages.
// With `layer`, the channels "<layer>.R", "<layer>.G", "<layer>.B" (or "<layer>.Y") instead.
Image decode_exr(std::string_view bytes, const std::string& name, const std::string& layer = "");
// Whether the EXR file has channel "<layer>.R" or "<layer>.Y".
bool exr_has_layer(std::string_view bytes, const std::string& name, const std::string& layer);

// Portable Float Map, little-endian, rows bottom to top (image_pfm.cpp).
std::string encode_pfm(const Image& image);
Image decode_pfm(std::string_view bytes);

// 8-bit RGB PNG of the codes as they are (image_stb.cpp); to_8bit (image_io.h) makes them.
std::string encode_png(const Image8& image);
// PNG or JPEG, 8 or 16 bits, decoded from sRGB to linear.
Image decode_sdr(std::string_view bytes);
// Radiance RGBE (.hdr), already linear.
Image decode_hdr(std::string_view bytes);

}  // namespace candela::image_format
