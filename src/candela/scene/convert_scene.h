// `candela convert IN OUT.json` (DESIGN.md section 6): any scene file -> the equivalent scene in
// candela's JSON format. The document an importer made is written as it is, its in-memory meshes
// as binary PLY files of floats in a folder beside OUT (OUT's stem + "_meshes"), and every other
// file it names (OBJ, PLY, glTF, textures, environment maps) by a path relative to OUT's folder.
// Rendering OUT equals rendering IN bit for bit: the native loader reads the same numbers (JSON
// numbers are written so that they read back exactly; the meshes are floats already).
#pragma once

#include <string>
#include <vector>

namespace candela {

struct ConvertResult {
  std::string format;               // the format IN was read as ("pbrt-v4", ...)
  std::vector<std::string> meshes;  // PLY files written
  std::vector<std::string> notes;   // what could not be mapped exactly (the importer's notes)
};

// Throws InputError if IN cannot be read or converted, or OUT cannot be written.
ConvertResult convert_scene(const std::string& in, const std::string& out);

}  // namespace candela
