// Material colours that may be textures (docs/SCENE_FORMAT.md, "Textures"): g or [r, g, b], or
// {"type": "checker", "even", "odd", "scale", "offset"} or {"type": "image", "file", "scale",
// "offset"}. Image files are read once per scene, however many textures name them.
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "candela/core/error.h"
#include "candela/image/image_io.h"
#include "candela/scene/scene_json_parts.h"

namespace candela::scene_json {

namespace {

const std::vector<std::string> kTextureTypes = {"checker", "image"};

// A number S > 0 (Su = Sv = S) or [Su, Sv], each > 0.
Vec2 read_scale(const Node& node) {
  if (node.json().is_number()) return Vec2(node.number(greater_than(0.0)));
  if (!node.json().is_array())
    node.fail_expected("a number > 0 or an array of 2 numbers > 0 [Su, Sv]");
  return node.vec2(greater_than(0.0));
}

// The index in scene.texture_images of the image at `path` (`name` as written in the file),
// reading it on first use.
int load_image(const Node& file, const std::string& path, const std::string& name, Scene& scene) {
  for (const Texture& t : scene.textures)
    if (t.type == Texture::Type::kImage && t.file == path) return t.image;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    file.fail(fmt::format("texture image '{}' not found (resolved to {})", name, path));
  Image image;
  try {
    image = read_image(path);
  } catch (const InputError& e) {
    file.fail(e.what());
  }
  if (image.width <= 0 || image.height <= 0)
    file.fail(fmt::format("texture image '{}' has no pixels", path));
  // A NaN or infinite texel would put NaN in every pixel that sees it.
  if (const std::string bad = first_non_finite_texel(image); !bad.empty())
    file.fail(fmt::format("texture image '{}': {} (a texture must hold finite values)", path, bad));
  scene.texture_images.push_back(std::move(image));
  return static_cast<int>(scene.texture_images.size()) - 1;
}

Texture read_texture(const Node& node, Scene& scene) {
  if (!node.has("type"))
    node.fail(fmt::format("missing required key 'type' of a texture; valid types: {}",
                          join(kTextureTypes)));
  const std::string type = node.child("type").choice(kTextureTypes, "texture type");
  Texture t;
  if (type == "checker") {
    node.check_keys({"type", "even", "odd", "scale", "offset"});
    t.type = Texture::Type::kChecker;
    t.even = node.required("even").colour();
    t.odd = node.required("odd").colour();
  } else {
    node.check_keys({"type", "file", "scale", "offset"});
    t.type = Texture::Type::kImage;
    const Node file = node.required("file");
    const std::string name = file.nonempty_string();
    t.file = resolve_path(node.context(), name);
    t.image = load_image(file, t.file, name, scene);
  }
  if (const auto scale = node.optional("scale")) t.scale = read_scale(*scale);
  if (const auto offset = node.optional("offset")) t.offset = offset->vec2();
  return t;
}

void warn_above_one(const Node& node, const char* key, const Color& c) {
  if (max_component(c) > 1.0)
    node.warn(fmt::format("{} {} is above 1: the surface reflects more light than it receives", key,
                          found_text(node.json())));
}

}  // namespace

ColorParam colour_param_or(const Node& material, const char* key, const ColorParam& fallback,
                           Scene& scene) {
  const std::optional<Node> node = material.optional(key);
  if (!node) return fallback;
  if (node->json().is_string())
    node->fail_expected(
        "a number >= 0 (grey), an array of 3 numbers >= 0 [r, g, b] or a texture such as "
        "{\"type\": \"image\", \"file\": ...}");
  if (!node->json().is_object()) return ColorParam(node->colour());
  scene.textures.push_back(read_texture(*node, scene));
  ColorParam c;
  c.texture = static_cast<int>(scene.textures.size()) - 1;
  return c;
}

ColorParam reflectance_param_or(const Node& material, const char* key, const ColorParam& fallback,
                                Scene& scene) {
  const ColorParam c = colour_param_or(material, key, fallback, scene);
  if (!material.has(key)) return c;
  const Node node = material.child(key);
  if (!c.textured()) {
    warn_above_one(node, key, c.value);
    return c;
  }
  const Texture& t = scene.textures[c.texture];
  if (t.type == Texture::Type::kChecker) {
    warn_above_one(node.child("even"), key, t.even);
    warn_above_one(node.child("odd"), key, t.odd);
    return c;
  }
  const std::vector<float>& rgb = scene.texture_images[t.image].rgb;
  const float largest = *std::max_element(rgb.begin(), rgb.end());
  if (largest > 1.0f)
    node.child("file").warn(
        fmt::format("{} image has values up to {:.6g}, above 1: the surface reflects more "
                    "light than it receives",
                    key, largest));
  return c;
}

}  // namespace candela::scene_json
