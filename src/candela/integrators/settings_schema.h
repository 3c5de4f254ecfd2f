// The schema of each integrator's own settings (the object named after it under "render").
// The scene loader validates those objects against it, `--set NAME.KEY=VALUE` parses through it,
// and integrators read typed values with setting_bool/number/string. docs/INTEGRATORS.md lists
// the same keys.
#pragma once

#include <string>
#include <vector>

#include "candela/scene/scene.h"

namespace candela {

struct SettingSpec {
  enum class Type { kBool, kNumber, kInteger, kString };
  std::string key;
  Type type = Type::kNumber;
  SettingValue default_value;
  std::string doc;
  std::vector<std::string> choices;  // kString: the valid values (empty = any)
  double min = -kInfinity;           // kNumber / kInteger: valid range, inclusive
  double max = kInfinity;
};

// Builders for schema entries.
inline SettingSpec bool_setting(std::string key, bool def, std::string doc) {
  SettingSpec s;
  s.key = std::move(key);
  s.type = SettingSpec::Type::kBool;
  s.default_value = def;
  s.doc = std::move(doc);
  return s;
}
inline SettingSpec choice_setting(std::string key, std::string def,
                                  std::vector<std::string> choices, std::string doc) {
  SettingSpec s;
  s.key = std::move(key);
  s.type = SettingSpec::Type::kString;
  s.default_value = std::move(def);
  s.choices = std::move(choices);
  s.doc = std::move(doc);
  return s;
}
inline SettingSpec number_setting(std::string key, double def, double min, double max,
                                  std::string doc, bool integer = false) {
  SettingSpec s;
  s.key = std::move(key);
  s.type = integer ? SettingSpec::Type::kInteger : SettingSpec::Type::kNumber;
  s.default_value = def;
  s.min = min;
  s.max = max;
  s.doc = std::move(doc);
  return s;
}

const char* setting_type_name(SettingSpec::Type t);

// The schema of integrator `name`, or nullptr if no integrator of that name is built.
const std::vector<SettingSpec>* find_settings_schema(const std::string& name);

// Integrators DESIGN.md names that this build may not have yet: a scene may carry their settings
// objects; they are kept unchecked, with a warning.
bool is_planned_integrator(const std::string& name);

// Checks one value against its spec. Returns an empty string if valid, else what was expected
// (e.g. "a number in [0, 90]", "one of: opengl, brdf").
std::string check_setting(const SettingSpec& spec, const SettingValue& value);

// Reads a typed value: the scene's value if given, else the schema's default.
bool setting_bool(const Scene& scene, const std::string& integrator, const std::string& key);
double setting_number(const Scene& scene, const std::string& integrator, const std::string& key);
std::string setting_string(const Scene& scene, const std::string& integrator,
                           const std::string& key);
// True if the scene (or a --set override) gave this key explicitly.
bool setting_given(const Scene& scene, const std::string& integrator, const std::string& key);

// Applies a command-line override "NAME.KEY=VALUE" (e.g. "local.shadows=true") to the scene,
// checked against the schema. Throws InputError naming the valid choices.
void apply_setting_override(Scene& scene, const std::string& assignment);

}  // namespace candela
