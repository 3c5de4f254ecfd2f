#include "candela/scene/importers/pbrt/params.h"

#include <charconv>
#include <cmath>

#include "candela/core/error.h"

namespace candela::pbrt {

namespace {

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : " or ") + n;
  return s;
}

// A number as pbrt-v4's parser reads it (strtod); InputError otherwise.
double parse_number(const TokenStream& tokens, const Token& t) {
  double value = 0;
  const char* begin = t.text.data();
  const char* end = begin + t.text.size();
  if (!t.text.empty() && *begin == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc() || ptr != end || !std::isfinite(value))
    throw InputError(tokens.where(t) + ": expected a number, found '" + t.text + "'");
  return value;
}

// The canonical spelling of a parameter type (pbrt-v4 accepts the pbrt-v3 names too).
std::string canonical_type(const std::string& type) {
  if (type == "point") return "point3";
  if (type == "vector") return "vector3";
  if (type == "normal3") return "normal";
  if (type == "color") return "rgb";
  return type;
}

}  // namespace

ParamList parse_params(TokenStream& tokens) {
  static const std::vector<std::string> kTypes = {
      "integer", "float",  "point2",  "vector2", "point3",   "vector3",  "normal",
      "bool",    "string", "texture", "rgb",     "spectrum", "blackbody"};
  std::vector<Param> params;
  std::string file = tokens.path();
  while (true) {
    std::optional<Token> t = tokens.next();
    if (!t) break;
    if (!t->quoted) {
      tokens.unget(*t);
      break;
    }
    Param p;
    p.line = t->line;
    const size_t type_begin = t->text.find_first_not_of(" \t");
    const size_t type_end = t->text.find_first_of(" \t", type_begin);
    const size_t name_begin =
        type_end == std::string::npos ? type_end : t->text.find_first_not_of(" \t", type_end);
    if (name_begin == std::string::npos)
      throw InputError(tokens.where(*t) +
                       ": expected a parameter declaration \"type name\", "
                       "found \"" +
                       t->text + "\"");
    p.type = canonical_type(t->text.substr(type_begin, type_end - type_begin));
    p.name = t->text.substr(name_begin, t->text.find_first_of(" \t", name_begin) - name_begin);
    bool known = false;
    for (const std::string& k : kTypes) known = known || k == p.type;
    if (!known) {
      std::string list;
      for (const std::string& k : kTypes) list += (list.empty() ? "" : ", ") + k;
      throw InputError(tokens.where(*t) + ": parameter \"" + t->text + "\": unknown type '" +
                       p.type + "'; valid types: " + list);
    }
    const auto add = [&](const Token& v) {
      if (v.quoted) {
        p.strings.push_back(v.text);
      } else if (v.text == "true" || v.text == "false") {
        p.bools.push_back(v.text == "true");
      } else {
        p.numbers.push_back(parse_number(tokens, v));
      }
    };
    std::optional<Token> v = tokens.next();
    if (!v)
      throw InputError(tokens.where_end() + ": parameter \"" + t->text +
                       "\": expected a value or '[', found the end of the file");
    if (!v->quoted && v->text == "[") {
      while (true) {
        std::optional<Token> e = tokens.next();
        if (!e)
          throw InputError(tokens.where(*v) + ": parameter \"" + t->text +
                           "\": unbalanced '[': expected ']' before the end of the file");
        if (!e->quoted && e->text == "]") break;
        if (!e->quoted && e->text == "[")
          throw InputError(tokens.where(*e) + ": parameter \"" + t->text +
                           "\": unbalanced '[': expected a value or ']', found '['");
        if (!e->quoted && !e->text.empty() && std::isupper(static_cast<unsigned char>(e->text[0])))
          throw InputError(tokens.where(*e) + ": parameter \"" + t->text +
                           "\": unbalanced '[': expected ']', found '" + e->text + "'");
        add(*e);
      }
    } else if (!v->quoted && v->text == "]") {
      throw InputError(tokens.where(*v) + ": parameter \"" + t->text +
                       "\": unbalanced ']': expected a value or '['");
    } else {
      add(*v);
    }
    if (p.type == "bool") {  // pbrt-v3 files write "bool x" "true"
      for (const std::string& s : p.strings) {
        if (s != "true" && s != "false")
          throw InputError(file + ":" + std::to_string(p.line) + ": parameter \"bool " + p.name +
                           "\": expected true or false, found \"" + s + "\"");
        p.bools.push_back(s == "true");
      }
      p.strings.clear();
    }
    params.push_back(std::move(p));
  }
  return ParamList(std::move(params), std::move(file));
}

