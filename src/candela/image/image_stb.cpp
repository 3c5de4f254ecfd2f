// 8-bit images through stb: the PNG writer (sRGB, after exposure) and the PNG / JPEG / Radiance
// HDR readers. The implementations are compiled here, static, so that another library that
// bundles stb (tinygltf does) cannot clash with them at link time.
#include <algorithm>
#include <cctype>
#include <climits>
#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#define STBI_ONLY_JPEG
#define STBI_ONLY_HDR
#define STBI_FAILURE_USERMSG
#include <stb_image.h>

#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>

#include <fmt/format.h>

#include "candela/core/memory_budget.h"
#include "candela/image/image_formats.h"
#include "candela/image/image_io.h"

namespace candela::image_format {

namespace {

// stb takes sizes as int; refuse what it cannot hold rather than let them overflow.
void check_stb_size(int width, int height) {
  if (static_cast<int64_t>(3 * static_cast<int64_t>(width) + 1) * height > INT_MAX)
    throw std::runtime_error(
        fmt::format("{} x {} is too large for the 8-bit writer", width, height));
}

struct StbiFree {
  void operator()(void* p) const { stbi_image_free(p); }
};

int checked_length(std::string_view bytes) {
  if (bytes.size() > static_cast<size_t>(INT_MAX))
    throw std::runtime_error("file is larger than 2 GiB");
  return static_cast<int>(bytes.size());
}

const stbi_uc* stb_bytes(std::string_view bytes) {
  return reinterpret_cast<const stbi_uc*>(bytes.data());
}

// Copies a decoded 3-channel buffer into an Image, converting each code with `to_linear`.
template <typename T, typename F>
Image to_image(const T* pixels, int width, int height, F to_linear) {
  if (!pixels) throw std::runtime_error(stbi_failure_reason());
  Image image(width, height);
  for (size_t i = 0; i < image.rgb.size(); ++i) image.rgb[i] = to_linear(pixels[i]);
  return image;
}

// stb allocates what a header declares before decoding (up to 2^31 bytes from a few header
// bytes): the decoded image and candela's copy of it must fit in memory (core/memory_budget.h).
void require_decode_memory(std::string_view bytes, int length, double stb_bytes_per_pixel) {
  int width = 0, height = 0, channels = 0;
  if (!stbi_info_from_memory(stb_bytes(bytes), length, &width, &height, &channels)) return;
  require_memory(static_cast<double>(width) * height * (stb_bytes_per_pixel + 3 * sizeof(float)),
                 "the image", fmt::format("{} x {} pixels", width, height));
}

// A PNG is a signature and chunks of a 4-byte big-endian length, a 4-byte type, the data and a
// CRC (PNG specification, 2nd edition, section 5.3). stb grows its buffer for the IDAT data to
// what a chunk declares before reading it, so a 134-byte file whose chunk declares 1 996 488 723
// bytes cost 2 GB (a libFuzzer find, fuzz/regressions/image). Every chunk's data must lie within
// the file; the walk stops at IEND (stb ignores what follows it, and IEND's CRC).
void check_png_chunks(std::string_view bytes) {
  constexpr std::string_view kSignature("\x89PNG\r\n\x1a\n", 8);
  if (bytes.substr(0, kSignature.size()) != kSignature) return;
  size_t at = kSignature.size();
  while (at + 8 <= bytes.size()) {
    const auto byte = [&](size_t i) {
      return static_cast<uint32_t>(static_cast<uint8_t>(bytes[i]));
    };
    const uint32_t length = byte(at) << 24 | byte(at + 1) << 16 | byte(at + 2) << 8 | byte(at + 3);
    std::string type;
    for (size_t i = at + 4; i < at + 8; ++i)
      type += std::isalpha(static_cast<unsigned char>(bytes[i]))
                  ? std::string(1, bytes[i])
                  : fmt::format("\\x{:02x}", byte(i));
    const size_t remain = bytes.size() - at - 8;
    if (length > remain)
      throw std::runtime_error(
          fmt::format("corrupt PNG: chunk '{}' declares {} bytes, {} remain ({} bytes in the file)",
                      type, length, remain, bytes.size()));
    if (type == "IEND") return;
    at += 12 + static_cast<size_t>(length);
  }
}

}  // namespace

std::string encode_png(const Image8& image) {
  check_stb_size(image.width, image.height);
  std::string bytes;
  auto append = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                               static_cast<size_t>(size));
  };
  if (!stbi_write_png_to_func(append, &bytes, image.width, image.height, 3, image.rgb.data(),
                              3 * image.width))
    throw std::runtime_error("PNG encoding failed");
  return bytes;
}

Image decode_sdr(std::string_view bytes) {
  const int length = checked_length(bytes);
  int width = 0, height = 0, channels_in_file = 0;
  check_png_chunks(bytes);
  const bool sixteen = stbi_is_16_bit_from_memory(stb_bytes(bytes), length) != 0;
  require_decode_memory(bytes, length, sixteen ? 6.0 : 3.0);
  if (sixteen) {
    std::unique_ptr<stbi_us, StbiFree> pixels(
        stbi_load_16_from_memory(stb_bytes(bytes), length, &width, &height, &channels_in_file, 3));
    return to_image(pixels.get(), width, height, [](stbi_us code) {
      return static_cast<float>(srgb_to_linear(code / 65535.0));
    });
  }
  std::unique_ptr<stbi_uc, StbiFree> pixels(
      stbi_load_from_memory(stb_bytes(bytes), length, &width, &height, &channels_in_file, 3));
  float table[256];
  for (int code = 0; code < 256; ++code)
    table[code] = static_cast<float>(srgb_to_linear(code / 255.0));
  return to_image(pixels.get(), width, height, [&table](stbi_uc code) { return table[code]; });
}

Image decode_hdr(std::string_view bytes) {
  const int length = checked_length(bytes);
  // stbi_loadf would also accept an 8-bit file and undo an assumed gamma of 2.2; refuse that.
  if (!stbi_is_hdr_from_memory(stb_bytes(bytes), length))
    throw std::runtime_error("not a Radiance HDR (RGBE) file");
  require_decode_memory(bytes, length, 3 * sizeof(float));
  // stb's RGBE reader takes bytes past the end as 0 and says nothing, so a truncated file would
  // decode to black rows. Decode from a copy with 4 padding bytes (one flat RGBE pixel): if the
  // decoder read into them, the pixel data ran past the end of the file.
  constexpr int kPad = 4;
  std::string padded(bytes);
  padded.append(kPad, '\0');
  stbi__context context;
  stbi__start_mem(&context, stb_bytes(padded), length + kPad);
  int width = 0, height = 0, channels_in_file = 0;
  std::unique_ptr<float, StbiFree> pixels(
      stbi__loadf_main(&context, &width, &height, &channels_in_file, 3));
  const std::ptrdiff_t consumed = context.img_buffer - context.img_buffer_original;
  if (pixels && consumed > length)
    throw std::runtime_error(fmt::format(
        "Radiance HDR pixel data truncated: the {} x {} image needs more than the file's {} bytes",
        width, height, length));
  return to_image(pixels.get(), width, height, [](float v) { return v; });
}

}  // namespace candela::image_format
