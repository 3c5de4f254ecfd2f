#include "candela/scene/importers/pbrt/context.h"

#include <fmt/format.h>

#include <filesystem>

#include "candela/core/error.h"

namespace candela::pbrt {

void Context::note(const std::string& where, const std::string& construct,
                   const std::string& what) {
  add_import_note(*out, where + ": " + construct + ": " + what);
}

void Context::report_unused(const ParamList& params, const std::string& construct) {
  for (const Param& p : params.all())
    if (!p.used)
      note(params.where(p), construct,
           "parameter \"" + p.type + " " + p.name + "\" is not used by candela");
}

Mat4 Context::to_candela(const Mat4& m) const {
  if (!mirror) return m;
  Mat4 f(1.0);
  f[0][0] = -1.0;
  return f * m;
}

Vec3 Context::point_to_candela(const Vec3& p) const {
  return mirror ? Vec3(-p.x, p.y, p.z) : p;
}
Vec3 Context::vector_to_candela(const Vec3& v) const {
  return point_to_candela(v);
}

std::string Context::resolve(const std::string& name, const std::string& where,
                             const std::string& construct) const {
  namespace fs = std::filesystem;
  const fs::path p(name);
  if (name.empty())
    throw InputError(where + ": " + construct + ": expected a file name, found \"\"");
  if (p.is_absolute()) {
    if (!fs::exists(p))
      throw InputError(where + ": " + construct + ": file '" + name + "' not found");
    return p.lexically_normal().string();
  }
  const fs::path main = (fs::path(main_dir) / p).lexically_normal();
  if (fs::exists(main)) return main.string();
  const fs::path local =
      (fs::absolute(fs::path(tokens.path())).parent_path() / p).lexically_normal();
  if (fs::exists(local)) return local.string();
  throw InputError(where + ": " + construct + ": file '" + name + "' not found (resolved to " +
                   main.string() + ")");
}

Json& Context::shape_list() {
  if (object) return document()["objects"][*object];
  return document()["shapes"];
}

std::string Context::current_material() {
  if (!gs.material.empty()) return gs.material;
  // pbrt-v4 scene.cpp: the graphics state starts with a "diffuse" material of reflectance 0.5.
  const std::string name = "pbrt-default-diffuse";
  if (!default_material_made) {
    document()["materials"][name] = {{"type", "diffuse"}, {"albedo", {0.5, 0.5, 0.5}}};
    default_material_made = true;
  }
  return name;
}

Json matrix_json(const Mat4& m) {
  Json rows = Json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({m[0][r], m[1][r], m[2][r], m[3][r]});
  return {{"matrix", rows}};
}

std::string num(double v) {
  return fmt::format("{:.6g}", v);
}

Json vec3_json(const Vec3& v) {
  return {v.x, v.y, v.z};
}

}  // namespace candela::pbrt
