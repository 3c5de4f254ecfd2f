// Material / MakeNamedMaterial (pbrt-v4 src/pbrt/materials.cpp, *Material::Create) -> the nearest
// candela material (docs/SCENE_FORMAT.md section 5), with a note naming what changes, and the
// spectrum parameters they and the lights read (spectra.h).
#include <cmath>

#include "candela/core/error.h"
#include "candela/scene/importers/pbrt/context.h"
#include "candela/scene/importers/pbrt/spectra.h"

namespace candela::pbrt {

namespace {

Json colour_json(const Color& c) {
  return {c.r, c.g, c.b};
}

// A float parameter that may be a "texture": constant float textures are used, others noted.
double float_param(Context& ctx, const ParamList& p, const std::string& name, double fallback,
                   const std::string& construct) {
  if (const std::optional<std::string> tex = p.get_texture(name)) {
    const auto it = ctx.float_textures.find(*tex);
    if (it != ctx.float_textures.end()) return it->second;
    ctx.note(p.where(*p.find(name)), construct,
             "float texture '" + *tex + "' for \"" + name + "\" is not constant; using " +
                 num(fallback));
    return fallback;
  }
  return p.get_float(name, fallback);
}

// pbrt-v4's roughness as a GGX alpha (TrowbridgeReitzDistribution::RoughnessToAlpha: sqrt(r)
// when "remaproughness" is true, the default), then candela's roughness, alpha = roughness^2
// (materials/microfacet.h). "uroughness"/"vroughness" are averaged (candela is isotropic).
double candela_roughness(Context& ctx, const ParamList& p, const std::string& construct,
                         const std::string& where) {
  double r = float_param(ctx, p, "roughness", 0.0, construct);
  if (p.has("uroughness") || p.has("vroughness")) {
    const double u = float_param(ctx, p, "uroughness", r, construct);
    const double v = float_param(ctx, p, "vroughness", r, construct);
    if (u != v)
      ctx.note(where, construct,
               "anisotropic roughness (" + num(u) + ", " + num(v) +
                   ") becomes its mean (candela's GGX is "
                   "isotropic)");
    r = 0.5 * (u + v);
  }
  const bool remap = p.get_bool("remaproughness", true);
  const double alpha = remap ? std::sqrt(std::max(r, 0.0)) : std::max(r, 0.0);
  return std::min(1.0, std::sqrt(alpha));
}

// "eta" of a dielectric: a float, or a spectrum (named glass, or sampled: its value at 550 nm).
double dielectric_eta(Context& ctx, const ParamList& p, const std::string& construct,
                      const std::string& where) {
  const Param* e = p.find("eta");
  if (!e) return 1.5;
  if (e->type == "float") return p.get_float("eta", 1.5);
  if (e->type == "spectrum" && e->strings.size() == 1) {
    e->used = true;
    const std::optional<NamedSpectrum> s = find_named_spectrum(e->strings[0]);
    if (!s || s->kind != NamedSpectrum::Kind::kGlass)
      throw InputError(p.where(*e) + ": " + construct + ": \"spectrum eta\": unknown glass '" +
                       e->strings[0] +
                       "'; known: glass-BK7, glass-BAF10, glass-FK51A, "
                       "glass-LASF9, glass-F5, glass-F10, glass-F11");
    ctx.note(where, construct,
             "dispersion of " + e->strings[0] + " is not simulated: ior " + std::to_string(s->ior) +
                 " (its value at 550 nm) at every wavelength");
    return s->ior;
  }
  throw InputError(p.where(*e) + ": " + construct +
                   ": expected \"float eta\" or a named glass "
                   "\"spectrum eta\", found \"" +
                   e->type + " eta\"");
}

// A conductor's eta and k: named metal spectra -> candela preset, rgb -> values;
// "reflectance" -> pbrt-v4's eta = 1, k = 2 sqrt(r) / sqrt(1 - r) (ConductorBxDF, materials.h).
void conductor_fresnel(Context& ctx, const ParamList& p, Json& m, const std::string& construct,
                       const std::string& prefix, const std::string& where) {
  const std::string eta_name = prefix + "eta", k_name = prefix + "k";
  if (p.has(prefix + "reflectance")) {
    const Json r = colour_or_texture(ctx, p, prefix + "reflectance", Color(1.0), construct);
    if (!r.is_array())
      throw InputError(p.where(*p.find(prefix + "reflectance")) + ": " + construct +
                       ": a textured conductor reflectance is not supported");
    Color k;
    for (int c = 0; c < 3; ++c) {
      const double rc = std::clamp(r[c].get<double>(), 0.0, 0.9999);
      k[c] = 2 * std::sqrt(rc) / std::sqrt(1 - rc);
    }
    m["eta"] = {1.0, 1.0, 1.0};
    m["k"] = colour_json(k);
    return;
  }
  const Param* eta = p.find(eta_name);
  const Param* k = p.find(k_name);
  const auto named = [&](const Param* q) -> std::optional<NamedSpectrum> {
    if (!q || q->type != "spectrum" || q->strings.size() != 1) return std::nullopt;
    q->used = true;
    std::optional<NamedSpectrum> s = find_named_spectrum(q->strings[0]);
    if (!s ||
        (s->kind != NamedSpectrum::Kind::kMetalEta && s->kind != NamedSpectrum::Kind::kMetalK))
      throw InputError(p.where(*q) + ": " + construct + ": unknown metal spectrum '" +
                       q->strings[0] + "'; known: metal-{Ag,Al,Au,Cu}-{eta,k}");
    return s;
  };
  const std::optional<NamedSpectrum> ne = named(eta), nk = named(k);
  // pbrt-v4 ConductorMaterial::Create: eta defaults to metal-Cu-eta and k to metal-Cu-k.
  const std::string metal_eta = ne ? ne->metal : (eta ? "" : "copper");
  const std::string metal_k = nk ? nk->metal : (k ? "" : "copper");
  if (!metal_eta.empty() && metal_eta == metal_k) {
    m["preset"] = metal_eta;
    ctx.note(
        where, construct,
        "the spectral eta, k of " + metal_eta + " become candela's RGB preset '" + metal_eta + "'");
    return;
  }
  if (ne || nk)
    throw InputError(p.where(ne ? *eta : *k) + ": " + construct +
                     ": a named metal spectrum must be given for both eta and k of the same "
                     "metal");
  m["eta"] = colour_json(
      get_spectrum(ctx, p, eta_name, SpectrumUse::kUnbounded, construct).value_or(Color(1.0)));
  m["k"] = colour_json(
      get_spectrum(ctx, p, k_name, SpectrumUse::kUnbounded, construct).value_or(Color(0.0)));
}

}  // namespace

std::optional<Color> get_spectrum(Context& ctx, const ParamList& p, const std::string& name,
                                  SpectrumUse use, const std::string& construct) {
  const Param* q = p.find(name);
  if (!q || (q->type != "rgb" && q->type != "blackbody" && q->type != "spectrum"))
    return std::nullopt;
  const std::string what = p.where(*q) + ": " + construct + ": \"" + q->type + " " + name + "\"";
  q->used = true;
  if (q->type == "rgb") {
    if (q->numbers.size() != 3 || !q->strings.empty() || !q->bools.empty())
      throw InputError(what + ": expected 3 numbers r g b");
    const Color c(q->numbers[0], q->numbers[1], q->numbers[2]);
    if (c.r < 0 || c.g < 0 || c.b < 0) throw InputError(what + ": expected values >= 0");
    return c;
  }
  if (q->type == "blackbody") {
    if (q->numbers.size() != 1 || !(q->numbers[0] > 0))
      throw InputError(what + ": expected one temperature in kelvin > 0");
    if (use != SpectrumUse::kIlluminant)
      throw InputError(what + ": a blackbody is supported for emission only");
    return blackbody_rgb(q->numbers[0]);
  }
  if (q->strings.size() == 1 && q->numbers.empty()) {
    const std::optional<NamedSpectrum> s = find_named_spectrum(q->strings[0]);
    if (s && s->kind == NamedSpectrum::Kind::kWhiteIlluminant && use == SpectrumUse::kIlluminant)
      return Color(1.0);
    throw InputError(
        what + ": the named spectrum '" + q->strings[0] +
        "' is not supported here (spectrum files neither); known names: " + named_spectrum_list());
  }
  if (q->numbers.size() < 2 || q->numbers.size() % 2 != 0 || !q->strings.empty())
    throw InputError(what + ": expected wavelength-value pairs");
  for (size_t i = 2; i < q->numbers.size(); i += 2)
    if (!(q->numbers[i] > q->numbers[i - 2]))
      throw InputError(what + ": wavelengths must increase");
  if (use == SpectrumUse::kIlluminant) return sampled_illuminant_rgb(q->numbers);
  ctx.note(
      p.where(*q), construct,
      "the sampled spectrum \"" + name + "\" becomes one RGB value (its colour under white light)");
  return sampled_reflectance_rgb(q->numbers);
}

Json colour_or_texture(Context& ctx, const ParamList& p, const std::string& name,
                       const Color& fallback, const std::string& construct) {
  if (const std::optional<std::string> tex = p.get_texture(name)) {
    const auto it = ctx.textures.find(*tex);
    if (it == ctx.textures.end())
      throw InputError(
          p.where(*p.find(name)) + ": " + construct + ": unknown texture '" + *tex +
          "' (spectrum textures defined so far: " + std::to_string(ctx.textures.size()) + ")");
    return it->second;
  }
  return colour_json(
      get_spectrum(ctx, p, name, SpectrumUse::kReflectance, construct).value_or(fallback));
}

void material_directive(Context& ctx, const std::string& name, const std::string& type,
                        const ParamList& p, const std::string& where) {
  const std::string construct = name.find('@') == std::string::npos
                                    ? "MakeNamedMaterial \"" + name + "\" (" + type + ")"
                                    : "Material \"" + type + "\"";
  Json m;
  if (type == "diffuse") {
    m = {{"type", "diffuse"},
         {"albedo", colour_or_texture(ctx, p, "reflectance", Color(0.5), construct)}};
  } else if (type == "diffusetransmission") {
    m = {{"type", "diffuse"},
         {"albedo", colour_or_texture(ctx, p, "reflectance", Color(0.25), construct)}};
    colour_or_texture(ctx, p, "transmittance", Color(0.25), construct);
    ctx.note(where, construct,
             "becomes candela 'diffuse' with its reflectance: the diffuse "
             "transmission is dropped");
  } else if (type == "coateddiffuse") {
    m = {{"type", "rough"},
         {"base", colour_or_texture(ctx, p, "reflectance", Color(0.5), construct)},
         {"roughness", candela_roughness(ctx, p, construct, where)},
         {"metallic", 0.0}};
    // Named in the note below, whatever their type.
    for (const char* k : {"thickness", "g", "eta", "albedo", "maxdepth", "nsamples"})
      if (const Param* q = p.find(k)) q->used = true;
    ctx.note(where, construct,
             "becomes candela 'rough' (glTF metallic-roughness: GGX coat "
             "with F0 = 0.04, i.e. ior 1.5, over Lambert); the coating's "
             "thickness, albedo and its own eta are not simulated");
  } else if (type == "conductor" || type == "coatedconductor") {
    m = {{"type", "conductor"}};
    const std::string prefix = type == "conductor" ? "" : "conductor.";
    conductor_fresnel(ctx, p, m, construct, prefix, where);
    if (type == "conductor") {
      m["roughness"] = candela_roughness(ctx, p, construct, where);
    } else {
      const double r = float_param(ctx, p, "conductor.roughness", 0.0, construct);
      m["roughness"] = std::min(1.0, std::sqrt(std::sqrt(std::max(0.0, r))));  // as above
      float_param(ctx, p, "interface.roughness", 0.0, construct);
      ctx.note(where, construct, "becomes candela 'conductor': the dielectric coating is dropped");
    }
  } else if (type == "dielectric" || type == "thindielectric") {
    m = {{"type", "dielectric"}, {"ior", dielectric_eta(ctx, p, construct, where)}};
    if (type == "thindielectric")
      ctx.note(where, construct,
               "becomes candela 'dielectric': rays refract into the surface "
               "instead of passing a thin sheet undeviated");
    if (type == "dielectric" && candela_roughness(ctx, p, construct, where) > 0)
      ctx.note(where, construct, "the roughness is ignored (candela's dielectric is smooth)");
  } else {
    throw InputError(where + ": " + construct +
                     ": unsupported material type; supported: "
                     "diffuse, coateddiffuse, conductor, coatedconductor, dielectric, "
                     "thindielectric, diffusetransmission");
  }
  for (const char* k : {"displacement", "normalmap"})
    if (p.has(k)) {
      if (!p.get_texture(k)) p.get_string(k, "");
      ctx.note(where, construct, std::string("\"") + k + "\" is ignored");
    }
  ctx.document()["materials"][name] = m;
  ctx.report_unused(p, construct);
}

}  // namespace candela::pbrt
