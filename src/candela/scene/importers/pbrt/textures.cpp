// Texture directives (pbrt-v4 src/pbrt/textures.cpp) -> candela textures (docs/SCENE_FORMAT.md
// section 5.1). Both use (s, t) = (u * uscale + udelta, v * vscale + vdelta) (pbrt-v4
// UVMapping) and put v = 0 at the image's bottom row (pbrt-v4 ImageTexture flips t:
// st[1] = 1 - st[1]); pbrt-v4's checkerboard picks tex1 where floor(s) + floor(t) is even,
// candela's checker "even". So imagemap, checkerboard and constant map exactly; "scale" of
// constants multiplies them.
#include "candela/core/error.h"
#include "candela/scene/importers/pbrt/context.h"

namespace candela::pbrt {

namespace {

// "uscale", "vscale", "udelta", "vdelta" of the uv mapping as candela's scale and offset.
void uv_mapping(const ParamList& p, Json& t, const std::string& where,
                const std::string& construct) {
  const std::string mapping = p.get_string("mapping", "uv");
  if (mapping != "uv")
    throw InputError(where + ": " + construct + ": \"mapping\" '" + mapping +
                     "' is not supported; candela textures use the uv mapping");
  const double su = p.get_float("uscale", 1.0), sv = p.get_float("vscale", 1.0);
  if (!(su > 0) || !(sv > 0))
    throw InputError(where + ": " + construct +
                     ": \"uscale\" and \"vscale\" must be > 0 "
                     "(candela's texture scale)");
  t["scale"] = {su, sv};
  t["offset"] = {p.get_float("udelta", 0.0), p.get_float("vdelta", 0.0)};
}

}  // namespace

void texture_directive(Context& ctx, const std::string& name, const std::string& value_type,
                       const std::string& cls, const ParamList& p, const std::string& where) {
  const std::string construct = "Texture \"" + name + "\" \"" + value_type + "\" \"" + cls + "\"";
  if (value_type == "float") {
    if (cls == "constant") {
      ctx.float_textures[name] = p.get_float("value", 1.0);
    } else {
      ctx.note(where, construct,
               "only constant float textures are imported; materials that "
               "use it get their default value");
      for (const Param& q : p.all()) q.used = true;
    }
    ctx.report_unused(p, construct);
    return;
  }
  if (value_type != "spectrum")
    throw InputError(where + ": Texture \"" + name +
                     "\": expected the type \"spectrum\" or "
                     "\"float\", found \"" +
                     value_type + "\"");
  Json t;
  if (cls == "constant") {
    t = colour_or_texture(ctx, p, "value", Color(1.0), construct);
  } else if (cls == "imagemap") {
    const std::string file =
        ctx.resolve(p.get_string("filename", ""), where, construct + " \"filename\"");
    t = {{"type", "image"}, {"file", file}};
    uv_mapping(p, t, where, construct);
    const double scale = p.get_float("scale", 1.0);
    if (scale != 1.0)
      ctx.note(where, construct,
               "\"scale\" " + num(scale) + " is dropped (candela's image textures have no scale)");
    if (p.get_bool("invert", false)) ctx.note(where, construct, "\"invert\" is dropped");
    const std::string encoding = p.get_string("encoding", "");
    if (!encoding.empty() && encoding != "sRGB")
      ctx.note(where, construct,
               "\"encoding\" '" + encoding +
                   "' is dropped: candela decodes "
                   "8-bit images as sRGB and floating-point images as linear");
    p.get_string("filter", "");
    p.get_string("wrap", "");
    p.get_float("maxanisotropy", 8.0);
  } else if (cls == "checkerboard") {
    if (p.get_int("dimension", 2) != 2)
      throw InputError(where + ": " + construct + ": only the 2D checkerboard is supported");
    const Json even = colour_or_texture(ctx, p, "tex1", Color(1.0), construct);
    const Json odd = colour_or_texture(ctx, p, "tex2", Color(0.0), construct);
    if (!even.is_array() || !odd.is_array())
      throw InputError(where + ": " + construct +
                       ": \"tex1\" and \"tex2\" must be constant "
                       "colours (candela's checker takes colours)");
    t = {{"type", "checker"}, {"even", even}, {"odd", odd}};
    uv_mapping(p, t, where, construct);
  } else if (cls == "scale") {
    t = colour_or_texture(ctx, p, "tex", Color(1.0), construct);
    double s = 1.0;
    if (const std::optional<std::string> ft = p.get_texture("scale")) {
      const auto it = ctx.float_textures.find(*ft);
      if (it == ctx.float_textures.end())
        throw InputError(where + ": " + construct +
                         ": \"scale\" must be a constant float "
                         "texture or a number");
      s = it->second;
    } else {
      s = p.get_float("scale", 1.0);
    }
    if (t.is_array()) {
      for (auto& c : t) c = c.get<double>() * s;
    } else if (t["type"] == "checker") {
      for (const char* k : {"even", "odd"})
        for (auto& c : t[k]) c = c.get<double>() * s;
    } else if (s != 1.0) {
      ctx.note(where, construct,
               "the scale " + num(s) +
                   " of an image texture is "
                   "dropped (candela's image textures have no scale)");
    }
  } else {
    throw InputError(where + ": " + construct +
                     ": unsupported texture class; supported: "
                     "imagemap, checkerboard, constant, scale");
  }
  ctx.textures[name] = t;
  ctx.report_unused(p, construct);
}

}  // namespace candela::pbrt
