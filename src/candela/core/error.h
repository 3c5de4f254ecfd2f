// Errors are values with context: the file, the JSON pointer, what was expected, what was found.
#pragma once

#include <stdexcept>
#include <string>

namespace candela {

// An error caused by the user's input (scene file, command line, mesh file). The CLI prints
// what() as one line and exits with status 1; it is never an assert.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

// Invariant check for programming errors (never for user input).
[[noreturn]] void check_failed(const char* expr, const char* file, int line);
#define CANDELA_CHECK(expr) \
  ((expr) ? static_cast<void>(0) : ::candela::check_failed(#expr, __FILE__, __LINE__))

}  // namespace candela
