// Picks the image format from the file extension and does the file I/O; the encoders and
// decoders themselves live in image_exr.cpp, image_pfm.cpp and image_stb.cpp.
#include "candela/image/image_io.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <exception>
#include <filesystem>
#include <string_view>
#include <system_error>

#include <fmt/format.h>

#include "candela/core/error.h"
#include "candela/image/image_format.h"
#include "candela/image/image_formats.h"

namespace candela {

// Linear value -> 8-bit sRGB code: clamp to [0, 1], encode, round to nearest. A non-finite
// value (a NaN from a failed sample) becomes 0 rather than an arbitrary code.
unsigned char encode_srgb8(double v, bool srgb) {
  if (!std::isfinite(v)) return 0;
  const double c = std::clamp(v, 0.0, 1.0);
  const double s = srgb ? linear_to_srgb(c) : c;
  return static_cast<unsigned char>(std::floor(s * 255.0 + 0.5));
}

Image8 to_8bit(const Image& image, const WriteOptions& options) {
  const double scale = std::exp2(options.exposure);
  Image8 codes(image.width, image.height);
  for (size_t i = 0; i < codes.rgb.size(); ++i)
    codes.rgb[i] = encode_srgb8(static_cast<double>(image.rgb[i]) * scale, options.srgb);
  return codes;
}

// IEC 61966-2-1:1999 §5.2 (encoding) and §5.3 (decoding). The standard's constants make the two
// branches meet only to about 3e-8 (encoding) and 3e-9 (decoding); they are kept as published.
double linear_to_srgb(double v) {
  return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}

double srgb_to_linear(double v) {
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

namespace {

// What read_image accepts. The writable formats are image_format.h's, shared with the check
// that runs before a render.
enum class ReadFormat { kExr, kPfm, kSdr, kHdr };

struct ReadableExtension {
  std::string_view extension;
  ReadFormat format;
};
constexpr ReadableExtension kReadable[] = {{".exr", ReadFormat::kExr},  {".pfm", ReadFormat::kPfm},
                                           {".png", ReadFormat::kSdr},  {".jpg", ReadFormat::kSdr},
                                           {".jpeg", ReadFormat::kSdr}, {".hdr", ReadFormat::kHdr}};

std::string errno_text(int err) {
  return std::generic_category().message(err);
}

ReadFormat read_format_of(const std::string& path) {
  const std::string extension = std::filesystem::path(path).extension().string();
  std::string lower = extension;
  for (char& c : lower)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  std::string valid;
  for (const ReadableExtension& r : kReadable) {
    if (lower == r.extension) return r.format;
    valid += valid.empty() ? "" : ", ";
    valid += r.extension;
  }
  if (extension.empty())
    throw InputError(fmt::format("cannot read '{}': no file extension; valid: {}", path, valid));
  throw InputError(fmt::format("cannot read '{}': unknown image format '{}'; valid: {}", path,
                               extension, valid));
}

// Writes to a new file beside `path` and renames it over `path`, so that a reader (or a crash
// half-way) never sees a truncated image: rename(2) replaces the name atomically (POSIX).
void write_file_atomically(const std::string& path, std::string_view bytes) {
  static std::atomic<unsigned> counter{0};
  const std::string temp_path = fmt::format("{}.tmp{}-{}", path, ::getpid(), counter++);
  auto fail = [&](int err, bool created) {
    if (created) ::unlink(temp_path.c_str());
    throw InputError(fmt::format("cannot write '{}': {}", path, errno_text(err)));
  };
  const int fd = ::open(temp_path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) fail(errno, false);
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      fail(err, true);
    }
    done += static_cast<size_t>(n);
  }
  if (::close(fd) != 0) fail(errno, true);
  if (::rename(temp_path.c_str(), path.c_str()) != 0) fail(errno, true);
}

std::string read_file(const std::string& path) {
  auto fail = [&](int err) {
    throw InputError(fmt::format("cannot read '{}': {}", path, errno_text(err)));
  };
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail(errno);
  std::string bytes;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      fail(err);
    }
    if (n == 0) break;
    bytes.append(buffer, static_cast<size_t>(n));
  }
  ::close(fd);
  return bytes;
}

}  // namespace

void write_image(const std::string& path, const Image& image, const WriteOptions& options,
                 const std::vector<ImageLayer>& layers) {
  CANDELA_CHECK(image.width > 0 && image.height > 0 &&
                image.rgb.size() == static_cast<size_t>(3) * image.width * image.height);
  const ImageFormat format = image_format_for_writing(path);
  std::string bytes;
  try {
    switch (format) {
      case ImageFormat::kExr:
        bytes = image_format::encode_exr(image, layers);
        break;
      case ImageFormat::kPfm:
        bytes = image_format::encode_pfm(image);
        break;
      case ImageFormat::kPng:
        bytes = image_format::encode_png(to_8bit(image, options));
        break;
    }
  } catch (const std::exception& e) {
    throw InputError(fmt::format("cannot write '{}': {}", path, e.what()));
  }
  write_file_atomically(path, bytes);
}

void write_image(const std::string& path, const Image8& image) {
  CANDELA_CHECK(image.width > 0 && image.height > 0 &&
                image.rgb.size() == static_cast<size_t>(3) * image.width * image.height);
  if (image_format_for_writing(path) != ImageFormat::kPng)
    throw InputError(fmt::format("cannot write '{}': an 8-bit image is written as .png", path));
  std::string bytes;
  try {
    bytes = image_format::encode_png(image);
  } catch (const std::exception& e) {
    throw InputError(fmt::format("cannot write '{}': {}", path, e.what()));
  }
  write_file_atomically(path, bytes);
}

Image read_image(const std::string& path) {
  const ReadFormat format = read_format_of(path);
  const std::string bytes = read_file(path);
  try {
    switch (format) {
      case ReadFormat::kExr:
        return image_format::decode_exr(bytes, path);
      case ReadFormat::kPfm:
        return image_format::decode_pfm(bytes);
      case ReadFormat::kHdr:
        return image_format::decode_hdr(bytes);
      case ReadFormat::kSdr:
        break;
    }
    return image_format::decode_sdr(bytes);
  } catch (const std::exception& e) {
    throw InputError(fmt::format("cannot read '{}': {}", path, e.what()));
  }
}

std::optional<Image> read_image_layer(const std::string& path, const std::string& layer) {
  if (read_format_of(path) != ReadFormat::kExr) return std::nullopt;
  const std::string bytes = read_file(path);
  try {
    if (!image_format::exr_has_layer(bytes, path, layer)) return std::nullopt;
    return image_format::decode_exr(bytes, path, layer);
  } catch (const std::exception& e) {
    throw InputError(fmt::format("cannot read '{}': {}", path, e.what()));
  }
}

std::string first_non_finite_texel(const Image& image) {
  for (std::size_t i = 0; i < image.rgb.size(); ++i) {
    if (std::isfinite(image.rgb[i])) continue;
    const std::size_t pixel = i / 3, width = static_cast<std::size_t>(image.width);
    return fmt::format("texel ({}, {}) channel {} is {}", pixel % width, pixel / width, i % 3,
                       image.rgb[i]);
  }
  return {};
}

}  // namespace candela
