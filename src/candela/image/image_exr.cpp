// OpenEXR through the general FrameBuffer API: Imf::RgbaOutputFile would store half floats,
// and a render's radiance is written losslessly as 32-bit float instead.
#include <Iex.h>
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIO.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStdIO.h>

#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "candela/core/memory_budget.h"
#include "candela/image/image_formats.h"

namespace candela::image_format {

namespace {

constexpr size_t kPixelStride = 3 * sizeof(float);

// Serves an EXR file that image_io.cpp has already read into memory.
class MemoryIStream : public Imf::IStream {
 public:
  MemoryIStream(std::string_view bytes, const std::string& name)
      : Imf::IStream(name.c_str()), bytes_(bytes) {}

  bool read(char c[], int n) override {
    if (n < 0 || pos_ > bytes_.size() || static_cast<size_t>(n) > bytes_.size() - pos_)
      throw Iex::InputExc("unexpected end of file");
    std::memcpy(c, bytes_.data() + pos_, static_cast<size_t>(n));
    pos_ += static_cast<size_t>(n);
    return pos_ < bytes_.size();
  }
  uint64_t tellg() override { return pos_; }
  void seekg(uint64_t pos) override { pos_ = pos; }

 private:
  std::string_view bytes_;
  uint64_t pos_ = 0;
};

// The headers of an EXR file, checked before OpenEXR reads them ("The OpenEXR File Layout",
// openexr.com: the magic number, a 4-byte version field whose bit 12 marks a multi-part file,
// then per part a header of attributes "name\0type\0" + int32 size + value, ended by a null
// byte; a multi-part file ends its headers with an empty one). OpenEXR 3.1 allocates what each
// attribute's size field declares before reading it: a 231-byte file declaring 1.5 GB (found by
// fuzz/fuzz_image) took a second and 1.5 GB. Sizes beyond the end of the file are refused.
void check_exr_headers(std::string_view bytes) {
  const auto truncated = [&](const std::string& what) {
    return std::runtime_error(
        fmt::format("corrupt EXR header: {} ({} bytes in the file)", what, bytes.size()));
  };
  if (bytes.size() < 8) throw truncated("no version field");
  uint32_t version = 0;
  std::memcpy(&version, bytes.data() + 4, 4);  // little-endian, as the file layout
  const bool multipart = (version & 0x1000u) != 0;
  size_t pos = 8;
  const auto name_at = [&](const char* what) {
    const size_t end = bytes.find('\0', pos);
    if (end == std::string_view::npos || end - pos > 255)
      throw truncated(fmt::format("an attribute {} without its null byte at byte {}", what, pos));
    std::string name(bytes.substr(pos, end - pos));
    pos = end + 1;
    return name;
  };
  for (int part = 0;; ++part) {
    if (pos >= bytes.size()) throw truncated(fmt::format("header {} ends early", part));
    if (multipart && part > 0 && bytes[pos] == '\0') return;  // the empty header: the end
    while (true) {
      if (pos >= bytes.size()) throw truncated(fmt::format("header {} ends early", part));
      if (bytes[pos] == '\0') {
        ++pos;
        break;
      }
      const std::string name = name_at("name");
      name_at("type");
      if (bytes.size() - pos < 4) throw truncated(fmt::format("attribute '{}' has no size", name));
      int32_t size = 0;
      std::memcpy(&size, bytes.data() + pos, 4);
      pos += 4;
      if (size < 0 || static_cast<size_t>(size) > bytes.size() - pos)
        throw truncated(fmt::format("attribute '{}' declares {} bytes, {} remain", name, size,
                                    bytes.size() - pos));
      pos += static_cast<size_t>(size);
    }
    if (!multipart) return;
  }
}

}  // namespace

std::string encode_exr(const Image& image, const std::vector<ImageLayer>& layers) {
  Imf::Header header(image.width, image.height);
  header.compression() = Imf::ZIP_COMPRESSION;
  // OpenEXR only reads through the slices' pointers when writing.
  char* base = reinterpret_cast<char*>(const_cast<float*>(image.rgb.data()));
  const size_t row_stride = kPixelStride * image.width;
  Imf::FrameBuffer frame_buffer;
  const char* const names[] = {"R", "G", "B"};
  for (int c = 0; c < 3; ++c) {
    header.channels().insert(names[c], Imf::Channel(Imf::FLOAT));
    frame_buffer.insert(names[c],
                        Imf::Slice(Imf::FLOAT, base + c * sizeof(float), kPixelStride, row_stride));
  }
  const size_t pixels = static_cast<size_t>(image.width) * image.height;
  for (const ImageLayer& layer : layers) {
    const size_t nc = layer.channels.size();
    if (layer.data.size() != nc * pixels)
      throw std::runtime_error(fmt::format("layer '{}' has {} values, expected {}", layer.name,
                                           layer.data.size(), nc * pixels));
    char* layer_base = reinterpret_cast<char*>(const_cast<float*>(layer.data.data()));
    for (size_t c = 0; c < nc; ++c) {
      const std::string name = layer.name + "." + layer.channels[c];
      header.channels().insert(name, Imf::Channel(Imf::FLOAT));
      frame_buffer.insert(name, Imf::Slice(Imf::FLOAT, layer_base + c * sizeof(float),
                                           nc * sizeof(float), nc * sizeof(float) * image.width));
    }
  }
  Imf::StdOSStream stream;
  {
    // The destructor writes the line offset table, so it must run before stream.str().
    Imf::OutputFile file(stream, header);
    file.setFrameBuffer(frame_buffer);
    file.writePixels(image.height);
  }
  return stream.str();
}

bool exr_has_layer(std::string_view bytes, const std::string& name, const std::string& layer) {
  check_exr_headers(bytes);
  MemoryIStream stream(bytes, name);
  Imf::InputFile file(stream);
  const Imf::ChannelList& channels = file.header().channels();
  return channels.findChannel(layer + ".R") || channels.findChannel(layer + ".Y");
}

Image decode_exr(std::string_view bytes, const std::string& name, const std::string& layer) {
  check_exr_headers(bytes);
  MemoryIStream stream(bytes, name);
  Imf::InputFile file(stream);
  const Imath::Box2i window = file.header().dataWindow();
  const int64_t width = int64_t{window.max.x} - window.min.x + 1;
  const int64_t height = int64_t{window.max.y} - window.min.y + 1;
  if (width <= 0 || height <= 0 || width > (1 << 30) / height)
    throw std::runtime_error(fmt::format("unsupported EXR data window {} x {}", width, height));

  const Imf::ChannelList& channels = file.header().channels();
  std::string found;
  for (auto it = channels.begin(); it != channels.end(); ++it)
    found += fmt::format("{}{}", found.empty() ? "" : ", ", it.name());
  // Colour from R, G, B; failing all three, grey from Y (a luminance-only file).
  const std::string prefix = layer.empty() ? "" : layer + ".";
  const auto has = [&](const char* c) { return channels.findChannel(prefix + c) != nullptr; };
  const bool grey = !has("R") && !has("G") && !has("B") && has("Y");
  std::vector<std::string> names;
  for (const char* c :
       grey ? std::vector<const char*>{"Y"} : std::vector<const char*>{"R", "G", "B"})
    names.push_back(prefix + c);
  std::string missing;
  for (const std::string& n : names)
    if (!channels.findChannel(n)) missing += fmt::format("{}{}", missing.empty() ? "" : ", ", n);
  if (!missing.empty())
    throw std::runtime_error(
        fmt::format("EXR file lacks channel(s) {} (needs {}R, {}G, {}B or {}Y; found: {})", missing,
                    prefix, prefix, prefix, prefix, found.empty() ? "none" : found));
  for (const std::string& n : names) {
    const Imf::Channel* channel = channels.findChannel(n);
    if (channel->xSampling != 1 || channel->ySampling != 1)
      throw std::runtime_error(
          fmt::format("EXR channel {} is subsampled, which is unsupported", n));
  }

  // Compressed pixel data can hold far more pixels than bytes: the image itself (3 floats a
  // pixel) must fit in memory (core/memory_budget.h).
  require_memory(static_cast<double>(width) * static_cast<double>(height) * kPixelStride, name,
                 fmt::format("the EXR data window of {} x {} pixels", width, height));
  Image image(static_cast<int>(width), static_cast<int>(height));
  char* base = reinterpret_cast<char*>(image.rgb.data());
  const size_t row_stride = kPixelStride * static_cast<size_t>(width);
  Imf::FrameBuffer frame_buffer;
  for (size_t c = 0; c < names.size(); ++c)
    frame_buffer.insert(names[c], Imf::Slice::Make(Imf::FLOAT, base + c * sizeof(float), window,
                                                   kPixelStride, row_stride));
  file.setFrameBuffer(frame_buffer);
  file.readPixels(window.min.y, window.max.y);
  if (grey)
    for (size_t i = 0; i < image.rgb.size(); i += 3)
      image.rgb[i + 1] = image.rgb[i + 2] = image.rgb[i];
  return image;
}

}  // namespace candela::image_format
