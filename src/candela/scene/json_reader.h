// Typed, validating access to a parsed scene file. A Node is a JSON value together with its JSON
// pointer (RFC 6901) and the file it came from, so every getter can fail with a one-line message
// in the form of DESIGN.md section 2:
//   scene.json: /materials/glass/ior: expected a number > 0, found -1.5
//   scene.json: /lights/0/postion: unknown key; did you mean 'position'? valid keys: type, ...
// Used only by the scene loader (scene_json*.cpp); nothing outside scene/ reads JSON.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "candela/core/math.h"
#include "candela/core/spectrum.h"
#include "candela/scene/scene.h"

namespace candela::scene_json {

// Ordered, so that materials keep the order of the file and the first bad key is reported first.
using Json = nlohmann::ordered_json;

struct FileContext {
  std::string file;                   // the scene path as the user gave it (used in messages)
  std::filesystem::path folder;       // absolute folder of the scene file, for relative file names
  const MeshTable* meshes = nullptr;  // an importer's in-memory meshes (ply shapes look here first)
  // Where `gltf` shapes put the first glTF camera they find, for a scene without "camera"
  // (null: nowhere).
  std::optional<CameraDesc>* gltf_camera = nullptr;
};

// Parses JSON text. Syntax errors, numbers that overflow a double (1e999) and duplicate keys
// throw InputError: "scene.json:12:5: invalid JSON: <what>" (line and column, 1-based).
Json parse_json(const std::string& text, const std::string& file);

// A closed or open interval of valid numbers, and its description ("a number > 0").
struct Range {
  double lo = -kInfinity;
  double hi = kInfinity;
  bool lo_open = false;
  bool hi_open = false;
  bool contains(double v) const;
  std::string describe(std::string_view noun = "a number") const;
};
inline Range any_number() {
  return {};
}
inline Range at_least(double lo) {
  return {lo, kInfinity, false, false};
}
inline Range greater_than(double lo) {
  return {lo, kInfinity, true, false};
}
inline Range closed(double lo, double hi) {
  return {lo, hi, false, false};
}
inline Range open(double lo, double hi) {
  return {lo, hi, true, true};
}

class Node {
 public:
  Node(const Json& value, std::string pointer, const FileContext& context)
      : value_(&value), pointer_(std::move(pointer)), context_(&context) {}

  const Json& json() const { return *value_; }
  const std::string& pointer() const { return pointer_; }
  const FileContext& context() const { return *context_; }

  // --- structure -----------------------------------------------------------------------------
  void expect_object() const;                             // "expected an object, found ..."
  std::size_t expect_array(std::string_view what) const;  // returns the size
  // Every key of this object must be in `valid`, else "unknown key; did you mean ...".
  void check_keys(const std::vector<std::string>& valid) const;
  bool has(std::string_view key) const;
  Node child(std::string_view key) const;     // the key must exist
  Node required(std::string_view key) const;  // "missing required key 'key'"
  std::optional<Node> optional(std::string_view key) const;
  Node at(std::size_t index) const;  // array element
  std::vector<std::string> keys() const;

  // --- values (this node) --------------------------------------------------------------------
  double number(const Range& range = {}) const;  // finite, in range
  // An integer in [lo, hi]; an integral float such as 4.0 is accepted. A `hi` of 2^31 - 1 or more
  // is taken as the limit of the type and shown only to values above it.
  int64_t integer(int64_t lo, int64_t hi = std::numeric_limits<int64_t>::max()) const;
  bool boolean() const;
  std::string string() const;
  std::string nonempty_string() const;
  // An array of N numbers, each in `range`; errors name the element (/camera/position/1).
  Vec3 vec3(const Range& range = {}) const;
  Vec2 vec2(const Range& range = {}) const;
  // A colour: one number g (grey, [g, g, g], as pbrt-v4's and Mitsuba 3's spectrum parameters
  // accept) or an array [r, g, b], each in `range` (default >= 0). Errors read "expected a number
  // >= 0 or an array of 3 numbers >= 0, found ..."; a bad element is named (/albedo/1).
  Color colour(const Range& range = at_least(0.0)) const;
  // The text of colour()'s errors: "a number >= 0 or an array of 3 numbers >= 0".
  static std::string colour_expected(const Range& range = at_least(0.0));
  // A string that must be one of `choices`: "unknown <noun> 'x'; did you mean ...".
  std::string choice(const std::vector<std::string>& choices, std::string_view noun) const;

  // --- values (optional members with defaults) -----------------------------------------------
  double number_or(std::string_view key, double fallback, const Range& range = {}) const;
  bool boolean_or(std::string_view key, bool fallback) const;
  Vec3 vec3_or(std::string_view key, const Vec3& fallback, const Range& range = {}) const;
  Color colour_or(std::string_view key, const Color& fallback,
                  const Range& range = at_least(0.0)) const;

  // --- reporting ------------------------------------------------------------------------------
  // "file: pointer: expected <expected>, found <compact JSON of this value>"
  [[noreturn]] void fail_expected(std::string_view expected) const;
  // "file: pointer: <message>"
  [[noreturn]] void fail(std::string_view message) const;
  void warn(std::string_view message) const;

 private:
  std::vector<double> numbers(std::size_t count, const Range& range) const;

  const Json* value_;
  std::string pointer_;
  const FileContext* context_;
};

// "file: pointer: message" (the pointer is left out when empty, i.e. for the whole document).
std::string located(const FileContext& context, std::string_view pointer, std::string_view message);

// The JSON value as compact text, cut to about 60 characters ("[1,2,3]", "\"abc\"", "-1.5").
std::string found_text(const Json& value);

// pointer + "/" + key with RFC 6901 escaping (~ -> ~0, / -> ~1).
std::string child_pointer(std::string_view pointer, std::string_view key);

// Optimal string alignment distance (Levenshtein with adjacent transpositions), case-insensitive.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The closest candidate if it is close enough to be a likely typo, else empty.
std::string closest_match(std::string_view word, const std::vector<std::string>& candidates);

// "did you mean 'x'? " when a close candidate exists, else "".
std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates);

std::string join(const std::vector<std::string>& words, std::string_view separator = ", ");

}  // namespace candela::scene_json
