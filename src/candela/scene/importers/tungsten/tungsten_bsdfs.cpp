// Tungsten BSDFs -> candela materials. The parameters and defaults are those of each Tungsten
// BSDF's constructor and fromJson (src/core/bsdfs/<Name>Bsdf.cpp); every BSDF also reads
// "albedo" (a texture, default 1) and "bump" (Bsdf.cpp).
#include "candela/scene/importers/tungsten/tungsten_bsdfs.h"

#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "candela/scene/conductor_presets.h"
#include "candela/scene/importers/tungsten/complex_ior_table.h"

namespace candela::tungsten {

namespace {

using scene_json::child_pointer;

const std::vector<std::string> kCommonKeys = {"name", "type", "albedo", "bump", "bump_strength"};

std::vector<std::string> with_common(std::vector<std::string> keys) {
  keys.insert(keys.end(), kCommonKeys.begin(), kCommonKeys.end());
  return keys;
}

// A scalar parameter that Tungsten reads as a texture with REQUEST_AVERAGE and then uses .x():
// a number, or an array whose first element is used. Textured values are refused.
double read_scalar(const Node& node, double fallback, std::string_view key) {
  const auto v = node.optional(key);
  if (!v) return fallback;
  if (v->json().is_array()) return read_vec3_or_number(*v).x;
  if (!v->json().is_number())
    v->fail_expected("a number (a textured " + std::string(key) + " is not supported)");
  return v->number();
}

bool is_constant_one(const Node& bsdf) {
  const auto a = bsdf.optional("albedo");
  if (!a || !(a->json().is_number() || a->json().is_array())) return !a;
  return read_colour(*a) == Color(1.0);
}

// Tungsten's Microfacet::roughnessToAlpha for GGX and Beckmann: alpha = max(roughness, 1e-3)
// (src/core/bsdfs/Microfacet.hpp). Candela's GGX alpha is roughness^2 (materials/microfacet.h),
// so candela roughness = sqrt(alpha).
double candela_roughness(const Node& bsdf, double tungsten_default, Context& context) {
  const double r = read_scalar(bsdf, tungsten_default, "roughness");
  if (r < 0.0) bsdf.child("roughness").fail_expected("a roughness >= 0");
  const std::string dist = bsdf.has("distribution") ? bsdf.child("distribution")
                                                          .choice({"ggx", "beckmann", "phong"},
                                                                  "microfacet distribution")
                                                    : "ggx";
  if (dist != "ggx")
    context.note(child_pointer(bsdf.pointer(), "distribution"),
                 fmt::format("'{}' microfacet distribution rendered as GGX with the same alpha {}",
                             dist, std::max(r, 1e-3)));
  return std::min(1.0, std::sqrt(std::max(r, 1e-3)));
}

Json conductor(const Node& bsdf, Context& context, bool rough) {
  Json m = {{"type", "conductor"}};
  // ConductorBsdf.cpp: default "Cu"; eta and k together replace the name; "material" wins.
  std::string name = "Cu";
  if (bsdf.has("eta") && bsdf.has("k")) name.clear();
  if (bsdf.has("material")) name = bsdf.child("material").string();
  if (!name.empty()) {
    const ComplexIor* ior = find_complex_ior(name);
    if (!ior)
      bsdf.child("material")
          .fail(fmt::format("unknown conductor material '{}'; {}known: {}", name,
                            scene_json::did_you_mean(name, complex_ior_names()),
                            scene_json::join(complex_ior_names())));
    if (const ConductorPreset* preset = find_conductor_preset(name)) {
      m["preset"] = preset->name;
    } else {
      // A few entries of Tungsten's table have slightly negative components (fits of
      // semiconductor data); candela needs eta > 0 and k >= 0.
      const Vec3 eta = glm::max(ior->eta, Vec3(1e-4)), k = glm::max(ior->k, Vec3(0.0));
      if (eta != ior->eta || k != ior->k)
        context.note(child_pointer(bsdf.pointer(), "material"),
                     "negative eta or k components of '" + name + "' clamped to 1e-4 and 0");
      m["eta"] = json_vec3(eta);
      m["k"] = json_vec3(k);
    }
  } else {
    m["eta"] = json_vec3(glm::max(read_vec3_or_number(bsdf.child("eta")), Vec3(1e-4)));
    m["k"] = json_vec3(glm::max(read_vec3_or_number(bsdf.child("k")), Vec3(0.0)));
  }
  if (rough) m["roughness"] = candela_roughness(bsdf, 0.1, context);
  if (!is_constant_one(bsdf))
    context.note(child_pointer(bsdf.pointer(), "albedo"),
                 "albedo on a conductor (a factor on its Fresnel reflectance) is ignored");
  return m;
}

// plastic / rough_plastic (PlasticBsdf.cpp, RoughPlasticBsdf.cpp): a dielectric coat of index
// `ior` over a Lambertian base, mapped to candela's `rough` (glTF) model with metallic 0, whose
// specular F0 is 0.04, i.e. a coat of index 1.5.
Json plastic(const Node& bsdf, Context& context, bool rough) {
  const double ior = bsdf.number_or("ior", 1.5, scene_json::greater_than(0.0));
  Json m = {{"type", "rough"}, {"metallic", 0.0}};
  if (bsdf.has("albedo"))
    m["base"] = convert_albedo(bsdf.child("albedo"), context);
  else
    m["base"] = json_vec3(Vec3(1.0));
  m["roughness"] = rough ? candela_roughness(bsdf, 0.02, context) : 0.0;
  std::string what = fmt::format(
      "{}: mapped to candela's 'rough' model (metallic 0, GGX, Schlick F0 = 0.04); Tungsten's "
      "internal reflections in the coat (the 1/(1 - albedo F_dr) factor) are not modelled",
      rough ? "rough_plastic" : "plastic");
  if (std::abs(ior - 1.5) > 1e-6) what += fmt::format("; coat ior {} taken as 1.5", ior);
  if (bsdf.has("sigma_a") && read_vec3_or_number(bsdf.child("sigma_a")) != Vec3(0.0))
    what += "; the coat's absorption sigma_a is dropped";
  context.note(bsdf.pointer(), what);
  return m;
}

}  // namespace

const std::vector<std::string>& bsdf_type_names() {
  static const std::vector<std::string> kNames = {"lambert",
                                                  "phong",
                                                  "mixed",
                                                  "dielectric",
                                                  "conductor",
                                                  "mirror",
                                                  "rough_conductor",
                                                  "rough_dielectric",
                                                  "smooth_coat",
                                                  "null",
                                                  "forward",
                                                  "thinsheet",
                                                  "oren_nayar",
                                                  "plastic",
                                                  "rough_plastic",
                                                  "rough_coat",
                                                  "transparency",
                                                  "lambertian_fiber",
                                                  "rough_wire",
                                                  "hair",
                                                  "diffuse_transmission"};
  return kNames;
}

std::optional<Json> convert_bsdf(const Node& bsdf, Context& context) {
  if (!bsdf.json().is_object()) bsdf.fail_expected("a bsdf: an object with a \"type\"");
  const std::string type = bsdf.required("type").choice(bsdf_type_names(), "bsdf type");
  const std::string& p = bsdf.pointer();
  const auto albedo_or_one = [&]() {
    return bsdf.has("albedo") ? convert_albedo(bsdf.child("albedo"), context)
                              : json_vec3(Vec3(1.0));
  };
  if (bsdf.has("bump"))
    context.note(child_pointer(p, "bump"), "bump map ignored (candela has no bump mapping)");
  if (bsdf.has("bump_strength"))
    context.note(child_pointer(p, "bump_strength"), "bump_strength ignored");

  if (type == "lambert") {
    context.note_unknown_keys(bsdf, kCommonKeys);
    return Json{{"type", "diffuse"}, {"albedo", albedo_or_one()}};
  }
  if (type == "oren_nayar") {
    context.note_unknown_keys(bsdf, with_common({"roughness"}));
    context.note(p,
                 "oren_nayar rendered as Lambert (candela has no Oren-Nayar model): its "
                 "retro-reflection and darker rims at roughness " +
                     fmt::format("{}", read_scalar(bsdf, 1.0, "roughness")) + " are lost");
    return Json{{"type", "diffuse"}, {"albedo", albedo_or_one()}};
  }
  if (type == "mirror") {
    context.note_unknown_keys(bsdf, kCommonKeys);
    return Json{{"type", "mirror"}, {"reflectance", albedo_or_one()}};
  }
  if (type == "conductor" || type == "rough_conductor") {
    const bool rough = type == "rough_conductor";
    context.note_unknown_keys(
        bsdf, with_common(rough ? std::vector<std::string>{"eta", "k", "material", "distribution",
                                                           "roughness"}
                                : std::vector<std::string>{"eta", "k", "material"}));
    return conductor(bsdf, context, rough);
  }
  if (type == "dielectric" || type == "rough_dielectric" || type == "thinsheet") {
    context.note_unknown_keys(bsdf,
                              with_common({"ior", "enable_refraction", "distribution", "roughness",
                                           "enable_interference", "thickness", "sigma_a"}));
    Json m = {{"type", "dielectric"},
              {"ior", bsdf.number_or("ior", 1.5, scene_json::greater_than(0.0))}};
    if (type == "rough_dielectric")
      context.note(p, fmt::format("rough_dielectric rendered as a smooth dielectric (roughness {} "
                                  "dropped): candela has no rough dielectric",
                                  read_scalar(bsdf, 0.1, "roughness")));
    if (type == "thinsheet")
      context.note(p,
                   "thinsheet (a thin slab that transmits without bending) rendered as a "
                   "dielectric interface: rays refract into it");
    if (!bsdf.boolean_or("enable_refraction", true))
      context.note(child_pointer(p, "enable_refraction"),
                   "enable_refraction false is ignored: candela's dielectric refracts");
    if (!is_constant_one(bsdf)) {
      m["tint"] = albedo_or_one();
      context.note(child_pointer(p, "albedo"),
                   "dielectric albedo becomes candela's tint, which scales transmission only "
                   "(Tungsten scales reflection too)");
    }
    return m;
  }
  if (type == "plastic" || type == "rough_plastic") {
    context.note_unknown_keys(
        bsdf, with_common({"ior", "thickness", "sigma_a", "distribution", "roughness"}));
    return plastic(bsdf, context, type == "rough_plastic");
  }
  if (type == "phong") {
    context.note_unknown_keys(bsdf, with_common({"exponent", "diffuse_ratio"}));
    // PhongBsdf.cpp: albedo (d/pi + (1 - d) (n+2)/(2 pi) cos^n alpha), alpha measured from the
    // mirror direction; candela's phong is k_d/pi + k_s (n+2)/(2 pi) cos^n alpha (SCENE_FORMAT.md).
    const double n = bsdf.number_or("exponent", 64.0, scene_json::at_least(0.0));
    const double d = bsdf.number_or("diffuse_ratio", 0.2, scene_json::closed(0.0, 1.0));
    const Json a = albedo_or_one();
    Json m = {{"type", "phong"}, {"shininess", n}, {"ambient", json_vec3(Vec3(0.0))}};
    if (a.is_array()) {
      const Vec3 c(a[0].get<double>(), a[1].get<double>(), a[2].get<double>());
      m["diffuse"] = json_vec3(c * d);
      m["specular"] = json_vec3(c * (1.0 - d));
    } else {
      m["diffuse"] = a;
      m["specular"] = json_vec3(Vec3(1.0 - d));
      context.note(child_pointer(p, "albedo"),
                   "textured phong albedo: the texture is the diffuse "
                   "colour at full strength, the specular is grey");
    }
    return m;
  }
  if (type == "null") {
    // NullBsdf.cpp: no lobe; a path that reaches it ends (emission still counts): black.
    context.note_unknown_keys(bsdf, kCommonKeys);
    return Json{{"type", "diffuse"}, {"albedo", json_vec3(Vec3(0.0))}};
  }
  if (type == "forward") return std::nullopt;
  if (type == "transparency") {
    context.note_unknown_keys(bsdf, with_common({"base", "alpha"}));
    const auto alpha = bsdf.optional("alpha");
    if (alpha && !(alpha->json().is_number() && alpha->number() == 1.0))
      context.note(child_pointer(p, "alpha"),
                   "transparency (alpha cut-out) ignored: the base "
                   "BSDF is opaque everywhere");
    if (!bsdf.has("base")) return Json{{"type", "diffuse"}, {"albedo", json_vec3(Vec3(1.0))}};
    const Node base = bsdf.child("base");
    if (base.json().is_string()) {
      const auto it = context.named_bsdfs.find(base.string());
      if (it == context.named_bsdfs.end())
        base.fail("unknown bsdf '" + base.string() +
                  "'; defined bsdfs: " + scene_json::join(context.bsdf_names));
      return convert_bsdf(it->second, context);
    }
    return convert_bsdf(base, context);
  }
  if (type == "mixed" || type == "smooth_coat" || type == "rough_coat") {
    context.note_unknown_keys(
        bsdf, with_common({"bsdf0", "bsdf1", "ratio", "substrate", "ior", "thickness", "sigma_a",
                           "distribution", "roughness"}));
    std::string key = "substrate";
    if (type == "mixed") {
      const double ratio = read_scalar(bsdf, 0.5, "ratio");
      key = ratio >= 0.5 ? "bsdf0" : "bsdf1";
      bsdf.required(key);
      context.note(p, fmt::format("mixed bsdf (ratio {}) rendered as its {} only", ratio, key));
    } else {
      context.note(p, type + ": the clear coat is dropped; the substrate is rendered alone");
      if (!bsdf.has("substrate"))
        return Json{{"type", "conductor"}, {"preset", "copper"}, {"roughness", std::sqrt(0.1)}};
    }
    const Node inner = bsdf.child(key);
    if (inner.json().is_string()) {
      const auto it = context.named_bsdfs.find(inner.string());
      if (it == context.named_bsdfs.end())
        inner.fail("unknown bsdf '" + inner.string() +
                   "'; defined bsdfs: " + scene_json::join(context.bsdf_names));
      return convert_bsdf(it->second, context);
    }
    return convert_bsdf(inner, context);
  }
  if (type == "diffuse_transmission") {
    context.note(p,
                 "diffuse_transmission rendered as Lambert reflection only (its diffuse "
                 "transmission is dropped)");
    return Json{{"type", "diffuse"}, {"albedo", albedo_or_one()}};
  }
  // lambertian_fiber, rough_wire, hair: BCSDFs of Tungsten's curves primitive.
  bsdf.child("type").fail("bsdf type '" + type +
                          "' (a fibre BCSDF for Tungsten's curves) is not supported; supported: "
                          "lambert, oren_nayar, mirror, conductor, rough_conductor, dielectric, "
                          "rough_dielectric, thinsheet, plastic, rough_plastic, phong, null, "
                          "forward, transparency, mixed, smooth_coat, rough_coat, "
                          "diffuse_transmission");
}

std::optional<std::string> material_for(const Node& primitive, const std::optional<Color>& emission,
                                        Context& context) {
  return material_for_value(primitive.optional("bsdf"), primitive.pointer(), emission, context);
}

std::optional<std::string> material_for_value(const std::optional<Node>& ref,
                                              const std::string& owner,
                                              const std::optional<Color>& emission,
                                              Context& context) {
  const std::string index = owner.substr(owner.rfind('/') + 1);
  std::string key, name;
  std::optional<Node> bsdf;
  if (ref) {
    if (ref->json().is_string()) {
      const std::string wanted = ref->string();
      const auto it = context.named_bsdfs.find(wanted);
      if (it == context.named_bsdfs.end())
        ref->fail("unknown bsdf '" + wanted + "'; " +
                  scene_json::did_you_mean(wanted, context.bsdf_names) + "defined bsdfs: " +
                  (context.bsdf_names.empty() ? std::string("none")
                                              : scene_json::join(context.bsdf_names)));
      bsdf = it->second;
      key = "bsdf:" + wanted;
      name = wanted.empty() ? "bsdf" : wanted;
    } else {
      bsdf = *ref;
      key = ref->pointer();
      name = "primitive" + index;
      if (ref->pointer() != owner + "/bsdf")  // an element of a mesh's bsdf array
        name += "_" + ref->pointer().substr(ref->pointer().rfind('/') + 1);
    }
  } else {
    key = "default";
    name = "tungsten_default";  // Primitive::_defaultBsdf: Lambert, albedo 1 (Primitive.cpp)
  }
  if (emission) {
    key += "|emission:" + owner;
    name += "_emitter" + index;
  }
  if (const auto it = context.materials_made.find(key); it != context.materials_made.end())
    return it->second;

  std::optional<Json> material =
      bsdf ? convert_bsdf(*bsdf, context)
           : std::optional<Json>(Json{{"type", "diffuse"}, {"albedo", json_vec3(Vec3(1.0))}});
  if (!material) return std::nullopt;
  if (emission) (*material)["emission"] = json_vec3(*emission);
  const std::string base = name;
  for (int n = 2; context.material_names.count(name); ++n) name = fmt::format("{}_{}", base, n);
  context.material_names.insert(name);
  context.materials_made[key] = name;
  context.out.document["materials"][name] = std::move(*material);
  return name;
}

}  // namespace candela::tungsten
