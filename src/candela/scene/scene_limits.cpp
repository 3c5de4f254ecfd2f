// Text-level limits of scene files (scene_limits.h): file size, JSON nesting, quoting of values.
#include "candela/scene/scene_limits.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <system_error>

#include "candela/core/error.h"

namespace candela::limits {

bool representable_point(const Vec3& p) {
  for (int i = 0; i < 3; ++i)
    if (!(std::abs(p[i]) <= kMaxCoordinate)) return false;  // also false for NaN
  return true;
}

namespace {
std::string escaped(std::string_view text, std::size_t max_chars) {
  std::string out;
  const std::size_t shown = std::min(text.size(), max_chars);
  for (std::size_t i = 0; i < shown; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n')
      out += "\\n";
    else if (c == '\t')
      out += "\\t";
    else if (c == '\r')
      out += "\\r";
    else if (c < 0x20 || c == 0x7f)
      out += fmt::format("\\u{:04x}", c);
    else
      out += static_cast<char>(c);
  }
  if (shown < text.size()) out += fmt::format("... ({} characters)", text.size());
  return out;
}
}  // namespace

std::string quote(std::string_view text) {
  return escaped(text, kMaxQuotedChars);
}

std::string one_line(std::string_view message, std::size_t max_chars) {
  return escaped(message, max_chars);
}

void check_json_depth(std::string_view text, const std::string& file, std::size_t max_depth) {
  // RFC 8259: brackets inside strings are text; a string ends at an unescaped '"'.
  std::size_t depth = 0, line = 1, line_start = 0;
  bool in_string = false, escaped = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      line_start = i + 1;
    }
    if (in_string) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max_depth)
        throw InputError(fmt::format(
            "{}:{}:{}: invalid JSON: nested deeper than {} levels (the limit of candela's JSON "
            "files, docs/SCENE_FORMAT.md \"Limits\")",
            file, line, i - line_start + 1, max_depth));
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
}

void check_input_file(const std::string& path, std::string_view what, std::uintmax_t max_bytes) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) return;  // the reader says "cannot open"
  if (!std::filesystem::is_regular_file(status))
    throw InputError(
        fmt::format("{}: not a regular file (a {} must be a file, not a device, "
                    "pipe or directory)",
                    path, what));
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > max_bytes)
    throw InputError(
        fmt::format("{}: {} of {} bytes is larger than the limit of {} MiB "
                    "(docs/SCENE_FORMAT.md \"Limits\"; meshes belong in mesh files)",
                    path, what, size, max_bytes >> 20));
}

}  // namespace candela::limits
