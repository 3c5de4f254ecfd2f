#include "candela/gl/viewer/scene_edits.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "candela/core/error.h"
#include "candela/core/overloaded.h"
#include "candela/materials/opengl_coefficients.h"
#include "candela/scene/json_reader.h"

namespace candela {

namespace fs = std::filesystem;
using scene_json::Json;
using scene_json::parse_json;

void rotate_light_about_y(Light& light, const Vec3& centre, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  // Counter-clockwise seen from +y (right-handed rotation about +y).
  const auto turn = [&](const Vec3& v) { return Vec3(c * v.x + s * v.z, v.y, -s * v.x + c * v.z); };
  std::visit(Overloaded{[&](PointLight& p) { p.position = centre + turn(p.position - centre); },
                        [&](SpotLight& p) {
                          p.position = centre + turn(p.position - centre);
                          p.direction = turn(p.direction);
                        },
                        [&](DirectionalLight& d) { d.direction = turn(d.direction); },
                        [](EnvironmentLight&) {}},
             light);
}

bool editable_phong(const Material& material, PhongMaterial* out) {
  if (const auto* p = std::get_if<PhongMaterial>(&material.model)) {
    if (p->ambient.textured() || p->diffuse.textured() || p->specular.textured()) return false;
    *out = *p;
    return true;
  }
  if (const auto* d = std::get_if<DiffuseMaterial>(&material.model); d && d->albedo.textured())
    return false;
  if (const auto* r = std::get_if<RoughMaterial>(&material.model); r && r->base.textured())
    return false;
  Scene none;
  const OpenGLCoefficients k = opengl_coefficients(material, none, Vec2(0.0), true);
  out->ambient = k.ambient;
  out->diffuse = k.diffuse;
  out->specular = k.specular;
  out->shininess = k.shininess;
  return true;
}

namespace {

Json vec(const Vec3& v) {
  return Json::array({v.x, v.y, v.z});
}

Json light_json(const Light& light, Json j) {
  std::visit(Overloaded{[&](const PointLight& p) {
                          j["position"] = vec(p.position);
                          j["intensity"] = vec(p.intensity);
                          j["ambient"] = vec(p.ambient);
                          j["specular"] = vec(p.specular);
                          j["attenuation"] = vec(p.attenuation);
                        },
                        [&](const SpotLight& p) {
                          j["position"] = vec(p.position);
                          j["direction"] = vec(p.direction);
                          j["intensity"] = vec(p.intensity);
                          j["ambient"] = vec(p.ambient);
                          j["specular"] = vec(p.specular);
                          j["attenuation"] = vec(p.attenuation);
                          j["cutoff"] = p.cutoff_deg;
                          j["exponent"] = p.exponent;
                        },
                        [&](const DirectionalLight& d) {
                          j["direction"] = vec(d.direction);
                          j["intensity"] = vec(d.intensity);
                          j["ambient"] = vec(d.ambient);
                          j["specular"] = vec(d.specular);
                        },
                        [](const EnvironmentLight&) {}},
             light);
  return j;
}

// Relative "file" values anywhere in the document, rewritten from `from` to `to`.
void rebase_files(Json& j, const fs::path& from, const fs::path& to) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (it.key() == "file" && it->is_string()) {
        const fs::path p = it->get<std::string>();
        if (p.is_relative()) *it = fs::relative(fs::absolute(from / p), fs::absolute(to)).string();
      } else {
        rebase_files(*it, from, to);
      }
    }
  } else if (j.is_array()) {
    for (Json& e : j) rebase_files(e, from, to);
  }
}

}  // namespace

void save_edited_scene(const Scene& scene, const std::string& json_path) {
  std::ifstream in(scene.path);
  if (!in) throw InputError(fmt::format("save: cannot read the scene file '{}'", scene.path));
  std::stringstream text;
  text << in.rdbuf();
  Json doc = parse_json(text.str(), scene.path);

  const CameraDesc& c = scene.camera;
  doc["camera"]["position"] = vec(c.position);
  doc["camera"]["look_at"] = vec(c.look_at);
  doc["camera"]["up"] = vec(c.up);
  if (c.type == CameraDesc::Type::kPerspective) doc["camera"]["fov"] = c.fov_deg;
  // The file's lights are scene.lights in the same order (scene/scene_json_lights.cpp).
  for (size_t i = 0; i < scene.lights.size() && i < doc["lights"].size(); ++i)
    doc["lights"][i] = light_json(scene.lights[i], doc["lights"][i]);
  for (const Material& m : scene.materials) {
    const auto* p = std::get_if<PhongMaterial>(&m.model);
    if (!p || !doc["materials"].contains(m.name)) continue;
    Json& j = doc["materials"][m.name];
    if (j.value("type", "") != "phong") {
      // A material the viewer turned into phong: keep only what phong and emission mean.
      Json phong = {{"type", "phong"}};
      for (const char* key : {"emission", "two_sided"})
        if (j.contains(key)) phong[key] = j[key];
      j = phong;
    }
    if (!p->ambient.textured()) j["ambient"] = vec(p->ambient.value);
    if (!p->diffuse.textured()) j["diffuse"] = vec(p->diffuse.value);
    if (!p->specular.textured()) j["specular"] = vec(p->specular.value);
    j["shininess"] = p->shininess;
  }
  const fs::path from = fs::path(scene.path).parent_path();
  const fs::path to = fs::absolute(fs::path(json_path)).parent_path();
  rebase_files(doc, from.empty() ? fs::path(".") : from, to);

  std::ofstream out(json_path);
  out << doc.dump(2) << "\n";
  if (!out) throw InputError(fmt::format("save: cannot write '{}'", json_path));
}

}  // namespace candela
