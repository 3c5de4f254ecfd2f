// The "overloaded" helper for std::visit with lambdas (cppreference, std::visit example).
#pragma once

namespace candela {
template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;
}  // namespace candela
