// "lights" of DESIGN.md section 2: point, spot, directional, environment. Area lights are not
// here: they are shapes whose material has an emission.
#include <fmt/format.h>

#include <filesystem>

#include "candela/scene/scene_json_parts.h"

namespace candela::scene_json {

namespace {

const std::vector<std::string> kLightTypes = {"point", "spot", "directional", "environment"};

std::vector<std::string> light_keys(const std::string& type) {
  if (type == "point")
    return {"type", "position", "intensity", "ambient", "specular", "attenuation"};
  if (type == "spot")
    return {"type",     "position",    "direction", "intensity", "ambient",
            "specular", "attenuation", "cutoff",    "exponent"};
  if (type == "directional") return {"type", "direction", "intensity", "ambient", "specular"};
  return {"type", "radiance", "file"};
}

// A direction that must not be zero; returned unit length.
Vec3 read_direction(const Node& node) {
  const Vec3 d = node.vec3();
  if (!(glm::length(d) > 0.0)) node.fail_expected("a non-zero direction");
  return glm::normalize(d);
}

// f(d) = 1 / (a + b d + c d^2): each coefficient >= 0 and not all zero, else f is infinite.
Vec3 read_attenuation(const Node& light, const Vec3& fallback) {
  const std::optional<Node> node = light.optional("attenuation");
  if (!node) return fallback;
  const Vec3 abc = node->vec3(at_least(0.0));
  if (abc == Vec3(0.0))
    node->fail_expected("[a, b, c] not all 0 (attenuation 1/(a + b d + c d^2))");
  return abc;
}

// OpenGL 2.1 section 2.14.1: GL_SPOT_CUTOFF is in [0, 90] or the special value 180.
double read_cutoff(const Node& light, double fallback) {
  const std::optional<Node> node = light.optional("cutoff");
  if (!node) return fallback;
  const double v = node->number();
  if (!(v >= 0.0 && v <= 90.0) && v != 180.0)
    node->fail_expected("a number in [0, 90] or exactly 180 (no cone)");
  return v;
}

template <class L>
void read_colours(const Node& node, L& light) {
  light.intensity = node.colour_or("intensity", light.intensity);
  light.ambient = node.colour_or("ambient", light.ambient);
  light.specular = node.colour_or("specular", light.intensity);  // default = intensity
}

Light read_light(const Node& node, const std::string& type) {
  if (type == "point") {
    PointLight l;
    l.position = node.required("position").vec3();
    read_colours(node, l);
    l.attenuation = read_attenuation(node, l.attenuation);
    return l;
  }
  if (type == "spot") {
    SpotLight l;
    l.position = node.required("position").vec3();
    l.direction = read_direction(node.required("direction"));
    read_colours(node, l);
    l.attenuation = read_attenuation(node, l.attenuation);
    l.cutoff_deg = read_cutoff(node, l.cutoff_deg);
    l.exponent = node.number_or("exponent", l.exponent, at_least(0.0));
    return l;
  }
  if (type == "directional") {
    DirectionalLight l;
    l.direction = read_direction(node.required("direction"));
    read_colours(node, l);
    return l;
  }
  EnvironmentLight l;  // "environment": the type was checked against kLightTypes
  l.radiance = node.colour_or("radiance", l.radiance);
  if (const std::optional<Node> file = node.optional("file")) {
    const std::string name = file->nonempty_string();
    l.file = resolve_path(node.context(), name);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(l.file, ec))
      file->fail(fmt::format("environment image '{}' not found (resolved to {})", name, l.file));
  }
  return l;
}

}  // namespace

void read_lights(const Node& node, Scene& scene) {
  const std::size_t count = node.expect_array("an array of lights");
  for (std::size_t i = 0; i < count; ++i) {
    const Node light = node.at(i);
    if (!light.json().is_object()) light.fail_expected("a light: an object with a \"type\"");
    if (!light.has("type"))
      light.fail(fmt::format("missing required key 'type'; valid types: {}", join(kLightTypes)));
    const std::string type = light.child("type").choice(kLightTypes, "light type");
    light.check_keys(light_keys(type));
    scene.lights.push_back(read_light(light, type));
  }
}

}  // namespace candela::scene_json
