#include "candela/scene/convert_scene.h"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "candela/core/error.h"
#include "candela/scene/importers/ply_writer.h"
#include "candela/scene/load_scene.h"

namespace candela {

namespace fs = std::filesystem;

namespace {

// A file name for an in-memory mesh that is unique within the meshes folder.
std::string unique_mesh_name(const std::string& key, std::set<std::string>& taken) {
  std::string stem = fs::path(key).stem().string();
  if (stem.empty()) stem = "mesh";
  for (char& c : stem)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) c = '_';
  std::string name = stem + ".ply";
  for (int i = 2; taken.count(name); ++i) name = fmt::format("{}_{}.ply", stem, i);
  taken.insert(name);
  return name;
}

// Every "file" string: an in-memory mesh's new file, else the file relative to `folder`.
void rewrite_files(scene_json::Json& value, const std::map<std::string, std::string>& written,
                   const fs::path& folder) {
  if (value.is_object()) {
    for (auto it = value.begin(); it != value.end(); ++it) {
      if (it.key() == "file" && it.value().is_string()) {
        const std::string file = it.value().get<std::string>();
        const auto w = written.find(file);
        const fs::path target = w != written.end() ? fs::path(w->second) : fs::path(file);
        std::error_code error;
        const fs::path relative = fs::relative(target, folder, error);
        it.value() = (error || relative.empty() ? target : relative).generic_string();
      } else {
        rewrite_files(it.value(), written, folder);
      }
    }
  } else if (value.is_array()) {
    for (auto& element : value) rewrite_files(element, written, folder);
  }
}

bool is_flat_array(const scene_json::Json& value) {
  if (!value.is_array()) return false;
  for (const auto& element : value)
    if (element.is_structured()) return false;
  return true;
}

// JSON for people: objects one key per line, arrays of numbers (and arrays of such arrays, e.g.
// vertex lists and matrices) on one line. Scalars are written by nlohmann::json, whose numbers
// read back as the same double (the shortest representation that round-trips, Grisu2).
void write_json(std::string& out, const scene_json::Json& value, int indent) {
  const std::string pad(static_cast<size_t>(indent) * 2, ' ');
  if (value.is_object() && !value.empty()) {
    out += "{\n";
    size_t i = 0;
    for (auto it = value.begin(); it != value.end(); ++it, ++i) {
      out += pad + "  " + scene_json::Json(it.key()).dump() + ": ";
      write_json(out, it.value(), indent + 1);
      out += i + 1 < value.size() ? ",\n" : "\n";
    }
    out += pad + "}";
  } else if (value.is_array() && !value.empty() && !is_flat_array(value)) {
    bool rows = true;  // an array of flat arrays: one row per line
    for (const auto& element : value) rows = rows && is_flat_array(element);
    out += "[\n";
    for (size_t i = 0; i < value.size(); ++i) {
      out += pad + "  ";
      if (rows)
        out += value[i].dump();
      else
        write_json(out, value[i], indent + 1);
      out += i + 1 < value.size() ? ",\n" : "\n";
    }
    out += pad + "]";
  } else {
    out += value.dump();
  }
}

}  // namespace

ConvertResult convert_scene(const std::string& in, const std::string& out) {
  ImportedScene imported = import_scene(in);
  ConvertResult result;
  result.format = imported.format;
  result.notes = imported.notes;

  const fs::path out_path = fs::absolute(fs::path(out)).lexically_normal();
  const fs::path folder = out_path.parent_path();
  const fs::path mesh_folder = folder / (out_path.stem().string() + "_meshes");
  std::map<std::string, std::string> written;  // in-memory key -> PLY path
  if (!imported.meshes.empty()) {
    std::error_code error;
    fs::create_directories(mesh_folder, error);
    if (error)
      throw InputError(
          fmt::format("{}: cannot create folder: {}", mesh_folder.string(), error.message()));
    std::set<std::string> taken;
    for (const auto& [key, mesh] : imported.meshes) {
      const std::string file = (mesh_folder / unique_mesh_name(key, taken)).string();
      write_ply(file, mesh);
      written[key] = file;
      result.meshes.push_back(file);
    }
  }
  rewrite_files(imported.document, written, folder);

  std::ofstream stream(out_path, std::ios::binary);
  if (!stream) throw InputError(fmt::format("{}: cannot write: {}", out, std::strerror(errno)));
  std::string text;
  write_json(text, imported.document, 0);
  stream << text << '\n';
  if (!stream) throw InputError(fmt::format("{}: cannot write: {}", out, std::strerror(errno)));
  return result;
}

}  // namespace candela
