// glTF materials -> candela materials (gltf_parts.h). The mapping (docs/IMPORT.md):
//   pbrMetallicRoughness (glTF 2.0 specification, section 3.9.2 and Appendix B) -> `rough`:
//     base = baseColorFactor.rgb (x baseColorTexture, baked into the image), roughness =
//     roughnessFactor, metallic = metallicFactor; candela's `rough` is that BRDF (scene.h);
//   emission = emissiveFactor x KHR_materials_emissive_strength.emissiveStrength (radiance);
//   KHR_materials_transmission (transmissionFactor > 0) -> `dielectric` with
//     KHR_materials_ior.ior (default 1.5, as the extension says) tinted by the base colour;
//   doubleSided -> two_sided (which in candela only makes emission leave both sides).
// What has no candela counterpart (alpha, normal/occlusion/metallic-roughness/emissive textures,
// texture transforms, other extensions) is left out with a note naming it.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <filesystem>

#include "candela/core/error.h"
#include "candela/image/image_io.h"
#include "candela/scene/importers/gltf_parts.h"

namespace candela::gltf {

namespace {

// Extensions read here; any other on a material is noted as ignored.
const std::array<const char*, 3> kMaterialExtensions = {
    "KHR_materials_emissive_strength", "KHR_materials_transmission", "KHR_materials_ior"};

// glTF base colour textures are sRGB-encoded (specification section 3.9.2), 8 or 16 bits per
// channel as stb decodes them; 1 (grey), 2 (grey, alpha), 3 or 4 (RGB, RGBA) channels. Alpha is
// dropped. `factor` is the base colour factor, multiplied in after decoding (the specification
// multiplies the linear texel by the factor).
Image linear_image(const tinygltf::Image& in, const Color& factor, const std::string& where) {
  const int channels = in.component;
  const int bytes = in.bits == 16 ? 2 : 1;
  const std::size_t texels = static_cast<std::size_t>(std::max(in.width, 0)) *
                             static_cast<std::size_t>(std::max(in.height, 0));
  if (texels == 0 || channels < 1 || channels > 4 || (in.bits != 8 && in.bits != 16) ||
      in.image.size() < texels * channels * bytes)
    throw InputError(
        fmt::format("{}: image of {} x {} texels, {} channels of {} bits, holds {} "
                    "bytes",
                    where, in.width, in.height, channels, in.bits, in.image.size()));
  std::vector<float> lut(bytes == 1 ? 256 : 65536);
  for (std::size_t c = 0; c < lut.size(); ++c)
    lut[c] = static_cast<float>(srgb_to_linear(static_cast<double>(c) / (lut.size() - 1)));
  Image image(in.width, in.height);
  for (std::size_t t = 0; t < texels; ++t) {
    for (int c = 0; c < 3; ++c) {
      const int source = channels >= 3 ? c : 0;
      const std::size_t at = (t * channels + source) * bytes;
      const unsigned code =
          bytes == 1 ? in.image[at] : static_cast<unsigned>(in.image[at] | (in.image[at + 1] << 8));
      image.rgb[3 * t + c] = static_cast<float>(lut[code] * factor[c]);
    }
  }
  return image;
}

// The candela texture for base colour texture `info` scaled by `factor`; -1 when the texture
// cannot be used (noted).
int base_colour_texture(const tinygltf::Model& model, const tinygltf::TextureInfo& info,
                        const Color& factor, const std::string& path, const std::string& where,
                        GltfScene& out) {
  if (info.index < 0 || info.index >= static_cast<int>(model.textures.size()))
    throw InputError(fmt::format("{}: {}: texture {} does not exist", path, where, info.index));
  const int source = model.textures[info.index].source;
  if (source < 0 || source >= static_cast<int>(model.images.size())) {
    out.notes.push_back(
        fmt::format("{}: {}: texture {} has no image (an extension's format?); "
                    "the base colour factor is used alone",
                    path, where, info.index));
    return -1;
  }
  if (info.texCoord != 0)
    out.notes.push_back(
        fmt::format("{}: {}: the texture uses TEXCOORD_{}; candela reads "
                    "TEXCOORD_0 only",
                    path, where, info.texCoord));
  if (info.extensions.count("KHR_texture_transform"))
    out.notes.push_back(fmt::format("{}: {}: KHR_texture_transform is ignored", path, where));
  // One image per (image, factor): the key stands for the file in Texture::file.
  const std::string key = factor == Color(1.0) ? fmt::format("{}#images/{}", path, source)
                                               : fmt::format("{}#images/{}*[{},{},{}]", path,
                                                             source, factor.r, factor.g, factor.b);
  for (const Texture& t : out.textures)
    if (t.file == key) {
      out.textures.push_back(t);
      return static_cast<int>(out.textures.size()) - 1;
    }
  out.images.push_back(
      linear_image(model.images[source], factor, fmt::format("{}: /images/{}", path, source)));
  Texture t;
  t.type = Texture::Type::kImage;
  t.image = static_cast<int>(out.images.size()) - 1;
  t.file = key;
  out.textures.push_back(t);
  return static_cast<int>(out.textures.size()) - 1;
}

std::string material_name(const tinygltf::Model& model, int index, const std::string& path) {
  const std::string stem = std::filesystem::path(path).stem().string();
  if (index < 0) return stem + "/default";
  const std::string& name = model.materials[index].name;
  if (name.empty()) return fmt::format("{}/material{}", stem, index);
  // Two glTF materials may share a name; the later ones get their index appended.
  for (int i = 0; i < index; ++i)
    if (model.materials[i].name == name) return fmt::format("{}/{}.{}", stem, name, index);
  return stem + "/" + name;
}

}  // namespace

int convert_material(const tinygltf::Model& model, int index, const std::string& path,
                     std::vector<int>& cache, GltfScene& out) {
  if (index < -1 || index >= static_cast<int>(model.materials.size()))
    throw InputError(fmt::format("{}: material {} does not exist (the file has {})", path, index,
                                 model.materials.size()));
  if (cache.size() < model.materials.size() + 1) cache.resize(model.materials.size() + 1, -1);
  if (cache[index + 1] >= 0) return cache[index + 1];

  // The default material (specification section 3.9.6): base colour 1, metallic 1, roughness 1.
  const tinygltf::Material fallback;
  const tinygltf::Material& m = index >= 0 ? model.materials[index] : fallback;
  const std::string where = index >= 0 ? fmt::format("/materials/{}", index) : "default material";
  const tinygltf::PbrMetallicRoughness& pbr = m.pbrMetallicRoughness;
  Color base(1.0);
  for (int c = 0; c < 3 && c < static_cast<int>(pbr.baseColorFactor.size()); ++c)
    base[c] = std::max(pbr.baseColorFactor[c], 0.0);
  const auto note = [&](const std::string& what) {
    out.notes.push_back(fmt::format("{}: {}: {}", path, where, what));
  };

  Material material;
  material.name = material_name(model, index, path);
  ColorParam base_param(base);
  if (pbr.baseColorTexture.index >= 0) {
    const int t = base_colour_texture(model, pbr.baseColorTexture, base, path, where, out);
    if (t >= 0) {
      base_param = ColorParam();
      base_param.texture = t;
    }
  }
  const double roughness = std::clamp(pbr.roughnessFactor, 0.0, 1.0);
  const double metallic = std::clamp(pbr.metallicFactor, 0.0, 1.0);
  const double transmission =
      extension_number(m.extensions, "KHR_materials_transmission", "transmissionFactor", 0.0);
  if (transmission > 0.0) {
    DielectricMaterial d;
    d.ior = extension_number(m.extensions, "KHR_materials_ior", "ior", 1.5);
    if (!(d.ior > 0.0)) d.ior = 1.5;
    d.tint = base_param;
    material.model = d;
    note(
        fmt::format("KHR_materials_transmission {} mapped to a smooth dielectric of ior {} "
                    "tinted by the base colour (roughness {}, metallic {} and any transmission "
                    "below 1 are not represented)",
                    transmission, d.ior, roughness, metallic));
  } else {
    RoughMaterial r;
    r.base = base_param;
    r.roughness = roughness;
    r.metallic = metallic;
    material.model = r;
  }
  const double strength =
      extension_number(m.extensions, "KHR_materials_emissive_strength", "emissiveStrength", 1.0);
  for (int c = 0; c < 3 && c < static_cast<int>(m.emissiveFactor.size()); ++c)
    material.emission[c] = std::max(m.emissiveFactor[c], 0.0) * strength;
  material.two_sided = m.doubleSided;

  if (m.alphaMode != "OPAQUE")
    note(fmt::format("alphaMode {} is ignored: the surface is opaque", m.alphaMode));
  if (pbr.metallicRoughnessTexture.index >= 0)
    note("metallicRoughnessTexture is ignored: the factors are used");
  if (m.normalTexture.index >= 0) note("normalTexture is ignored");
  if (m.occlusionTexture.index >= 0) note("occlusionTexture is ignored");
  if (m.emissiveTexture.index >= 0)
    note("emissiveTexture is ignored: the emission is the factor alone");
  for (const auto& [name, value] : m.extensions)
    if (std::find(kMaterialExtensions.begin(), kMaterialExtensions.end(), name) ==
        kMaterialExtensions.end())
      note(fmt::format("extension {} is ignored", name));

  out.materials.push_back(std::move(material));
  cache[index + 1] = static_cast<int>(out.materials.size()) - 1;
  return cache[index + 1];
}

}  // namespace candela::gltf
