// Tungsten texture values (Scene::fetchTexture, src/core/io/Scene.cpp) -> candela colours and
// textures, and the small value readers shared by the importer.
#include <filesystem>

#include <fmt/format.h>

#include "candela/scene/importers/tungsten/tungsten_bsdfs.h"

namespace candela::tungsten {

using scene_json::child_pointer;

Vec3 read_vec3_or_number(const Node& node) {
  if (node.json().is_number()) return Vec3(node.number());
  if (!node.json().is_array()) node.fail_expected("a number or an array of 3 numbers");
  return node.vec3();
}

Color read_colour(const Node& node) {
  if (node.json().is_number()) return Color(node.number(scene_json::at_least(0.0)));
  if (!node.json().is_array()) node.fail_expected("a colour: a number or [r, g, b]");
  return node.vec3(scene_json::at_least(0.0));
}

Json json_matrix_rows(const Mat4& m) {
  Json rows = Json::array();
  for (int r = 0; r < 4; ++r) rows.push_back(Json::array({m[0][r], m[1][r], m[2][r], m[3][r]}));
  return rows;
}

namespace {

std::string absolute_file(const Node& node, const Context& context) {
  const std::filesystem::path p(node.nonempty_string());
  const std::filesystem::path full =
      p.is_absolute() ? p : (context.file.folder / p).lexically_normal();
  if (!std::filesystem::exists(full))
    node.fail(
        fmt::format("texture image '{}' not found (resolved to {})", p.string(), full.string()));
  return full.string();
}

// BitmapTexture.cpp: file, gamma_correct (default true), interpolate (true), clamp (false),
// scale (1, a factor on the values). Its lookup matches candela's image texture: v = 0 is the
// bottom row, bilinear between texel centres, repeating (BitmapTexture::operator[]).
Json bitmap(const Node& tex, Context& context) {
  context.note_unknown_keys(tex,
                            {"type", "file", "gamma_correct", "interpolate", "clamp", "scale"});
  Json t = {{"type", "image"}, {"file", absolute_file(tex.required("file"), context)}};
  if (!tex.boolean_or("gamma_correct", true))
    context.note(child_pointer(tex.pointer(), "gamma_correct"),
                 "gamma_correct false ignored: candela decodes 8-bit images from sRGB");
  if (!tex.boolean_or("interpolate", true))
    context.note(child_pointer(tex.pointer(), "interpolate"),
                 "interpolate false ignored: candela's lookup is bilinear");
  if (tex.boolean_or("clamp", false))
    context.note(child_pointer(tex.pointer(), "clamp"),
                 "clamp true ignored: candela's textures repeat");
  if (tex.number_or("scale", 1.0) != 1.0)
    context.note(child_pointer(tex.pointer(), "scale"),
                 "the texture's value scale is ignored (candela images are used as they are)");
  return t;
}

}  // namespace

Json convert_albedo(const Node& value, Context& context) {
  const Json& j = value.json();
  if (j.is_number() || j.is_array()) return json_vec3(read_colour(value));
  if (j.is_string()) {
    return Json{{"type", "image"}, {"file", absolute_file(value, context)}};
  }
  if (!j.is_object()) value.fail_expected("a texture: a number, [r, g, b], a file or an object");
  const std::string type = value.required("type").choice(
      {"bitmap", "constant", "checker", "disk", "blade", "ies"}, "texture type");
  if (type == "bitmap") return bitmap(value, context);
  if (type == "constant") {
    context.note_unknown_keys(value, {"type", "value"});
    return value.has("value") ? json_vec3(read_colour(value.child("value"))) : json_vec3(Vec3(1.0));
  }
  if (type == "checker") {
    // CheckerTexture.cpp: on_color where (floor(u res_u) xor floor(v res_v)) is odd, i.e. where
    // their sum is odd: candela's checker "odd" colour with scale [res_u, res_v].
    context.note_unknown_keys(value, {"type", "on_color", "off_color", "res_u", "res_v"});
    const Color on = value.has("on_color") ? read_colour(value.child("on_color")) : Color(0.8);
    const Color off = value.has("off_color") ? read_colour(value.child("off_color")) : Color(0.2);
    const double ru =
        value.has("res_u") ? static_cast<double>(value.child("res_u").integer(1)) : 20.0;
    const double rv =
        value.has("res_v") ? static_cast<double>(value.child("res_v").integer(1)) : 20.0;
    return Json{{"type", "checker"},
                {"even", json_vec3(off)},
                {"odd", json_vec3(on)},
                {"scale", Json::array({ru, rv})}};
  }
  value.child("type").fail("texture type '" + type +
                           "' is not supported here; supported: bitmap, constant, checker, a "
                           "number, [r, g, b] or an image file name");
}

}  // namespace candela::tungsten
