#include "candela/integrators/ray_tree.h"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

namespace candela {

const char* ray_kind_name(RayTreeNode::Kind kind) {
  switch (kind) {
    case RayTreeNode::Kind::kPrimary:
      return "primary";
    case RayTreeNode::Kind::kReflected:
      return "reflected";
    case RayTreeNode::Kind::kRefracted:
      return "refracted";
  }
  return "?";
}

namespace {

std::string vec(const Vec3& v) {
  return fmt::format("({:.6g}, {:.6g}, {:.6g})", v.x, v.y, v.z);
}

std::string light_name(int id, const LocalShader& shader) {
  if (id >= 0) {
    const LocalLight& l = shader.lights()[id];
    const char* kind = l.kind == LocalLight::Kind::kDirectional ? "directional"
                       : l.kind == LocalLight::Kind::kSpot      ? "spot"
                                                                : "point";
    return l.emitter_shape >= 0 ? fmt::format("light {} (emitter of shape {})", id, l.emitter_shape)
                                : fmt::format("light {} ({})", id, kind);
  }
  return fmt::format("area sample of emitter shape {}", shader.emitters()[-1 - id].shape);
}

void text(const RayTreeNode& n, const LocalShader& shader, std::string& out) {
  const std::string pad(2 * n.depth, ' ');
  out += fmt::format("{}{} ray from {} dir {}, weight {}\n", pad, ray_kind_name(n.kind),
                     vec(n.origin), vec(n.direction), vec(n.weight));
  if (!n.hit) {
    out += fmt::format("{}  miss: background {}\n", pad, vec(n.local));
  } else {
    out += fmt::format("{}  hit {} material '{}' at {} ({} side)\n", pad, n.shape_label, n.material,
                       vec(n.point), n.front_face ? "front" : "back");
    out += fmt::format("{}  local term {}\n", pad, vec(n.local));
    for (const ShadowRayRecord& s : n.shadows)
      out += fmt::format("{}  shadow ray to {} at {}: {}\n", pad, light_name(s.light, shader),
                         vec(s.target), s.blocked ? "blocked" : "clear");
    if (n.fresnel >= 0.0)
      out += fmt::format("{}  Fresnel F = {:.6g}{}, k_r = {}, k_t = {}\n", pad, n.fresnel,
                         n.total_internal_reflection ? " (total internal reflection)" : "",
                         vec(n.k_r), vec(n.k_t));
    else if (n.k_r != Color(0.0))
      out += fmt::format("{}  k_r = {}\n", pad, vec(n.k_r));
  }
  if (n.transmittance != Color(1.0))
    out += fmt::format("{}  transmittance along the ray {}\n", pad, vec(n.transmittance));
  if (n.fog >= 0.0) out += fmt::format("{}  fog factor along the ray {:.6g}\n", pad, n.fog);
  if (!n.pruned.empty()) out += fmt::format("{}  children not traced: {}\n", pad, n.pruned);
  for (const auto& c : n.children) text(*c, shader, out);
  out += fmt::format("{}  = radiance {}\n", pad, vec(n.radiance));
}

nlohmann::json js(const Vec3& v) {
  return nlohmann::json::array({v.x, v.y, v.z});
}

nlohmann::json to_json(const RayTreeNode& n, const LocalShader& shader) {
  nlohmann::json j;
  j["kind"] = ray_kind_name(n.kind);
  j["depth"] = n.depth;
  j["origin"] = js(n.origin);
  j["direction"] = js(n.direction);
  j["weight"] = js(n.weight);
  j["hit"] = n.hit;
  if (n.hit) {
    j["point"] = js(n.point);
    j["shape"] = n.shape;
    j["shape_label"] = n.shape_label;
    j["material"] = n.material;
    j["front_face"] = n.front_face;
    j["local"] = js(n.local);
    j["k_r"] = js(n.k_r);
    j["k_t"] = js(n.k_t);
    if (n.fresnel >= 0.0) {
      j["fresnel"] = n.fresnel;
      j["total_internal_reflection"] = n.total_internal_reflection;
    }
    auto& shadows = j["shadow_rays"] = nlohmann::json::array();
    for (const ShadowRayRecord& s : n.shadows)
      shadows.push_back({{"light", light_name(s.light, shader)},
                         {"target", js(s.target)},
                         {"blocked", s.blocked}});
  } else {
    j["background"] = js(n.local);
  }
  j["transmittance"] = js(n.transmittance);
  if (n.fog >= 0.0) j["fog"] = n.fog;
  if (!n.pruned.empty()) j["pruned"] = n.pruned;
  auto& children = j["children"] = nlohmann::json::array();
  for (const auto& c : n.children) children.push_back(to_json(*c, shader));
  j["radiance"] = js(n.radiance);
  return j;
}

}  // namespace

std::string ray_tree_text(const RayTreeNode& root, const LocalShader& shader) {
  std::string out;
  text(root, shader, out);
  return out;
}

std::string ray_tree_json(const RayTreeNode& root, const LocalShader& shader) {
  return to_json(root, shader).dump(2) + "\n";
}

}  // namespace candela
