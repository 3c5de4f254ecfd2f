// libFuzzer target: PLY meshes (scene/importers/ply_reader.h), as a shape of a small scene.
#include <cstddef>
#include <cstdint>

#include "fuzz_mesh.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  candela::fuzz::init();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return candela::fuzz::fuzz_mesh_file("ply", candela::fuzz::write_temp("fuzz.ply", data, size));
}
