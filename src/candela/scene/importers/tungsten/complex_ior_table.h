// Tungsten's conductor "material" names and their RGB eta, k (complex_ior_table.cpp).
#pragma once

#include <string>
#include <vector>

#include "candela/core/math.h"

namespace candela::tungsten {

struct ComplexIor {
  std::string name;
  Vec3 eta;
  Vec3 k;
};

const std::vector<ComplexIor>& complex_ior_table();
const ComplexIor* find_complex_ior(const std::string& name);  // nullptr if unknown
std::vector<std::string> complex_ior_names();

}  // namespace candela::tungsten
