// candela convert IN OUT.json (DESIGN.md section 6; src/candela/scene/convert_scene.h).
#include <fmt/format.h>

#include <cstdio>

#include "candela/scene/convert_scene.h"
#include "commands.h"

namespace candela::cli {

void add_convert_command(CLI::App& app, ConvertOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "convert",
      "write any scene (pbrt-v4 .pbrt, Mitsuba 3 .xml, Tungsten .json, candela .json) as a "
      "candela scene, meshes as PLY beside it; lists what could not be mapped exactly");
  cmd->add_option("input", o.input, "scene file in any supported format")->required();
  cmd->add_option("output", o.output, "candela scene file to write (.json)")->required();
}

int run_convert(const ConvertOptions& o) {
  const ConvertResult r = convert_scene(o.input, o.output);
  std::printf("%s",
              fmt::format("converted {} ({}) -> {}: {} mesh file{} written\n", o.input, r.format,
                          o.output, r.meshes.size(), r.meshes.size() == 1 ? "" : "s")
                  .c_str());
  if (r.notes.empty()) {
    std::printf("everything was mapped exactly\n");
  } else {
    std::printf("%s", fmt::format("not mapped exactly ({}):\n", r.notes.size()).c_str());
    for (const std::string& note : r.notes) std::printf("  %s\n", note.c_str());
  }
  return 0;
}

}  // namespace candela::cli
