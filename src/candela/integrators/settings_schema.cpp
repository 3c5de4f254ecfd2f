#include "candela/integrators/settings_schema.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "candela/core/error.h"
#include "candela/core/overloaded.h"

namespace candela {

const char* setting_type_name(SettingSpec::Type t) {
  switch (t) {
    case SettingSpec::Type::kBool:
      return "a boolean";
    case SettingSpec::Type::kNumber:
      return "a number";
    case SettingSpec::Type::kInteger:
      return "an integer";
    case SettingSpec::Type::kString:
      return "a string";
  }
  return "?";
}

bool is_planned_integrator(const std::string& name) {
  // DESIGN.md section 3 and section 1 (integrators/).
  static const char* const kPlanned[] = {"local", "whitted", "path", "radiosity", "photon",
                                         "sppm",  "volpath", "bdpt", "gl"};
  return std::any_of(std::begin(kPlanned), std::end(kPlanned),
                     [&](const char* p) { return name == p; });
}

namespace {
std::string range_text(const SettingSpec& spec) {
  if (spec.min == -kInfinity && spec.max == kInfinity) return "";
  if (spec.max == kInfinity) return fmt::format(" >= {}", spec.min);
  if (spec.min == -kInfinity) return fmt::format(" <= {}", spec.max);
  return fmt::format(" in [{}, {}]", spec.min, spec.max);
}
}  // namespace

std::string check_setting(const SettingSpec& spec, const SettingValue& value) {
  using T = SettingSpec::Type;
  switch (spec.type) {
    case T::kBool:
      return std::holds_alternative<bool>(value) ? "" : "a boolean (true or false)";
    case T::kNumber:
    case T::kInteger: {
      const std::string expected = std::string(setting_type_name(spec.type)) + range_text(spec);
      if (!std::holds_alternative<double>(value)) return expected;
      const double v = std::get<double>(value);
      if (!std::isfinite(v)) return expected + " (finite)";
      if (spec.type == T::kInteger && v != std::floor(v)) return expected;
      if (v < spec.min || v > spec.max) return expected;
      return "";
    }
    case T::kString: {
      std::string expected = "a string";
      if (!spec.choices.empty())
        expected = fmt::format("one of: {}", fmt::join(spec.choices, ", "));
      if (!std::holds_alternative<std::string>(value)) return expected;
      const auto& s = std::get<std::string>(value);
      if (!spec.choices.empty() &&
          std::find(spec.choices.begin(), spec.choices.end(), s) == spec.choices.end())
        return expected;
      return "";
    }
  }
  return "?";
}

namespace {
const SettingSpec& find_spec(const std::string& integrator, const std::string& key) {
  const std::vector<SettingSpec>* schema = find_settings_schema(integrator);
  CANDELA_CHECK(schema != nullptr);
  for (const SettingSpec& s : *schema)
    if (s.key == key) return s;
  check_failed(("unknown setting " + integrator + "." + key).c_str(), __FILE__, __LINE__);
}

// The scene's value of integrator.key if given, else the schema's default, as a T.
template <class T>
const T& lookup(const Scene& scene, const std::string& integrator, const std::string& key) {
  const SettingSpec& spec = find_spec(integrator, key);
  const SettingValue* value = &spec.default_value;
  auto it = scene.render.per_integrator.find(integrator);
  if (it != scene.render.per_integrator.end()) {
    auto v = it->second.values.find(key);
    if (v != it->second.values.end()) value = &v->second;
  }
  if (!std::holds_alternative<T>(*value))
    check_failed(("setting " + integrator + "." + key +
                  " has a value of another type: the scene's settings were not checked "
                  "(job/settings_check.h) before prepare()")
                     .c_str(),
                 __FILE__, __LINE__);
  return std::get<T>(*value);
}
}  // namespace

bool setting_bool(const Scene& scene, const std::string& integrator, const std::string& key) {
  return lookup<bool>(scene, integrator, key);
}
double setting_number(const Scene& scene, const std::string& integrator, const std::string& key) {
  return lookup<double>(scene, integrator, key);
}
std::string setting_string(const Scene& scene, const std::string& integrator,
                           const std::string& key) {
  return lookup<std::string>(scene, integrator, key);
}
bool setting_given(const Scene& scene, const std::string& integrator, const std::string& key) {
  auto it = scene.render.per_integrator.find(integrator);
  return it != scene.render.per_integrator.end() && it->second.values.count(key) > 0;
}

std::string setting_location(const Scene& scene, const std::string& integrator,
                             const std::string& key) {
  auto it = scene.render.per_integrator.find(integrator);
  if (it != scene.render.per_integrator.end()) {
    auto p = it->second.pointers.find(key);
    if (p != it->second.pointers.end() && p->second.rfind("--set", 0) == 0) return p->second;
  }
  return fmt::format("{}: /render/{}/{}", scene.path.empty() ? "scene" : scene.path, integrator,
                     key);
}

void apply_setting_override(Scene& scene, const std::string& assignment) {
  const auto eq = assignment.find('=');
  const auto dot = assignment.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot > eq)
    throw InputError(
        fmt::format("--set '{}': expected NAME.KEY=VALUE, e.g. local.shadows=true", assignment));
  const std::string name = assignment.substr(0, dot);
  const std::string key = assignment.substr(dot + 1, eq - dot - 1);
  const std::string text = assignment.substr(eq + 1);
  const std::vector<SettingSpec>* schema = find_settings_schema(name);
  if (!schema) {
    std::vector<std::string> known;
    for (const IntegratorSchema& s : integrator_schemas()) known.push_back(s.name);
    throw InputError(fmt::format("--set '{}': unknown integrator '{}'; known: {}", assignment, name,
                                 fmt::join(known, ", ")));
  }
  const SettingSpec* spec = nullptr;
  std::vector<std::string> keys;
  for (const SettingSpec& s : *schema) {
    keys.push_back(s.key);
    if (s.key == key) spec = &s;
  }
  if (!spec)
    throw InputError(fmt::format("--set '{}': '{}' has no setting '{}'; valid: {}", assignment,
                                 name, key, fmt::join(keys, ", ")));
  SettingValue value;
  if (spec->type == SettingSpec::Type::kBool) {
    if (text == "true" || text == "1")
      value = true;
    else if (text == "false" || text == "0")
      value = false;
    else
      value = text;  // rejected below with the expected type
  } else if (spec->type == SettingSpec::Type::kString) {
    value = text;
  } else {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0')
      value = text;
    else
      value = v;
  }
  const std::string expected = check_setting(*spec, value);
  if (!expected.empty())
    throw InputError(
        fmt::format("--set '{}': expected {}, found '{}'", assignment, expected, text));
  IntegratorSettings& settings = scene.render.per_integrator[name];
  settings.values[key] = value;
  settings.pointers[key] = "--set " + assignment;
}

}  // namespace candela
