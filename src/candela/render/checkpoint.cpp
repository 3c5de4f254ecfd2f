#include "candela/render/checkpoint.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <streambuf>
#include <vector>

#include <fmt/format.h>

#include "candela/core/error.h"
#include "candela/core/overloaded.h"

namespace candela {

namespace {

// 2: with a checksum trailer (1 had none).
constexpr char kMagic[] = "candela-checkpoint 2\n";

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

namespace {

// The checksum trailer: "fnv1a-64 " and 16 hex digits of the FNV-1a hash of every byte before it
// (magic, fingerprint, budget, film), then '\n'. A flipped or missing byte anywhere is refused.
constexpr size_t kTrailerSize = 9 + 16 + 1;

void fnv1a_update(uint64_t* h, const char* bytes, size_t n) {
  uint64_t v = *h;
  for (size_t i = 0; i < n; ++i) {
    v ^= static_cast<unsigned char>(bytes[i]);
    v *= 0x100000001b3ULL;
  }
  *h = v;
}

// Forwards to `out`, hashing what passes (unbuffered: the film is written in large blocks).
class HashingBuffer : public std::streambuf {
 public:
  explicit HashingBuffer(std::streambuf* out) : out_(out) {}
  uint64_t hash() const { return hash_; }

 protected:
  int_type overflow(int_type c) override {
    if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
    const char ch = traits_type::to_char_type(c);
    return xsputn(&ch, 1) == 1 ? c : traits_type::eof();
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    fnv1a_update(&hash_, s, static_cast<size_t>(n));
    return out_->sputn(s, n);
  }

 private:
  std::streambuf* out_;
  uint64_t hash_ = 0xcbf29ce484222325ULL;
};

}  // namespace

void write_checkpoint(const std::string& path, const Scene& scene, int spp, const Film& film) {
  // Streamed straight to a temporary file (a 1024x1024 film is 56 MiB: no copies in memory),
  // then renamed over `path`, so a reader never sees half a checkpoint.
  const std::string temp = fmt::format("{}.tmp{}", path, ::getpid());
  auto fail = [&] {
    std::remove(temp.c_str());
    throw InputError(fmt::format("cannot write checkpoint '{}': {}", path,
                                 errno ? std::strerror(errno) : "write failed"));
  };
  {
    errno = 0;
    std::ofstream file(temp, std::ios::binary | std::ios::trunc);
    if (!file) fail();
    HashingBuffer hashing(file.rdbuf());
    std::ostream out(&hashing);
    out << kMagic << render_fingerprint(scene) << '\n' << spp << '\n';
    film.save(out);
    file << fmt::format("fnv1a-64 {:016x}\n", hashing.hash());
    if (!out || !file.flush()) fail();
    file.close();
    if (file.fail()) fail();
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) fail();
}

CheckpointInfo read_checkpoint(const std::string& path, const Scene& scene, Film& film) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("cannot read checkpoint '{}'", path));
  auto damaged = [&](const std::string& why) {
    return InputError(
        fmt::format("checkpoint '{}' is damaged ({}); it cannot be resumed: render "
                    "again without --resume",
                    path, why));
  };
  std::string magic(sizeof(kMagic) - 1, '\0');
  in.read(magic.data(), static_cast<std::streamsize>(magic.size()));
  if (magic.rfind("candela-checkpoint ", 0) == 0 && magic != kMagic)
    throw InputError(fmt::format(
        "checkpoint '{}' is from another version of candela ('{}', expected '{}'); render again "
        "without --resume",
        path, magic.substr(0, magic.size() - 1), std::string(kMagic, sizeof(kMagic) - 2)));
  if (magic != kMagic) throw InputError(fmt::format("'{}' is not a candela checkpoint", path));
  // The checksum first, over the whole file: nothing unverified reaches the film.
  in.seekg(0, std::ios::end);
  const auto size = static_cast<uint64_t>(in.tellg());
  if (size < magic.size() + kTrailerSize) throw damaged("truncated: no checksum");
  const uint64_t body = size - kTrailerSize;
  in.seekg(0);
  uint64_t hash = 0xcbf29ce484222325ULL;
  std::vector<char> block(1 << 20);
  for (uint64_t left = body; left > 0;) {
    const auto n = static_cast<std::streamsize>(std::min<uint64_t>(left, block.size()));
    if (!in.read(block.data(), n)) throw damaged("unreadable");
    fnv1a_update(&hash, block.data(), static_cast<size_t>(n));
    left -= static_cast<uint64_t>(n);
  }
  std::string trailer(kTrailerSize, '\0');
  in.read(trailer.data(), static_cast<std::streamsize>(kTrailerSize));
  const std::string expected_trailer = fmt::format("fnv1a-64 {:016x}\n", hash);
  if (trailer.rfind("fnv1a-64 ", 0) != 0 || trailer.back() != '\n')
    throw damaged("truncated or no checksum at its end");
  if (trailer != expected_trailer)
    throw damaged(fmt::format("checksum {} in the file, {} computed from its contents",
                              trailer.substr(9, 16), expected_trailer.substr(9, 16)));

  in.clear();
  in.seekg(static_cast<std::streamoff>(magic.size()));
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
    throw damaged(e.what());
  }
  if (info.spp < 1) throw damaged(fmt::format("a sample budget of {}", info.spp));
  if (static_cast<uint64_t>(in.tellg()) != body)
    throw damaged("its film data does not end where its checksum begins");
  // What candela writes: at most the budget of samples per pixel, finite means.
  for (int y = 0; y < film.height(); ++y)
    for (int x = 0; x < film.width(); ++x) {
      const Color c = film.pixel(x, y);
      if (film.sample_count(x, y) > static_cast<uint32_t>(info.spp) ||
          !std::isfinite(c.r + c.g + c.b))
        throw damaged(fmt::format("pixel ({}, {}) has {} samples of mean ({}, {}, {})", x, y,
                                  film.sample_count(x, y), c.r, c.g, c.b));
    }
  info.samples = film.total_samples();
  return info;
}

std::string resume_summary(const Film& film, int spp, bool unlimited_spp,
                           std::optional<double> time_budget_s) {
  uint32_t fewest = ~0u, most = 0;
  for (int y = 0; y < film.height(); ++y)
    for (int x = 0; x < film.width(); ++x) {
      fewest = std::min(fewest, film.sample_count(x, y));
      most = std::max(most, film.sample_count(x, y));
    }
  const uint64_t pixels = static_cast<uint64_t>(film.width()) * film.height();
  // A render stopped mid-pass has pixels at n and n + 1 samples (render/render_loop.h).
  const std::string done =
      fewest == most
          ? fmt::format("{}", fewest)
          : fmt::format("{:.2f} ({} to {} per pixel)",
                        static_cast<double>(film.total_samples()) / pixels, fewest, most);
  if (unlimited_spp)
    return fmt::format("{} spp done; rendering passes until the time budget ({} s) ends", done,
                       time_budget_s.value_or(0.0));
  if (fewest >= static_cast<uint32_t>(spp))
    return fmt::format(
        "it already has {} spp, at least the {} asked for: nothing to render, the image is "
        "written as it is",
        done, spp);
  const uint64_t to_do = pixels * static_cast<uint64_t>(spp) - film.total_samples();
  return fmt::format(
      "{} of {} spp done; {} samples to render{}", done, spp, to_do,
      time_budget_s ? fmt::format(", or as many as {} s allow", *time_budget_s) : std::string());
}

}  // namespace candela
