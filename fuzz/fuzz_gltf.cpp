// libFuzzer target: glTF 2.0 (scene/importers/gltf_importer.h), as a shape of a small scene:
// an input starting with '{' is a .gltf (JSON, buffers as data: URIs), anything else a .glb.
#include <cstddef>
#include <cstdint>

#include "fuzz_mesh.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  candela::fuzz::init();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const bool json = size > 0 && data[0] == '{';
  return candela::fuzz::fuzz_mesh_file(
      "gltf", candela::fuzz::write_temp(json ? "fuzz.gltf" : "fuzz.glb", data, size));
}
