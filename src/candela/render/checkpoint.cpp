#include "candela/render/checkpoint.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iterator>

#include <fmt/format.h>

#include "candela/core/error.h"
#include "candela/core/overloaded.h"

namespace candela {

namespace {

constexpr char kMagic[] = "candela-checkpoint 1\n";

uint64_t fnv1a(const std::string& bytes) {  // FNV-1a, 64 bit (Fowler, Noll, Vo)
  uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

std::string render_fingerprint(const Scene& scene) {
  std::string settings;
  if (const auto it = scene.render.per_integrator.find(scene.render.integrator);
      it != scene.render.per_integrator.end())
    for (const auto& [key, value] : it->second.values)
      settings += fmt::format(
          " {}={}", key,
          std::visit(Overloaded{[](bool b) { return std::string(b ? "true" : "false"); },
                                [](double d) { return fmt::format("{}", d); },
                                [](const std::string& s) { return s; }},
                     value));
  if (!scene.render.paths.empty()) settings += fmt::format(" paths='{}'", scene.render.paths);
  for (const auto& [name, expression] : scene.render.lpe_layers)
    settings += fmt::format(" lpe.{}='{}'", name, expression);
  return fmt::format("integrator={} seed={} max_depth={} resolution={}x{} scene={:016x}{}",
                     scene.render.integrator, scene.render.seed,
                     scene.render.max_depth ? std::to_string(*scene.render.max_depth) : "default",
                     scene.camera.width, scene.camera.height,
                     scene.path.empty() ? 0 : fnv1a(file_bytes(scene.path)), settings);
}

void write_checkpoint(const std::string& path, const Scene& scene, int spp, const Film& film) {
  // Streamed straight to a temporary file (a 1024x1024 film is 56 MiB: no copies in memory),
  // then renamed over `path`, so a reader never sees half a checkpoint.
  const std::string temp = fmt::format("{}.tmp{}", path, ::getpid());
  {
    std::ofstream file(temp, std::ios::binary | std::ios::trunc);
    file << kMagic << render_fingerprint(scene) << '\n' << spp << '\n';
    film.save(file);
    if (!file.flush()) {
      std::remove(temp.c_str());
      throw InputError(fmt::format("cannot write checkpoint '{}'", path));
    }
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    std::remove(temp.c_str());
    throw InputError(fmt::format("cannot write checkpoint '{}'", path));
  }
}

CheckpointInfo read_checkpoint(const std::string& path, const Scene& scene, Film& film) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("cannot read checkpoint '{}'", path));
  std::string magic(sizeof(kMagic) - 1, '\0');
  in.read(magic.data(), static_cast<std::streamsize>(magic.size()));
  if (magic != kMagic) throw InputError(fmt::format("'{}' is not a candela checkpoint", path));
  std::string fingerprint, spp_line;
  std::getline(in, fingerprint);
  std::getline(in, spp_line);
  const std::string expected = render_fingerprint(scene);
  if (fingerprint != expected)
    throw InputError(
        fmt::format("checkpoint '{}' is from a different render: it has [{}], this render is [{}]",
                    path, fingerprint, expected));
  CheckpointInfo info;
  try {
    info.spp = std::stoi(spp_line);
    film.load(in);
  } catch (const std::exception& e) {
    throw InputError(fmt::format("checkpoint '{}' is damaged: {}", path, e.what()));
  }
  info.samples = film.total_samples();
  return info;
}

}  // namespace candela
