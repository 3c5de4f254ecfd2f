#include "candela/scene/json_reader.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <unordered_set>

#include "candela/core/error.h"
#include "candela/core/log.h"
#include "candela/scene/scene_limits.h"

namespace candela::scene_json {

// ---------------------------------------------------------------------------------------------
// Parsing. nlohmann's SAX interface reports the byte offset of an error (its DOM parser's
// out_of_range 406, "number overflow", carries none) and lets us see duplicate keys, which its
// DOM parser silently merges.
namespace {

class SaxBuilder {
 public:
  explicit SaxBuilder(Json& root) : dom_(root, false) {}

  bool null() { return element() && dom_.null(); }
  bool boolean(bool v) { return element() && dom_.boolean(v); }
  bool number_integer(Json::number_integer_t v) { return element() && dom_.number_integer(v); }
  bool number_unsigned(Json::number_unsigned_t v) { return element() && dom_.number_unsigned(v); }
  bool number_float(Json::number_float_t v, const Json::string_t& s) {
    return element() && dom_.number_float(v, s);
  }
  bool string(Json::string_t& v) { return element() && dom_.string(v); }
  bool binary(Json::binary_t& v) { return element() && dom_.binary(v); }
  bool start_object(std::size_t n) {
    element();
    frames_.push_back(Frame{false, 0, {}, {}});
    return dom_.start_object(n);
  }
  bool key(Json::string_t& k) {
    Frame& frame = frames_.back();
    if (!frame.keys.insert(k).second) {
      duplicate_pointer_ = pointer() + child_pointer("", k);
      return false;
    }
    frame.key = k;
    return dom_.key(k);
  }
  bool end_object() {
    frames_.pop_back();
    return dom_.end_object();
  }
  bool start_array(std::size_t n) {
    element();
    frames_.push_back(Frame{true, 0, {}, {}});
    return dom_.start_array(n);
  }
  bool end_array() {
    frames_.pop_back();
    return dom_.end_array();
  }
  template <class Exception>
  bool parse_error(std::size_t position, const std::string& last_token, const Exception& ex) {
    // Syntax errors (parse_error) point at the offending character, position - 1; a number
    // overflow (out_of_range 406) is reported after the number, so point at its first digit.
    const bool overflow = std::string_view(ex.what()).find("out_of_range") != std::string::npos;
    error_offset_ = overflow ? position - std::min(position, last_token.size())
                             : (position > 0 ? position - 1 : 0);
    error_message_ = ex.what();
    return false;
  }

  const std::string& duplicate_pointer() const { return duplicate_pointer_; }
  const std::string& error_message() const { return error_message_; }
  std::size_t error_offset() const { return error_offset_; }

 private:
  struct Frame {
    bool is_array;
    std::size_t count;  // elements seen so far (arrays)
    std::string key;    // the current key (objects)
    std::unordered_set<std::string> keys;
  };
  bool element() {
    if (!frames_.empty() && frames_.back().is_array) ++frames_.back().count;
    return true;
  }
  std::string pointer() const {
    std::string p;
    for (std::size_t i = 0; i + 1 < frames_.size(); ++i)
      p = frames_[i].is_array ? fmt::format("{}/{}", p, frames_[i].count - 1)
                              : child_pointer(p, frames_[i].key);
    return p;
  }

