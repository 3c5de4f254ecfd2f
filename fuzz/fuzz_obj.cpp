// libFuzzer target: OBJ and MTL (scene/importers/obj_importer.h). The input is the OBJ file up to
// a line "#MTL" and the MTL file after it (fuzz.mtl; the seeds say "mtllib fuzz.mtl").
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_mesh.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  candela::fuzz::init();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const size_t split = text.find("\n#MTL\n");
  const std::string obj = split == std::string::npos ? text : text.substr(0, split + 1);
  const std::string mtl = split == std::string::npos ? std::string() : text.substr(split + 6);
  candela::fuzz::write_temp("fuzz.mtl", mtl);
  return candela::fuzz::fuzz_mesh_file("obj", candela::fuzz::write_temp("fuzz.obj", obj));
}
