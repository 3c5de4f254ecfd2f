#include "candela/core/log.h"

#include <atomic>
#include <cstdio>
#include <mutex>

#include "candela/core/error.h"

namespace candela {

namespace {
std::atomic<LogLevel> g_level{LogLevel::kInfo};
std::mutex g_mutex;
}  // namespace

void set_log_level(LogLevel level) {
  g_level = level;
}
LogLevel log_level() {
  return g_level;
}

void log_message(LogLevel level, std::string_view message) {
  static const char* const kPrefix[] = {"debug: ", "", "warning: ", "error: "};
  std::lock_guard<std::mutex> lock(g_mutex);
  std::fprintf(stderr, "%s%.*s\n", kPrefix[static_cast<int>(level)],
               static_cast<int>(message.size()), message.data());
}

void check_failed(const char* expr, const char* file, int line) {
  std::fprintf(stderr, "candela: internal check failed: %s (%s:%d)\n", expr, file, line);
  std::abort();
}

}  // namespace candela
