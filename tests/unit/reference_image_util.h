// The comparison of a render with a reference image now lives in the library
// (src/candela/film/reference_comparison.h); this header keeps the tests' old name for printing.
#pragma once

#include <cstdio>
#include <string>

#include "candela/film/reference_comparison.h"

namespace candela::test {

inline void print_comparison(const ReferenceComparison& c, const std::string& what) {
  std::printf("%s", describe_comparison(c, what).c_str());
}

}  // namespace candela::test
