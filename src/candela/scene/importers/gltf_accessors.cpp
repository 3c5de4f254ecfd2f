// glTF accessors -> doubles (gltf_parts.h), with every offset checked against its buffer.
#include <fmt/format.h>

#include <algorithm>
#include <cstring>

#include "candela/core/error.h"
#include "candela/scene/importers/gltf_parts.h"

namespace candela::gltf {

namespace {

int component_size(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_INT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    case TINYGLTF_COMPONENT_TYPE_DOUBLE:
      return 8;
    default:
      return 0;
  }
}

// One component at `p` (glTF data are little-endian, section 3.6.2.2; so is every host candela
// builds on). Normalized integers: glTF 2.0 specification section 3.11 "Animations" table of
// the normalized-integer decoding, f = max(c / (2^(b-1) - 1), -1) signed, c / (2^b - 1) unsigned.
double component(const unsigned char* p, int type, bool normalized) {
  const auto load = [p](auto v) {
    std::memcpy(&v, p, sizeof v);
    return v;
  };
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const double c = load(int8_t{});
      return normalized ? std::max(c / 127.0, -1.0) : c;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
      const double c = load(uint8_t{});
      return normalized ? c / 255.0 : c;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      const double c = load(int16_t{});
      return normalized ? std::max(c / 32767.0, -1.0) : c;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      const double c = load(uint16_t{});
      return normalized ? c / 65535.0 : c;
    }
    case TINYGLTF_COMPONENT_TYPE_INT:
      return load(int32_t{});
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
      return load(uint32_t{});
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return load(float{});
    default:
      return load(double{});
  }
}

struct View {
  const unsigned char* data = nullptr;
  std::size_t size = 0;
  std::size_t stride = 0;  // 0: tightly packed
};

View buffer_view(const tinygltf::Model& model, int index, const std::string& where) {
  if (index < 0 || index >= static_cast<int>(model.bufferViews.size()))
    throw InputError(fmt::format("{}: bufferView {} does not exist (the file has {})", where, index,
                                 model.bufferViews.size()));
  const tinygltf::BufferView& v = model.bufferViews[index];
  if (v.buffer < 0 || v.buffer >= static_cast<int>(model.buffers.size()))
    throw InputError(
        fmt::format("{}: /bufferViews/{}: buffer {} does not exist", where, index, v.buffer));
  const std::vector<unsigned char>& data = model.buffers[v.buffer].data;
  if (v.byteOffset > data.size() || v.byteLength > data.size() - v.byteOffset)
    throw InputError(
        fmt::format("{}: /bufferViews/{}: bytes [{}, {}) lie outside buffer {} of {} bytes", where,
                    index, v.byteOffset, v.byteOffset + v.byteLength, v.buffer, data.size()));
  return {data.data() + v.byteOffset, v.byteLength, v.byteStride};
}

// `count` elements of `element_size` bytes, `stride` apart, starting at `offset` of `view`.
void check_inside(const View& view, std::size_t offset, std::size_t count, std::size_t stride,
                  std::size_t element_size, const std::string& where) {
  if (count == 0) return;
  const std::size_t end = offset + stride * (count - 1) + element_size;
  if (offset > view.size || end > view.size || end < offset)
    throw InputError(
        fmt::format("{}: {} elements of {} bytes from byte {} overrun its bufferView "
                    "of {} bytes",
                    where, count, element_size, offset, view.size));
}

}  // namespace

std::vector<double> read_accessor(const tinygltf::Model& model, int index, int components,
                                  const std::string& path, const std::string& what) {
  const std::string where = fmt::format("{}: {}", path, what);
  if (index < 0 || index >= static_cast<int>(model.accessors.size()))
    throw InputError(fmt::format("{}: accessor {} does not exist (the file has {})", where, index,
                                 model.accessors.size()));
  const tinygltf::Accessor& a = model.accessors[index];
  const std::string at = fmt::format("{} (/accessors/{})", where, index);
  const int size = component_size(a.componentType);
  const int found = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type));
  if (size == 0 || found != components)
    throw InputError(
        fmt::format("{}: expected {} components of a known type, found type {} "
                    "with componentType {}",
                    at, components, a.type, a.componentType));
  const std::size_t element = static_cast<std::size_t>(size) * components;
  std::vector<double> out(a.count * components, 0.0);  // no bufferView: zeros (section 3.6.2.3)
  const auto read_rows = [&](const View& view, std::size_t offset, std::size_t count,
                             int component_type, auto&& store) {
    const std::size_t stride = view.stride != 0 ? view.stride : element;
    check_inside(view, offset, count, stride, element, at);
    for (std::size_t i = 0; i < count; ++i)
      for (int c = 0; c < components; ++c)
        store(i, c,
              component(view.data + offset + i * stride + static_cast<std::size_t>(c) * size,
                        component_type, a.normalized));
  };
  if (a.bufferView >= 0)
    read_rows(buffer_view(model, a.bufferView, at), a.byteOffset, a.count, a.componentType,
              [&](std::size_t i, int c, double v) { out[i * components + c] = v; });
  if (a.sparse.isSparse) {
    // Section 3.6.2.3 "Sparse Accessors": indices (unsigned, strictly increasing) name the
    // elements that the values replace.
    const std::size_t n = static_cast<std::size_t>(std::max(a.sparse.count, 0));
    const View iv = buffer_view(model, a.sparse.indices.bufferView, at);
    const int isize = component_size(a.sparse.indices.componentType);
    if (isize == 0 || isize == 8 || a.sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT)
      throw InputError(fmt::format("{}: sparse indices of componentType {}", at,
                                   a.sparse.indices.componentType));
    const std::size_t ioffset = static_cast<std::size_t>(std::max(a.sparse.indices.byteOffset, 0));
    check_inside(iv, ioffset, n, static_cast<std::size_t>(isize), static_cast<std::size_t>(isize),
                 at);
    std::vector<std::size_t> targets(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double t =
          component(iv.data + ioffset + i * isize, a.sparse.indices.componentType, false);
      if (t < 0 || t >= static_cast<double>(a.count))
        throw InputError(fmt::format("{}: sparse index {} is outside [0, {})", at, t, a.count));
      targets[i] = static_cast<std::size_t>(t);
    }
    View vv = buffer_view(model, a.sparse.values.bufferView, at);
    vv.stride = 0;  // sparse values are tightly packed
    read_rows(vv, static_cast<std::size_t>(std::max(a.sparse.values.byteOffset, 0)), n,
              a.componentType,
              [&](std::size_t i, int c, double v) { out[targets[i] * components + c] = v; });
  }
  return out;
}

double extension_number(const tinygltf::ExtensionMap& extensions, const char* extension,
                        const char* member, double fallback) {
  const auto it = extensions.find(extension);
  if (it == extensions.end() || !it->second.IsObject() || !it->second.Has(member)) return fallback;
  const tinygltf::Value& v = it->second.Get(member);
  return v.IsNumber() ? v.GetNumberAsDouble() : fallback;
}

}  // namespace candela::gltf
