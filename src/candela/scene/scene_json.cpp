// Scene file -> Scene (DESIGN.md section 2). This file reads the document and its top-level
// "camera", "render" and "ambient"; scene_json_{materials,lights,shapes}.cpp read the rest.
#include "candela/scene/scene_json.h"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "candela/core/error.h"
#include "candela/scene/scene_json_parts.h"
#include "candela/scene/scene_limits.h"

namespace candela {

namespace {

using scene_json::at_least;
using scene_json::greater_than;
using scene_json::Json;
using scene_json::Node;

constexpr int64_t kMaxResolution = 65536;

// ---------------------------------------------------------------------------------------------
// camera
void read_camera(const Node& node, CameraDesc& camera) {
  node.expect_object();
  const std::string type =
      node.has("type") ? node.child("type").choice({"perspective", "orthographic"}, "camera type")
                       : "perspective";
  const bool ortho = type == "orthographic";
  std::vector<std::string> keys = {"type", "position", "look_at", "up", "resolution"};
  if (ortho)
    keys.insert(keys.end(), {"height"});
  else
    keys.insert(keys.end(), {"fov", "lens_radius", "focus_distance"});
  node.check_keys(keys);

  camera.type = ortho ? CameraDesc::Type::kOrthographic : CameraDesc::Type::kPerspective;
  camera.position = node.required("position").vec3();
  const Node look_at = node.required("look_at");
  camera.look_at = look_at.vec3();
  camera.up = node.vec3_or("up", camera.up);
  const Vec3 view = camera.look_at - camera.position;
  if (!(glm::length(view) > 0.0))
    look_at.fail_expected("a point different from the camera's position");
  // |up x view| = |up| |view| sin(angle); below 1e-6 rad the camera basis is undefined.
  if (!(glm::length(glm::cross(camera.up, view)) >
        1e-6 * glm::length(camera.up) * glm::length(view))) {
    if (!node.has("up"))
      node.fail(
          "the default up [0, 1, 0] is parallel to the view direction (look_at - position); "
          "give an \"up\"");
    node.child("up").fail_expected(
        "a non-zero up direction that is not parallel to the view direction (look_at - position)");
  }
  if (ortho) {
    camera.ortho_height = node.number_or("height", camera.ortho_height, greater_than(0.0));
  } else {
    camera.fov_deg = node.number_or("fov", camera.fov_deg, scene_json::open(0.0, 180.0));
    camera.lens_radius = node.number_or("lens_radius", camera.lens_radius, at_least(0.0));
    camera.focus_distance =
        node.number_or("focus_distance", camera.focus_distance, greater_than(0.0));
  }
  if (const auto resolution = node.optional("resolution")) {
    const char* expected = "an array of 2 integers [width, height]";
    if (!resolution->json().is_array()) resolution->fail_expected(expected);
    if (resolution->json().size() != 2)
      resolution->fail(
          fmt::format("expected {}, found an array of {}", expected, resolution->json().size()));
    camera.width = static_cast<int>(resolution->at(0).integer(1, kMaxResolution));
    camera.height = static_cast<int>(resolution->at(1).integer(1, kMaxResolution));
  }
}

// ---------------------------------------------------------------------------------------------
// render
// bool -> bool, number -> double, string -> string; nothing else is a setting value.
// Converts a scalar JSON value; false for arrays, objects and null. (An out parameter rather
// than std::optional<SettingValue>, on which GCC 12 with -fsanitize warns maybe-uninitialized.)
bool to_setting(const Json& v, SettingValue* out) {
  if (v.is_boolean())
    *out = v.get<bool>();
  else if (v.is_number())
    *out = v.get<double>();
  else if (v.is_string())
    *out = v.get<std::string>();
  else
    return false;
  return true;
}

// A render.NAME object, kept as given: the loader does not know the integrators, so the render
// job checks it against NAME's schema (job/settings_check.h). Its scalar values go into
// per_integrator as well, where the setting_* readers find them.
void read_integrator_settings(const Node& node, const std::string& name, RenderSettings& render) {
  GivenIntegratorSettings given;
  given.name = name;
  given.pointer = node.pointer();
  given.is_object = node.json().is_object();
  if (!given.is_object) {
    given.text = scene_json::found_text(node.json());
  } else {
    IntegratorSettings& values = render.per_integrator[name];
    for (const std::string& key : node.keys()) {
      const Node value = node.child(key);
      GivenSetting setting;
      setting.key = key;
      setting.pointer = value.pointer();
      setting.text = scene_json::found_text(value.json());
      setting.scalar = to_setting(value.json(), &setting.value);
      if (setting.scalar) {
        values.values[key] = setting.value;
        values.pointers[key] = setting.pointer;
      }
      given.settings.push_back(std::move(setting));
    }
  }
  render.given_settings.push_back(std::move(given));
}

void read_render(const Node& node, RenderSettings& render) {
  node.expect_object();
  const std::vector<std::string>& common = common_render_keys();
  for (const std::string& key : node.keys())
    if (std::find(common.begin(), common.end(), key) == common.end())
      read_integrator_settings(node.child(key), key, render);
  if (const auto integrator = node.optional("integrator")) {
    render.integrator = integrator->nonempty_string();  // the name is checked when rendering
    render.integrator_pointer = integrator->pointer();
  }
  if (const auto spp = node.optional("spp"))
    render.spp = static_cast<int>(spp->integer(1, std::numeric_limits<int>::max()));
  if (const auto time = node.optional("time"))
    render.time_budget_s = time->number(greater_than(0.0));
  if (const auto depth = node.optional("max_depth"))
    render.max_depth = static_cast<int>(depth->integer(-1, std::numeric_limits<int>::max()));
  if (const auto seed = node.optional("seed"))
    render.seed = static_cast<uint64_t>(seed->integer(0));
  if (const auto accel = node.optional("accel"))
    render.accel = accel->choice(accel_names(), "acceleration structure");
}

std::string read_file(const std::string& path) {
  limits::check_input_file(path, "scene file");  // before reading: /dev/zero never ends
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(fmt::format("{}: cannot open scene file: {}", path, std::strerror(errno)));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(fmt::format("{}: cannot read scene file", path));
  return text.str();
}

}  // namespace

const std::vector<std::string>& common_render_keys() {
  static const std::vector<std::string> keys = {"integrator", "spp",  "time",
                                                "max_depth",  "seed", "accel"};
  return keys;
}

const std::vector<std::string>& accel_names() {
  static const std::vector<std::string> names = {"embree", "bvh", "kdtree", "grid", "brute"};
  return names;
}

std::string read_scene_text(const std::string& path) {
  return read_file(path);
}

Scene load_scene_from_string(const std::string& json_text, const std::string& path) {
  return load_scene_document(scene_json::parse_json(json_text, path), path, nullptr);
}

Scene load_scene_document(const Json& document, const std::string& path, const MeshTable* meshes) {
  scene_json::FileContext context;
  context.file = path;
  context.folder = std::filesystem::absolute(std::filesystem::path(path)).parent_path();
  context.meshes = meshes;
  std::optional<CameraDesc> gltf_camera;  // the first camera of a gltf shape's file
  context.gltf_camera = &gltf_camera;
  const Node root(document, "", context);
  if (!document.is_object()) root.fail_expected("a JSON object at the top level");
  root.check_keys({"camera", "render", "ambient", "fog", "materials", "lights", "objects", "shapes",
                   "media", "medium"});

  Scene scene;
  scene.path = path;
  // "camera" may be left out when a gltf shape's file has one (DESIGN.md section 6).
  if (root.has("camera")) read_camera(root.child("camera"), scene.camera);
  if (const auto render = root.optional("render")) read_render(*render, scene.render);
  scene.ambient = root.colour_or("ambient", scene.ambient);
  if (const auto fog = root.optional("fog")) scene_json::read_fog(*fog, scene);
  if (const auto materials = root.optional("materials"))
    scene_json::read_materials(*materials, scene);
  if (const auto media = root.optional("media")) scene_json::read_media(*media, scene);
  if (const auto medium = root.optional("medium"))
    scene.medium = scene_json::find_medium(*medium, scene);
  const int file_material_count = static_cast<int>(scene.materials.size());
  if (const auto lights = root.optional("lights")) scene_json::read_lights(*lights, scene);
  const std::size_t file_light_count = scene.lights.size();
  if (const auto objects = root.optional("objects"))
    scene_json::read_objects(*objects, scene, file_material_count);
  if (const auto shapes = root.optional("shapes"))
    scene_json::read_shapes(*shapes, scene, file_material_count);
  if (!root.has("camera")) {
    if (!gltf_camera) root.required("camera");  // the error: missing required key 'camera'
    scene.camera = *gltf_camera;
  }
  if (scene.shapes.empty() && scene.instances.empty())
    throw InputError(fmt::format("{}: scene has no shapes (add some under \"shapes\")", path));
  limits::check_scene_magnitudes(scene, static_cast<std::size_t>(file_material_count),
                                 file_light_count);
  return scene;
}

}  // namespace candela
