// Mitsuba 3 BSDFs and textures -> candela materials (docs/SCENE_FORMAT.md section 5).
// Plugin defaults are those of Mitsuba 3's src/bsdfs/*.cpp and src/textures/*.cpp.
#include <fmt/format.h>

#include <cmath>

#include "candela/scene/conductor_presets.h"
#include "candela/scene/importers/mitsuba/mitsuba_parts.h"

namespace candela::mitsuba {

namespace {

const char* kBsdfTypes =
    "diffuse, conductor, roughconductor, dielectric, roughdielectric, thindielectric, plastic, "
    "roughplastic, twosided, bumpmap, normalmap";

// Mitsuba's uv: v = 0 is the top row of a bitmap (drjit texture lookup); candela's v = 0 is the
// bottom row (SCENE_FORMAT.md 5.1). Every mesh the importer builds stores t = 1 - v (obj files:
// Mitsuba flips vt by default, flip_tex_coords = true, so candela's t = vt = 1 - v too). A lookup
// at Mitsuba's v' = Sv v + ov is then candela's t' = 1 - v' = Sv t + (1 - Sv - ov).
void uv_transform(Props& p, double period, Json& texture) {
  Mat4 m = p.transform("to_uv");
  if (p.has("uscale") || p.has("vscale") || p.has("uoffset") || p.has("voffset")) {
    // Mitsuba 0.x: to_uv = scale * translate(offset) (parser.cpp upgrade_from_v1).
    const Vec3 s(p.number("uscale", 1.0), p.number("vscale", 1.0), 1.0);
    const Vec3 o(p.number("uoffset", 0.0), p.number("voffset", 0.0), 0.0);
    m = Mat4(1.0);
    m[0][0] = s.x;
    m[1][1] = s.y;
    m[3][0] = s.x * o.x;
    m[3][1] = s.y * o.y;
  }
  if (m[1][0] != 0.0 || m[0][1] != 0.0)
    p.context().fail(p.node("to_uv"), "a to_uv with rotation or shear is not supported");
  const double su = m[0][0], sv = m[1][1], ou = m[3][0], ov = m[3][1];
  if (!(su > 0.0) || !(sv > 0.0))
    p.context().fail(p.node("to_uv"), "a to_uv that mirrors or collapses uv is not supported");
  texture["scale"] = Json::array({period * su, period * sv});
  texture["offset"] = Json::array({period * ou, period * (1.0 - sv - ov)});
}

// A colour-or-texture parameter (reflectance) as candela JSON.
Json colour_or_texture(Props& p, const std::string& name, const Color& fallback) {
  Context& c = p.context();
  const pugi::xml_node object = p.object(name);
  if (!object) return colour_json(p.colour(name, fallback));
  if (std::string(object.name()) != "texture")
    c.fail(object, fmt::format("expected a <texture> or a colour for '{}', found <{}>", name,
                               object.name()));
  Props t(c, object);
  Json texture;
  if (t.type() == "bitmap") {
    texture["type"] = "image";
    texture["file"] = c.absolute_path(object, t.string("filename", ""));
    if (!t.has("filename")) c.fail(object, "<texture type=\"bitmap\"> needs a 'filename'");
    uv_transform(t, 1.0, texture);
    if (t.boolean("raw", false))
      c.note(object, "bitmap raw=true: candela decodes 8-bit images from sRGB all the same");
    for (const char* ignored : {"filter_type", "wrap_mode"}) t.mark_used(ignored);
  } else if (t.type() == "checkerboard") {
    // checkerboard.cpp: color0 where (frac(u) > .5) == (frac(v) > .5). With candela's t = 1 - v
    // (see uv_transform) and cells of 1/2: color0 where floor(2u) + floor(2t) is odd.
    texture["type"] = "checker";
    texture["even"] = colour_json(t.colour("color1", Color(0.2)));
    texture["odd"] = colour_json(t.colour("color0", Color(0.4)));
    uv_transform(t, 2.0, texture);
  } else {
    c.fail(object,
           fmt::format("unknown texture type '{}'; supported: bitmap, checkerboard", t.type()));
  }
  t.report_unused();
  return texture;
}

void ignore_reflectance_scale(Props& p, const char* name) {
  if (!p.has(name)) return;
  const Color s = p.colour(name, Color(1.0));
  if (s != Color(1.0))
    p.context().note(p.node(name), fmt::format("{} {} is not supported: candela uses 1", name,
                                               colour_json(s).dump()));
}

// roughconductor / roughdielectric / roughplastic: alpha -> candela roughness = sqrt(alpha),
// since candela's GGX alpha = roughness^2 (SCENE_FORMAT.md 5, microfacet.h ggx_alpha).
double roughness_of(Props& p) {
  Context& c = p.context();
  double alpha = p.number("alpha", 0.1);
  if (p.has("alpha_u") || p.has("alpha_v")) {
    const double au = p.number("alpha_u", 0.1), av = p.number("alpha_v", 0.1);
    alpha = std::sqrt(au * av);
    if (au != av)
      c.note(p.element(), fmt::format("anisotropic alpha_u {} / alpha_v {}: candela is isotropic, "
                                      "alpha = sqrt(alpha_u alpha_v) = {}",
                                      au, av, alpha));
  }
  const std::string distribution = p.string("distribution", "beckmann");
  if (distribution == "beckmann")
    c.note(p.element(), "Beckmann microfacet distribution: candela uses GGX with the same alpha");
  else if (distribution != "ggx")
    c.fail(p.node("distribution"),
           fmt::format("unknown distribution '{}'; valid: beckmann, ggx", distribution));
  p.mark_used("sample_visible");
  if (!(alpha >= 0.0)) c.fail(p.element(), "alpha must be >= 0");
  return std::min(1.0, std::sqrt(alpha));
}

double ior_of(Props& p, const char* name, const std::string& fallback) {
  if (!p.has(name)) return named_ior(p.context(), p.element(), fallback);
  const pugi::xml_node n = p.node(name);
  p.mark_used(name);
  return named_ior(p.context(), n, p.context().required_attribute(n, "value"));
}

Json conductor(Props& p, bool rough) {
  Context& c = p.context();
  Json m = {{"type", "conductor"}};
  ignore_reflectance_scale(p, "specular_reflectance");
  if (p.has("eta") || p.has("k")) {
    m["eta"] = colour_json(p.colour("eta", Color(0.0)));
    m["k"] = colour_json(p.colour("k", Color(1.0)));
    if (p.has("material")) c.fail(p.node("material"), "give either 'material' or 'eta'/'k'");
  } else {
    std::string name = p.string("material", "none");
    if (name == "none") {
      // conductor.cpp: "none" is a perfect mirror (reflectance 1).
      if (!rough) return Json{{"type", "mirror"}, {"reflectance", colour_json(Color(1.0))}};
      c.note(p.element(), "material \"none\" (a perfect rough mirror): eta 1, k 1000");
      m["eta"] = colour_json(Color(1.0));
      m["k"] = colour_json(Color(1000.0));
    } else {
      if (name == "Ni_palik") name = "Ni";
      const ConductorPreset* preset = find_conductor_preset(name);
      if (!preset) {
        std::string known;
        for (const ConductorPreset& q : conductor_presets())
          known += fmt::format("{}{} ({})", known.empty() ? "" : ", ", q.symbol, q.name);
        c.fail(p.node("material"),
               fmt::format("conductor material '{}' has no candela preset; known: none, {}; or "
                           "give eta and k",
                           name, known));
      }
      m["preset"] = preset->name;
    }
  }
  if (rough) m["roughness"] = roughness_of(p);
  return m;
}

Json convert(Context& c, Props& p, bool* one_sided) {
  const std::string& type = p.type();
  *one_sided = true;
  if (type == "diffuse")
    return Json{{"type", "diffuse"}, {"albedo", colour_or_texture(p, "reflectance", Color(0.5))}};
  if (type == "conductor" || type == "roughconductor") return conductor(p, type != "conductor");
  if (type == "dielectric" || type == "roughdielectric" || type == "thindielectric") {
    *one_sided = false;
    const double ior = ior_of(p, "int_ior", "bk7") / ior_of(p, "ext_ior", "air");
    ignore_reflectance_scale(p, "specular_reflectance");
    Json m = {{"type", "dielectric"}, {"ior", ior}};
    if (p.has("specular_transmittance"))
      m["tint"] = colour_json(p.colour("specular_transmittance", Color(1.0)));
    if (type == "roughdielectric") {
      roughness_of(p);
      c.note(p.element(), "roughdielectric: candela's dielectric is smooth (roughness dropped)");
    }
    if (type == "thindielectric")
      c.note(p.element(),
             "thindielectric: candela has no thin sheet; a smooth dielectric "
             "interface of the same ior refracts instead of passing straight through");
    return m;
  }
  if (type == "plastic" || type == "roughplastic") {
    // plastic.cpp: diffuse base under a dielectric coating (int_ior 1.49, ext_ior air). The
    // nearest candela model is `rough` (glTF: Lambert base + GGX with Schlick F0 = 0.04).
    const double eta = ior_of(p, "int_ior", "polypropylene") / ior_of(p, "ext_ior", "air");
    ignore_reflectance_scale(p, "specular_reflectance");
    p.mark_used("nonlinear");
    const double roughness = type == "plastic" ? 0.0 : roughness_of(p);
    Json m = {{"type", "rough"},
              {"base", colour_or_texture(p, "diffuse_reflectance", Color(0.5))},
              {"roughness", roughness},
              {"metallic", 0.0}};
    c.note(
        p.element(),
        fmt::format("{} -> candela 'rough' (Lambert base + GGX coat with Schlick F0 = 0.04, "
                    "i.e. ior 1.5; Mitsuba's ior {:.4g} and its internal scattering are not "
                    "modelled{})",
                    type, eta, type == "plastic" ? "; smooth coat -> minimum GGX roughness" : ""));
    return m;
  }
  c.fail(p.element(), fmt::format("unknown bsdf type '{}'; supported: {}", type, kBsdfTypes));
}

std::string unique_name(Context& c, std::string name) {
  if (name.empty()) name = "bsdf";
  std::string candidate = name;
  for (int i = 2; c.material_names.count(candidate); ++i) candidate = fmt::format("{}_{}", name, i);
  c.material_names.insert(candidate);
  return candidate;
}

std::string convert_bsdf_in(Context& c, pugi::xml_node bsdf, bool wrapped,
                            const std::string& hint) {
  const auto cached = c.materials.find(bsdf.internal_object());
  if (cached != c.materials.end()) return cached->second;
  Props p(c, bsdf);
  const std::string id = c.attribute(bsdf, "id").value_or("");
  std::string result;
  if (p.type() == "twosided" || p.type() == "bumpmap" || p.type() == "normalmap") {
    std::vector<pugi::xml_node> inner = p.children("bsdf");
    for (const char* n : {"bsdf", "bsdf_0", "bsdf_1"})
      if (pugi::xml_node o = p.object(n)) inner.push_back(o);
    if (inner.empty())
      c.fail(bsdf, fmt::format("<bsdf type=\"{}\"> needs a nested <bsdf>", p.type()));
    if (p.type() != "twosided") {
      p.object("bump");
      p.object("normalmap");
      p.mark_used("scale");
      p.mark_used("flip_invalid_normals");
      c.note(bsdf, fmt::format("{}: the perturbed normals are not supported; the nested bsdf is "
                               "used with the surface normal",
                               p.type()));
    } else if (inner.size() > 1) {
      c.note(bsdf, "twosided with two different bsdfs: candela uses the first one on both sides");
    }
    // twosided: candela's reflection is already two-sided (DESIGN.md section 2, "Orientation").
    result = convert_bsdf_in(c, inner.front(), wrapped || p.type() == "twosided",
                             id.empty() ? hint : id);
    p.report_unused();
    c.materials[bsdf.internal_object()] = result;
    return result;
  }
  bool one_sided = false;
  Json material = convert(c, p, &one_sided);
  p.report_unused();
  result = unique_name(c, !id.empty() ? id : !hint.empty() ? hint : p.type());
  c.out.document["materials"][result] = material;
  c.materials[bsdf.internal_object()] = result;
  // Mitsuba's opaque BSDFs reflect on the front side only unless wrapped in twosided (they are
  // black seen from the back); candela's reflect on both (DESIGN.md section 2, "Orientation").
  if (one_sided && !wrapped)
    c.note(bsdf, fmt::format("'{}' is one-sided in Mitsuba (black from the back, no twosided "
                             "wrapper); candela's reflection is two-sided",
                             result));
  return result;
}

}  // namespace

std::string convert_bsdf(Context& c, pugi::xml_node bsdf) {
  return convert_bsdf_in(c, bsdf, false, "");
}

std::string default_material(Context& c) {
  const std::string name = "mitsuba_default";
  if (!c.material_names.count(name)) {
    c.material_names.insert(name);
    // Mitsuba 3 gives a shape without a bsdf a diffuse bsdf of reflectance 0.5 (shape.cpp).
    c.out.document["materials"][name] = {{"type", "diffuse"}, {"albedo", colour_json(Color(0.5))}};
  }
  return name;
}

std::string emissive_material(Context& c, const std::string& base, const Color& radiance) {
  Json material = c.out.document["materials"][base];
  // Mitsuba 3's area emitter emits from the front side only (area.cpp: cos_theta(wi) > 0), as
  // candela's emission does without "two_sided" (the winding of the shapes is kept).
  material["emission"] = colour_json(radiance);
  const std::string name = unique_name(c, base + "_emitter");
  c.out.document["materials"][name] = material;
  return name;
}

}  // namespace candela::mitsuba
