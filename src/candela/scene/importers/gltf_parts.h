// The parts of the glTF importer (gltf_importer.cpp ties them together). Private to importers/.
#pragma once

#include <tiny_gltf.h>

#include <string>
#include <vector>

#include "candela/scene/importers/gltf_importer.h"

namespace candela::gltf {

// Accessor `index` as `count` x `components` doubles, row by row (glTF 2.0 specification,
// section 3.6.2 "Accessors"): any component type, normalized integers mapped to [0, 1] or
// [-1, 1] (section 3.11), byteStride and sparse substitution honoured, every byte checked to lie
// inside its buffer. `what` names the accessor's use in messages ("/meshes/0/primitives/1
// POSITION"). Throws InputError("<path>: <what>: ...").
std::vector<double> read_accessor(const tinygltf::Model& model, int index, int components,
                                  const std::string& path, const std::string& what);

// Appends the candela material for glTF material `index` (-1: the specification's default
// material) to out.materials, with its base colour texture, and returns its index there.
// `cache` maps glTF material index + 1 to the candela index already made.
int convert_material(const tinygltf::Model& model, int index, const std::string& path,
                     std::vector<int>& cache, GltfScene& out);

// A number member of an extension object of `extensions`, or `fallback`.
double extension_number(const tinygltf::ExtensionMap& extensions, const char* extension,
                        const char* member, double fallback);

}  // namespace candela::gltf