const Param* ParamList::find(const std::string& name) const {
  for (const Param& p : params_)
    if (p.name == name) return &p;
  return nullptr;
}

const Param& ParamList::expect(const Param& p, const std::vector<std::string>& types, size_t count,
                               const char* what) const {
  bool ok = false;
  for (const std::string& t : types) ok = ok || t == p.type;
  const size_t have = p.numbers.size() + p.strings.size() + p.bools.size();
  const bool values_ok = (std::string(what) == "a string"        ? p.strings.size()
                          : std::string(what) == "true or false" ? p.bools.size()
                                                                 : p.numbers.size()) == have;
  if (!ok || !values_ok || (count != 0 && have != count) || have == 0)
    throw InputError(where(p) + ": parameter \"" + p.type + " " + p.name + "\": expected " +
                     (count > 1 ? std::to_string(count) + " values of type " : "") + join(types) +
                     " (" + what + ")");
  p.used = true;
  return p;
}

double ParamList::get_float(const std::string& name, double fallback) const {
  const Param* p = find(name);
  return p ? expect(*p, {"float"}, 1, "a number").numbers[0] : fallback;
}

int ParamList::get_int(const std::string& name, int fallback) const {
  const Param* p = find(name);
  if (!p) return fallback;
  const double v = expect(*p, {"integer"}, 1, "an integer").numbers[0];
  if (v != std::floor(v) || std::abs(v) > 2e9)
    throw InputError(where(*p) + ": parameter \"integer " + name + "\": expected an integer");
  return static_cast<int>(v);
}

bool ParamList::get_bool(const std::string& name, bool fallback) const {
  const Param* p = find(name);
  return p ? expect(*p, {"bool"}, 1, "true or false").bools[0] : fallback;
}

std::string ParamList::get_string(const std::string& name, const std::string& fallback) const {
  const Param* p = find(name);
  return p ? expect(*p, {"string"}, 1, "a string").strings[0] : fallback;
}

Vec3 ParamList::get_point3(const std::string& name, const Vec3& fallback) const {
  const Param* p = find(name);
  if (!p) return fallback;
  const std::vector<double>& v = expect(*p, {"point3", "vector3", "normal"}, 3, "x y z").numbers;
  return Vec3(v[0], v[1], v[2]);
}

std::vector<double> ParamList::get_floats(const std::string& name) const {
  const Param* p = find(name);
  return p ? expect(*p, {"float"}, 0, "numbers").numbers : std::vector<double>{};
}

std::vector<int> ParamList::get_ints(const std::string& name) const {
  const Param* p = find(name);
  std::vector<int> out;
  if (!p) return out;
  for (double v : expect(*p, {"integer"}, 0, "integers").numbers) {
    if (v != std::floor(v) || std::abs(v) > 2e9)
      throw InputError(where(*p) + ": parameter \"integer " + name + "\": expected integers");
    out.push_back(static_cast<int>(v));
  }
  return out;
}

std::vector<Vec3> ParamList::get_point3s(const std::string& name) const {
  const Param* p = find(name);
  std::vector<Vec3> out;
  if (!p) return out;
  const std::vector<double>& v =
      expect(*p, {"point3", "vector3", "normal"}, 0, "x y z ...").numbers;
  if (v.size() % 3 != 0)
    throw InputError(where(*p) + ": parameter \"" + p->type + " " + name +
                     "\": expected a multiple of 3 numbers, found " + std::to_string(v.size()));
  for (size_t i = 0; i < v.size(); i += 3) out.emplace_back(v[i], v[i + 1], v[i + 2]);
  return out;
}

std::vector<Vec2> ParamList::get_point2s(const std::string& name) const {
  const Param* p = find(name);
  std::vector<Vec2> out;
  if (!p) return out;
  // pbrt-v3 files give uv as "float uv" (or "float st"); pbrt-v4 upgrades them the same way.
  const std::vector<double>& v = expect(*p, {"point2", "vector2", "float"}, 0, "u v ...").numbers;
  if (v.size() % 2 != 0)
    throw InputError(where(*p) + ": parameter \"" + p->type + " " + name +
                     "\": expected an even count of numbers, found " + std::to_string(v.size()));
  for (size_t i = 0; i < v.size(); i += 2) out.emplace_back(v[i], v[i + 1]);
  return out;
}

std::optional<std::string> ParamList::get_texture(const std::string& name) const {
  const Param* p = find(name);
  if (!p || p->type != "texture") return std::nullopt;
  return expect(*p, {"texture"}, 1, "a string").strings[0];
}

}  // namespace candela::pbrt