  nlohmann::detail::json_sax_dom_parser<Json> dom_;
  std::vector<Frame> frames_;
  std::string duplicate_pointer_;
  std::string error_message_;
  std::size_t error_offset_ = 0;
};

// "[json.exception.parse_error.101] parse error at line 1, column 7: syntax error ..." ->
// "syntax error ...": the location is given in our own file:line:column form.
std::string strip_nlohmann_prefix(std::string message) {
  if (message.rfind("[json.exception", 0) == 0) {
    const auto close = message.find("] ");
    if (close != std::string::npos) message.erase(0, close + 2);
  }
  if (message.rfind("parse error", 0) == 0) {
    const auto column = message.find("column ");
    const auto colon = message.find(": ", column == std::string::npos ? 0 : column);
    if (colon != std::string::npos) message.erase(0, colon + 2);
  }
  return message;
}

}  // namespace

Json parse_json(const std::string& text, const std::string& file) {
  // Before parsing: the document's copies, dumps and walks recurse once per level.
  limits::check_json_depth(text, file);
  Json root;
  SaxBuilder builder(root);
  if (Json::sax_parse(text, &builder)) return root;
  if (!builder.duplicate_pointer().empty())
    throw InputError(fmt::format("{}: {}: duplicate key (each key may appear once per object)",
                                 file, builder.duplicate_pointer()));
  const std::size_t offset = std::min(builder.error_offset(), text.size());
  const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(offset), '\n');
  const auto line_start = offset == 0 ? std::string::npos : text.rfind('\n', offset - 1);
  const std::size_t column = line_start == std::string::npos ? offset + 1 : offset - line_start;
  throw InputError(fmt::format("{}:{}:{}: invalid JSON: {}", file, line, column,
                               strip_nlohmann_prefix(builder.error_message())));
}

// ---------------------------------------------------------------------------------------------
bool Range::contains(double v) const {
  const bool lo_ok = lo_open ? v > lo : v >= lo;
  const bool hi_ok = hi_open ? v < hi : v <= hi;
  return lo_ok && hi_ok;
}

std::string Range::describe(std::string_view noun) const {
  const bool has_lo = lo != -kInfinity, has_hi = hi != kInfinity;
  if (has_lo && has_hi)
    return fmt::format("{} in {}{}, {}{}", noun, lo_open ? '(' : '[', lo, hi, hi_open ? ')' : ']');
  if (has_lo) return fmt::format("{} {} {}", noun, lo_open ? ">" : ">=", lo);
  if (has_hi) return fmt::format("{} {} {}", noun, hi_open ? "<" : "<=", hi);
  return std::string(noun);
}

// ---------------------------------------------------------------------------------------------
std::string located(const FileContext& context, std::string_view pointer,
                    std::string_view message) {
  // One line, bounded: a key may hold a NUL or a newline, a value may be megabytes long (the
  // parts that quote values cut them to limits::kMaxQuotedChars; this is the backstop).
  const std::string text = limits::one_line(message);
  if (pointer.empty()) return fmt::format("{}: {}", context.file, text);
  return fmt::format("{}: {}: {}", context.file, limits::one_line(pointer, 200), text);
}

std::string found_text(const Json& value) {
  constexpr std::size_t kMax = 60;
  if (value.is_number_float() && !std::isfinite(value.get<double>()))
    return fmt::format("{}", value.get<double>());  // dump() would print null
  // A long string is cut before it is dumped (escaped), not after: a value may be megabytes.
  const bool long_string = value.is_string() && value.get_ref<const std::string&>().size() > kMax;
  std::string text = long_string ? Json(value.get_ref<const std::string&>().substr(0, kMax))
                                       .dump(-1, ' ', false, Json::error_handler_t::replace)
                                 : value.dump(-1, ' ', false, Json::error_handler_t::replace);
  if (text.size() > kMax) text = text.substr(0, kMax - 3) + "...";
  return text;
}

std::string child_pointer(std::string_view pointer, std::string_view key) {
  std::string p(pointer);
  p += '/';
  for (char c : key) {
    if (c == '~')
      p += "~0";
    else if (c == '/')
      p += "~1";
    else
      p += c;
  }
  return p;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  auto lower = [](char c) {
    return static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  };
  const std::size_t n = a.size(), m = b.size();
  // Optimal string alignment (Damerau 1964; Wagner & Fischer 1974 dynamic programme).
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) &&
          lower(a[i - 2]) == lower(b[j - 1]))
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}

