// The schema of each integrator's own settings (the object named after it under "render").
// The scene loader keeps those objects as given (Scene::render.given_settings); the render job
// checks them against these schemas before prepare() (job/settings_check.h); `--set
// NAME.KEY=VALUE` parses through them; and integrators read typed values with
// setting_bool/number/string, which fall back to the schema's default. docs/INTEGRATORS.md lists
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

// The settings schema of every integrator this build has, in the registry's order; the registry
// (job/registry.cpp) takes each entry's schema from here. The list sits below the registry so that
// the setting_* readers find a key's default without the integrators' classes
// (settings_catalogue.cpp).
struct IntegratorSchema {
  std::string name;
  std::vector<SettingSpec> settings;
};
const std::vector<IntegratorSchema>& integrator_schemas();

// The schema of integrator `name`, or nullptr if no integrator of that name is built.
const std::vector<SettingSpec>* find_settings_schema(const std::string& name);

// Integrators DESIGN.md names that this build may not have yet: a scene may carry their settings
// objects; they are kept unchecked, with a warning.
bool is_planned_integrator(const std::string& name);

// Checks one value against its spec. Returns an empty string if valid, else what was expected
// (e.g. "a number in [0, 90]", "one of: opengl, brdf").
std::string check_setting(const SettingSpec& spec, const SettingValue& value);

// Reads a typed value: the scene's value if given, else the schema's default. The scene's values
// must have been checked (job/settings_check.h: the render job does it before prepare()); a key
// outside the schema or a value of another type is a programming error (CANDELA_CHECK).
bool setting_bool(const Scene& scene, const std::string& integrator, const std::string& key);
double setting_number(const Scene& scene, const std::string& integrator, const std::string& key);
std::string setting_string(const Scene& scene, const std::string& integrator,
                           const std::string& key);
// True if the scene (or a --set override) gave this key explicitly.
bool setting_given(const Scene& scene, const std::string& integrator, const std::string& key);
// Where a setting came from, for messages: "--set NAME.KEY=VALUE" for an override, else
// "FILE: /render/NAME/KEY" (the pointer it has or would have in the scene file).
std::string setting_location(const Scene& scene, const std::string& integrator,
                             const std::string& key);

// Applies a command-line override "NAME.KEY=VALUE" (e.g. "local.shadows=true") to the scene,
// checked against the schema. Throws InputError naming the valid choices.
void apply_setting_override(Scene& scene, const std::string& assignment);

}  // namespace candela
