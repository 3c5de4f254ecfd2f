#include "candela/radiosity/ply_export.h"

#include <fmt/format.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <vector>

#include "candela/core/error.h"

namespace candela {

namespace {

// IEC 61966-2-1 (sRGB) transfer function, then 8 bits.
uint8_t srgb8(double linear) {
  const double c = std::clamp(linear, 0.0, 1.0);
  const double s = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
  return static_cast<uint8_t>(std::lround(s * 255.0));
}

template <typename T>
void put(std::vector<char>& out, T value) {
  static_assert(std::endian::native == std::endian::little, "PLY writer assumes little endian");
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.insert(out.end(), bytes, bytes + sizeof(T));
}

}  // namespace

void write_patches_ply(const std::string& path, const PatchMesh& mesh,
                       std::span<const Color> leaf_radiosity) {
  size_t vertices = 0;
  for (int leaf : mesh.leaves()) vertices += static_cast<size_t>(mesh.element(leaf).corner_count());
  std::string header = fmt::format(
      "ply\nformat binary_little_endian 1.0\ncomment candela radiosity patches: colours are "
      "sRGB of B/pi, radiosity_* linear W/m^2\nelement vertex {}\nproperty float x\nproperty "
      "float y\nproperty float z\nproperty uchar red\nproperty uchar green\nproperty uchar "
      "blue\nproperty float radiosity_r\nproperty float radiosity_g\nproperty float "
      "radiosity_b\nelement face {}\nproperty list uchar int vertex_indices\nend_header\n",
      vertices, mesh.leaves().size());
  std::vector<char> body;
  body.reserve(vertices * 27 + mesh.leaves().size() * 17);
  for (size_t i = 0; i < mesh.leaves().size(); ++i) {
    const Element& e = mesh.element(mesh.leaves()[i]);
    const Color b = leaf_radiosity[i];
    const auto c = e.corners();
    for (int k = 0; k < e.corner_count(); ++k) {
      const Vec3& p = c[static_cast<size_t>(k)];
      put(body, static_cast<float>(p.x));
      put(body, static_cast<float>(p.y));
      put(body, static_cast<float>(p.z));
      put(body, srgb8(b.r / kPi));
      put(body, srgb8(b.g / kPi));
      put(body, srgb8(b.b / kPi));
      put(body, static_cast<float>(b.r));
      put(body, static_cast<float>(b.g));
      put(body, static_cast<float>(b.b));
    }
  }
  int next = 0;
  for (int leaf : mesh.leaves()) {
    const int k = mesh.element(leaf).corner_count();
    put(body, static_cast<uint8_t>(k));
    for (int j = 0; j < k; ++j) put(body, next++);
  }
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError(fmt::format("radiosity.export: cannot write '{}'", path));
  out.write(header.data(), static_cast<std::streamsize>(header.size()));
  out.write(body.data(), static_cast<std::streamsize>(body.size()));
  out.close();  // the last buffered bytes: a full disk may refuse them only here
  if (!out) throw InputError(fmt::format("radiosity.export: error writing '{}'", path));
}

}  // namespace candela
