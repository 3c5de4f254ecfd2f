#include "candela/core/memory_budget.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include "candela/core/error.h"

namespace candela {

namespace {

// The first number in a file (cgroup files hold one value, or "max" for no limit).
std::optional<double> read_number(const char* path) {
  std::ifstream in(path);
  std::string word;
  if (!(in >> word)) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(word.c_str(), &end);
  if (end == word.c_str() || !std::isfinite(v)) return std::nullopt;
  return v;
}

// MemAvailable from /proc/meminfo, in bytes (the file gives kB).
std::optional<double> mem_available() {
  std::ifstream in("/proc/meminfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("MemAvailable:", 0) != 0) continue;
    std::istringstream s(line.substr(13));
    double kb = 0.0;
    if (s >> kb) return kb * 1024.0;
  }
  return std::nullopt;
}

// A cgroup's limit less its usage; cgroup v1 reports "no limit" as a huge number (about 2^63),
// which the min below ignores.
std::optional<double> cgroup_available(const char* limit_path, const char* usage_path) {
  const std::optional<double> limit = read_number(limit_path);
  if (!limit) return std::nullopt;
  const double usage = read_number(usage_path).value_or(0.0);
  return std::max(0.0, *limit - usage);
}

}  // namespace

double available_memory_bytes() {
  double bytes = std::numeric_limits<double>::infinity();
  const auto take = [&](std::optional<double> v) {
    if (v) bytes = std::min(bytes, *v);
  };
  take(mem_available());
  take(cgroup_available("/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory.current"));
  take(cgroup_available("/sys/fs/cgroup/memory/memory.limit_in_bytes",
                        "/sys/fs/cgroup/memory/memory.usage_in_bytes"));
  if (const char* env = std::getenv("CANDELA_MEMORY_LIMIT_BYTES")) {
    char* end = nullptr;
    const double v = std::strtod(env, &end);
    if (end != env && *end == '\0' && v > 0.0 && std::isfinite(v)) bytes = std::min(bytes, v);
  }
  return bytes;
}

std::string format_bytes(double bytes) {
  if (!std::isfinite(bytes)) return "unlimited";
  if (bytes >= 1e12) return fmt::format("{:.1f} TB", bytes / 1e12);
  if (bytes >= 1e9) return fmt::format("{:.1f} GB", bytes / 1e9);
  if (bytes >= 1e6) return fmt::format("{:.1f} MB", bytes / 1e6);
  if (bytes >= 1e3) return fmt::format("{:.0f} kB", bytes / 1e3);
  return fmt::format("{:.0f} bytes", bytes);
}

void require_memory(double bytes, const std::string& where, const std::string& what,
                    const std::string& hint) {
  const double available = available_memory_bytes();
  // !(<=): a NaN estimate (a count that overflowed) is refused too.
  if (bytes <= available) return;
  throw InputError(fmt::format("{}: {} need about {}; this machine has {} available{}", where, what,
                               format_bytes(bytes), format_bytes(available),
                               hint.empty() ? "" : " (" + hint + ")"));
}

}  // namespace candela
