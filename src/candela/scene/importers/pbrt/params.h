// A pbrt-v4 parameter list: "type name" followed by one value or [ values ] (pbrt-v4
// src/pbrt/parser.cpp parseParameters, src/pbrt/paramdict.h). The typed getters check the type
// and count and throw InputError "file:line: ..." naming the parameter; every parameter that no
// handler reads is reported as an import note ("parameter ... is not used"), as pbrt-v4's
// ParameterDictionary::ReportUnused reports it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "candela/core/math.h"
#include "candela/scene/importers/pbrt/tokenizer.h"

namespace candela::pbrt {

struct Param {
  std::string type;  // integer, float, point2, vector2, point3, vector3, normal, bool, string,
                     // texture, rgb, spectrum, blackbody (point/vector/normal3/color accepted)
  std::string name;
  std::vector<double> numbers;
  std::vector<std::string> strings;
  std::vector<bool> bools;
  int line = 0;
  mutable bool used = false;
};

class ParamList {
 public:
  ParamList() = default;
  ParamList(std::vector<Param> params, std::string file)
      : params_(std::move(params)), file_(std::move(file)) {}

  const Param* find(const std::string& name) const;
  bool has(const std::string& name) const { return find(name) != nullptr; }

  double get_float(const std::string& name, double fallback) const;
  int get_int(const std::string& name, int fallback) const;
  bool get_bool(const std::string& name, bool fallback) const;
  std::string get_string(const std::string& name, const std::string& fallback) const;
  Vec3 get_point3(const std::string& name, const Vec3& fallback) const;
  std::vector<double> get_floats(const std::string& name) const;
  std::vector<int> get_ints(const std::string& name) const;
  std::vector<Vec3> get_point3s(const std::string& name) const;  // point3/vector3/normal
  std::vector<Vec2> get_point2s(const std::string& name) const;
  // The name of a "texture NAME" parameter, if that is how `name` is given.
  std::optional<std::string> get_texture(const std::string& name) const;

  // "file:line" of a parameter (or of the directive when it is absent) for messages.
  std::string where(const Param& p) const { return file_ + ":" + std::to_string(p.line); }
  const std::string& file() const { return file_; }
  const std::vector<Param>& all() const { return params_; }

 private:
  const Param& expect(const Param& p, const std::vector<std::string>& types, size_t count,
                      const char* what) const;
  std::vector<Param> params_;
  std::string file_;
};

// Reads the parameters that follow a directive's name, up to the next token that is not a
// quoted "type name" string.
ParamList parse_params(TokenStream& tokens);

}  // namespace candela::pbrt
