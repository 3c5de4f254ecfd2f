#include "candela/radiosity/bounce_terms.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "candela/core/tbb_loops.h"
#include "candela/radiosity/solvers.h"

namespace candela {

bool BounceSet::contains(int64_t k) const {
  if (k < static_cast<int64_t>(head.size())) return head[static_cast<size_t>(k)];
  return cycle[static_cast<size_t>((k - static_cast<int64_t>(head.size())) %
                                   static_cast<int64_t>(cycle.size()))];
}

bool BounceSet::empty() const {
  return std::none_of(head.begin(), head.end(), [](bool b) { return b; }) &&
         std::none_of(cycle.begin(), cycle.end(), [](bool b) { return b; });
}

int64_t BounceSet::periodic_from(int shift) const {
  return std::max<int64_t>(1, static_cast<int64_t>(head.size()) - shift);
}

bool BounceSet::constant_tail() const {
  return std::all_of(cycle.begin(), cycle.end(), [&](bool b) { return b == cycle[0]; });
}

bool BounceSet::needs_terms(int shift) const {
  if (!constant_tail()) return true;
  for (int64_t j = 1; j < periodic_from(shift); ++j)
    if (contains(j + shift) != cycle[0]) return true;
  return false;
}

std::string BounceSet::describe() const {
  if (empty()) return "none";
  std::string s;
  const int64_t shown = static_cast<int64_t>(head.size() + 2 * cycle.size()) + 1;
  for (int64_t k = 0; k < shown; ++k)
    if (contains(k)) s += fmt::format("{}{}", s.empty() ? "k = " : ", ", k);
  bool more = false;
  for (size_t i = 0; i < cycle.size(); ++i) more = more || cycle[i];
  return more ? s + ", ..." : s;
}

std::vector<BounceSet> bounce_sets(const lpe::Automaton& a) {
  using lpe::Event;
  // s_k: the state after E D^k; membership of k: accepting(step(s_k, L)).
  std::vector<lpe::Automaton::State> states;
  std::map<lpe::Automaton::State, size_t> first_seen;
  lpe::Automaton::State s = a.step(a.start(), Event::kEye);
  while (!first_seen.contains(s)) {
    first_seen[s] = states.size();
    states.push_back(s);
    s = a.step(s, Event::kDiffuse);
  }
  const size_t m = first_seen[s];
  std::vector<BounceSet> sets(static_cast<size_t>(a.expression_count()));
  for (size_t i = 0; i < sets.size(); ++i)
    for (size_t k = 0; k < states.size(); ++k) {
      const bool in = (a.accepting(a.step(states[k], Event::kLight)) >> i) & 1u;
      (k < m ? sets[i].head : sets[i].cycle).push_back(in);
    }
  return sets;
}

BounceTerms::BounceTerms(const FormFactorMatrix& F, std::span<const Color> rho,
                         std::vector<Color> first)
    : F_(F), rho_(rho) {
  terms_.push_back(std::move(first));
}

const std::vector<Color>& BounceTerms::term(int j) {
  while (static_cast<int>(terms_.size()) < j) {
    const std::vector<Color>& prev = terms_.back();
    std::vector<Color> next(prev.size());
    tbb_parallel_for(size_t(0), next.size(),
                     [&](size_t i) { next[i] = rho_[i] * gather_row(F_, i, prev); });
    terms_.push_back(std::move(next));
  }
  return terms_[static_cast<size_t>(j - 1)];
}

std::vector<Color> select_reflected(const BounceSet& set, int shift,
                                    std::span<const Color> reflected, BounceTerms* terms,
                                    double tolerance, int max_terms) {
  const size_t n = reflected.size();
  std::vector<Color> out(n, Color(0.0));
  const auto add = [&](int j, double sign) {
    const std::vector<Color>& b = terms->term(j);
    for (size_t i = 0; i < n; ++i) out[i] += sign * b[i];
  };
  if (set.constant_tail()) {
    // Cofinite: B - E less the terms left out; finite: the terms kept.
    const bool tail = set.cycle[0];
    if (tail) out.assign(reflected.begin(), reflected.end());
    for (int64_t j = 1; j < set.periodic_from(shift); ++j)
      if (set.contains(j + shift) != tail) add(static_cast<int>(j), tail ? -1.0 : 1.0);
    return out;
  }
  const double scale = max_channel(reflected);
  for (int j = 1; j <= max_terms; ++j) {
    if (set.contains(j + shift)) add(j, 1.0);
    if (max_channel(terms->term(j)) <= tolerance * scale) break;
  }
  return out;
}

}  // namespace candela