std::string closest_match(std::string_view word, const std::vector<std::string>& candidates) {
  // A typo budget that grows with the word: 1 edit up to 3 letters, 2 up to 6, then 3.
  const std::size_t budget = word.size() <= 3 ? 1 : word.size() <= 6 ? 2 : 3;
  std::string best;
  // The distance is at least the difference in length: skip the O(n m) table when that alone is
  // over budget (a 10 MB key would otherwise cost gigabytes).
  const auto length_gap = [&](const std::string& c) {
    return c.size() > word.size() ? c.size() - word.size() : word.size() - c.size();
  };
  std::size_t best_distance = budget + 1;
  for (const std::string& c : candidates) {
    if (length_gap(c) > budget) continue;
    const std::size_t d = edit_distance(word, c);
    if (d < best_distance && d < word.size()) {  // not a replacement of the whole word
      best = c;
      best_distance = d;
    }
  }
  return best;
}

std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates) {
  const std::string best = closest_match(word, candidates);
  return best.empty() ? std::string() : fmt::format("did you mean '{}'? ", limits::quote(best));
}

std::string join(const std::vector<std::string>& words, std::string_view separator) {
  return fmt::format("{}", fmt::join(words, separator));
}

// ---------------------------------------------------------------------------------------------
void Node::fail_expected(std::string_view expected) const {
  fail(fmt::format("expected {}, found {}", expected, found_text(json())));
}

void Node::fail(std::string_view message) const {
  throw InputError(located(context(), pointer_, message));
}

void Node::warn(std::string_view message) const {
  log_warning("{}", located(context(), pointer_, message));
}

void Node::expect_object() const {
  if (!json().is_object()) fail_expected("an object");
}

std::size_t Node::expect_array(std::string_view what) const {
  if (!json().is_array()) fail_expected(what);
  return json().size();
}

void Node::check_keys(const std::vector<std::string>& valid) const {
  expect_object();
  for (auto it = json().begin(); it != json().end(); ++it) {
    if (std::find(valid.begin(), valid.end(), it.key()) != valid.end()) continue;
    throw InputError(located(
        context(), child_pointer(pointer_, it.key()),
        fmt::format("unknown key; {}valid keys: {}", did_you_mean(it.key(), valid), join(valid))));
  }
}

bool Node::has(std::string_view key) const {
  return json().is_object() && json().contains(std::string(key));
}

Node Node::child(std::string_view key) const {
  return Node(json().at(std::string(key)), child_pointer(pointer_, key), context());
}

Node Node::required(std::string_view key) const {
  expect_object();
  if (!has(key)) fail(fmt::format("missing required key '{}'", key));
  return child(key);
}

std::optional<Node> Node::optional(std::string_view key) const {
  expect_object();
  if (!has(key)) return std::nullopt;
  return child(key);
}

Node Node::at(std::size_t index) const {
  return Node(json().at(index), fmt::format("{}/{}", pointer_, index), context());
}

std::vector<std::string> Node::keys() const {
  std::vector<std::string> result;
  for (auto it = json().begin(); it != json().end(); ++it) result.push_back(it.key());
  return result;
}

double Node::number(const Range& range) const {
  if (!json().is_number()) fail_expected(range.describe());
  const double v = json().get<double>();
  if (!std::isfinite(v)) fail_expected(range.describe("a finite number"));
  if (!range.contains(v)) fail_expected(range.describe());
  return v;
}

