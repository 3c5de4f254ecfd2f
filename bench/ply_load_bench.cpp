// Loading a 1M-triangle binary PLY (issue 14: "a 1M-triangle PLY loads in under 2 s"): a grid of
// 709 x 709 vertices with normals and uvs (1,002,528 triangles, 502,681 vertices, 29 MB), written
// once with write_ply (scene/importers/ply_writer.h) to the temp folder.
//   PlyRead1M   read_ply alone; counters: assimp_s (assimp's ReadFileFromMemory, the library's own
//               time), candela_s (reading the file, checking its size, converting the aiMesh).
//   PlyShape1M  the whole `ply` shape through the scene loader (read_ply + index checks, unit
//               normals, zero-area check): what `candela render` pays.
// Single-threaded; wall-clock seconds per iteration.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "candela/scene/importers/ply_reader.h"
#include "candela/scene/importers/ply_writer.h"
#include "candela/scene/scene_json.h"

namespace candela::bench {

namespace {

constexpr int kGrid = 709;  // vertices per side: 2 * 708^2 = 1,002,528 triangles

const std::string& million_triangle_ply() {
  static const std::string path = [] {
    const std::string p =
        (std::filesystem::temp_directory_path() / "candela_bench_1m_triangles.ply").string();
    TriangleMeshShape mesh;
    for (int y = 0; y < kGrid; ++y)
      for (int x = 0; x < kGrid; ++x) {
        const double u = static_cast<float>(x / (kGrid - 1.0));
        const double v = static_cast<float>(y / (kGrid - 1.0));
        mesh.positions.emplace_back(u, v, static_cast<float>(0.05 * std::sin(20 * u) * v));
        mesh.normals.emplace_back(0.0, 0.0, 1.0);
        mesh.uvs.emplace_back(u, v);
      }
    for (int y = 0; y + 1 < kGrid; ++y)
      for (int x = 0; x + 1 < kGrid; ++x) {
        const int i = y * kGrid + x;
        mesh.triangles.emplace_back(i, i + 1, i + kGrid + 1);
        mesh.triangles.emplace_back(i, i + kGrid + 1, i + kGrid);
      }
    write_ply(p, mesh);
    return p;
  }();
  return path;
}

void PlyRead1M(benchmark::State& state) {
  const std::string& path = million_triangle_ply();
  double assimp = 0.0, candela = 0.0;
  std::size_t triangles = 0;
  for (auto _ : state) {
    const PlyMesh ply = read_ply(path);
    assimp += ply.times.assimp;
    candela += ply.times.read_file + ply.times.check_body + ply.times.convert;
    triangles = ply.mesh.triangles.size();
    benchmark::DoNotOptimize(ply.mesh.positions.data());
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["assimp_s"] = assimp / n;
  state.counters["candela_s"] = candela / n;
  state.counters["triangles"] = static_cast<double>(triangles);
  state.counters["file_MB"] = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
}
BENCHMARK(PlyRead1M)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

void PlyShape1M(benchmark::State& state) {
  const std::string scene = R"({"camera": {"position": [0.5, 0.5, 2], "look_at": [0.5, 0.5, 0]},
      "materials": {"m": {"type": "diffuse"}},
      "shapes": [{"type": "ply", "file": ")" +
                            million_triangle_ply() + R"(", "material": "m"}]})";
  for (auto _ : state) {
    const Scene s = load_scene_from_string(scene, "bench.json");
    benchmark::DoNotOptimize(s.shapes.data());
  }
}
BENCHMARK(PlyShape1M)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

}  // namespace

}  // namespace candela::bench