int64_t Node::integer(int64_t lo, int64_t hi) const {
  // An upper bound of 2^31 - 1 or more only guards the integer type: it is named only to a value
  // above it, and otherwise the message reads "an integer >= 1".
  const bool type_limit = hi >= std::numeric_limits<int32_t>::max();
  const std::string usual = type_limit ? fmt::format("an integer >= {}", lo)
                                       : fmt::format("an integer in [{}, {}]", lo, hi);
  const std::string full = fmt::format("an integer in [{}, {}]", lo, hi);
  const Json& v = json();
  if (v.is_number_unsigned()) {
    const uint64_t u = v.get<uint64_t>();
    if (hi < 0 || u > static_cast<uint64_t>(hi)) fail_expected(full);
    if (static_cast<int64_t>(u) < lo) fail_expected(usual);
    return static_cast<int64_t>(u);
  }
  if (v.is_number_integer()) {
    const int64_t i = v.get<int64_t>();
    if (i < lo) fail_expected(usual);
    if (i > hi) fail_expected(full);
    return i;
  }
  if (v.is_number_float()) {
    const double d = v.get<double>();
    if (!std::isfinite(d) || d != std::floor(d)) fail_expected(usual);
    if (d < static_cast<double>(lo)) fail_expected(usual);
    // 2^63 is the first double past int64's range; static_cast<double>(hi) may round up to it.
    if (d >= 9223372036854775808.0 || d > static_cast<double>(hi)) fail_expected(full);
    return static_cast<int64_t>(d);
  }
  fail_expected(usual);
}

bool Node::boolean() const {
  if (!json().is_boolean()) fail_expected("true or false");
  return json().get<bool>();
}

std::string Node::string() const {
  if (!json().is_string()) fail_expected("a string");
  return json().get<std::string>();
}

std::string Node::nonempty_string() const {
  if (!json().is_string() || json().get_ref<const std::string&>().empty())
    fail_expected("a non-empty string");
  return json().get<std::string>();
}

std::vector<double> Node::numbers(std::size_t count, const Range& range) const {
  const std::string expected = fmt::format("an array of {} numbers", count);
  if (!json().is_array()) fail_expected(expected);
  if (json().size() != count)
    fail(fmt::format("expected {}, found an array of {}", expected, json().size()));
  std::vector<double> result(count);
  for (std::size_t i = 0; i < count; ++i) result[i] = at(i).number(range);
  return result;
}

Vec3 Node::vec3(const Range& range) const {
  const std::vector<double> v = numbers(3, range);
  return Vec3(v[0], v[1], v[2]);
}

std::string Node::colour_expected(const Range& range) {
  return fmt::format("{} or {}", range.describe(), range.describe("an array of 3 numbers"));
}

Color Node::colour(const Range& range) const {
  if (json().is_number()) {
    const double v = json().get<double>();
    if (!std::isfinite(v) || !range.contains(v)) fail_expected(colour_expected(range));
    return Color(v);
  }
  if (!json().is_array() || json().size() != 3) {
    if (json().is_array())
      fail(fmt::format("expected {}, found an array of {}", colour_expected(range), json().size()));
    fail_expected(colour_expected(range));
  }
  return vec3(range);
}

Vec2 Node::vec2(const Range& range) const {
  const std::vector<double> v = numbers(2, range);
  return Vec2(v[0], v[1]);
}

std::string Node::choice(const std::vector<std::string>& choices, std::string_view noun) const {
  if (!json().is_string()) fail_expected(fmt::format("a string, one of: {}", join(choices)));
  const std::string s = json().get<std::string>();
  if (std::find(choices.begin(), choices.end(), s) == choices.end())
    fail(fmt::format("unknown {} '{}'; {}valid {}s: {}", noun, limits::quote(s),
                     did_you_mean(s, choices), noun, join(choices)));
  return s;
}

double Node::number_or(std::string_view key, double fallback, const Range& range) const {
  const std::optional<Node> n = optional(key);
  return n ? n->number(range) : fallback;
}

bool Node::boolean_or(std::string_view key, bool fallback) const {
  const std::optional<Node> n = optional(key);
  return n ? n->boolean() : fallback;
}

Vec3 Node::vec3_or(std::string_view key, const Vec3& fallback, const Range& range) const {
  const std::optional<Node> n = optional(key);
  return n ? n->vec3(range) : fallback;
}

Color Node::colour_or(std::string_view key, const Color& fallback, const Range& range) const {
  const std::optional<Node> n = optional(key);
  return n ? n->colour(range) : fallback;
}

}  // namespace candela::scene_json
