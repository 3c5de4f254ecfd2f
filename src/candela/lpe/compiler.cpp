// Compiles light path expressions into one minimal deterministic automaton:
//   1. Thompson (1968, "Regular expression search algorithm", CACM 11(6)) construction of an NFA
//      for the union of the expressions, each expression's final state tagged with its index;
//      read eye to light, a concatenation is built in reverse, which reverses the language.
//      For an expression without G the G-as-S rule is applied here, once: each atom's edge
//      matches G wherever it matches S (Expression::effective_events).
//   2. Subset construction (Rabin and Scott 1959, "Finite automata and their decision problems",
//      IBM J. Res. Dev. 3(2)): a DFA state is the epsilon-closed set of NFA states; its accept
//      mask is the union of the tags in it.
//   3. States from which no accept mask is reachable are merged into the dead state, so that
//      alive(s) is s != kDead.
//   4. Minimisation by partition refinement (Moore 1956, "Gedanken-experiments on sequential
//      machines"), starting from the partition by accept mask, so that two states are merged only
//      when every continuation gives them the same accept mask.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <unordered_map>
#include <utility>
#include <vector>

#include "candela/lpe/lpe.h"

namespace candela::lpe {

namespace {

struct NfaState {
  std::vector<int> epsilon;
  EventMask events = 0;  // the one labelled edge, to `next`, if events != 0
  int next = -1;
  int tag = -1;  // index of the expression this state accepts, or -1
};

struct Fragment {
  int start, end;
};

class NfaBuilder {
 public:
  int add() {
    states_.emplace_back();
    return static_cast<int>(states_.size()) - 1;
  }
  void epsilon(int from, int to) { states_[static_cast<size_t>(from)].epsilon.push_back(to); }
  NfaState& operator[](int s) { return states_[static_cast<size_t>(s)]; }
  std::vector<NfaState> take() { return std::move(states_); }

  Fragment build(const Expression& e, int index, bool reversed) {
    const Node& n = e.nodes()[static_cast<size_t>(index)];
    const int s = add(), t = add();
    switch (n.kind) {
      case Node::Kind::kEvents:
        (*this)[s].events = e.effective_events(n);
        (*this)[s].next = t;
        break;
      case Node::Kind::kConcat: {
        int last = s;
        for (size_t i = 0; i < n.children.size(); ++i) {
          const size_t k = reversed ? n.children.size() - 1 - i : i;
          const Fragment f = build(e, n.children[k], reversed);
          epsilon(last, f.start);
          last = f.end;
        }
        epsilon(last, t);
        break;
      }
      case Node::Kind::kAlternation:
        for (int child : n.children) {
          const Fragment f = build(e, child, reversed);
          epsilon(s, f.start);
          epsilon(f.end, t);
        }
        break;
      case Node::Kind::kStar:
      case Node::Kind::kPlus:
      case Node::Kind::kOptional: {
        const Fragment f = build(e, n.children[0], reversed);
        epsilon(s, f.start);
        epsilon(f.end, t);
        if (n.kind != Node::Kind::kOptional) epsilon(f.end, f.start);  // repeat
        if (n.kind != Node::Kind::kPlus) epsilon(s, t);                // skip
        break;
      }
    }
    return {s, t};
  }

 private:
  std::vector<NfaState> states_;
};

// The epsilon closure of `set`, sorted. `stack` is scratch space (kept between calls: the
// subset construction calls this once per state and event).
void close(const std::vector<NfaState>& nfa, std::vector<int>* set, std::vector<char>* seen,
           std::vector<int>* stack) {
  stack->assign(set->begin(), set->end());
  for (int s : *stack) (*seen)[static_cast<size_t>(s)] = 1;
  while (!stack->empty()) {
    const int s = stack->back();
    stack->pop_back();
    for (int t : nfa[static_cast<size_t>(s)].epsilon) {
      if ((*seen)[static_cast<size_t>(t)]) continue;
      (*seen)[static_cast<size_t>(t)] = 1;
      set->push_back(t);
      stack->push_back(t);
    }
  }
  for (int s : *set) (*seen)[static_cast<size_t>(s)] = 0;
  std::sort(set->begin(), set->end());
}

// FNV-1a over a sequence of ints: the subset construction's sorted NFA state sets and the
// partition refinement's state signatures are looked up in hash tables (not std::maps ordered
// by lexicographic comparison, which made an expression of 23 000 states take 0.67 s, most of
// it in those comparisons).
struct IntsHash {
  template <class Ints>
  size_t operator()(const Ints& ints) const {
    uint64_t h = 0xcbf29ce484222325ULL;
    for (int v : ints) {
      h ^= static_cast<uint32_t>(v);
      h *= 0x100000001b3ULL;
    }
    return static_cast<size_t>(h);
  }
};

struct Dfa {
  std::vector<std::array<int, kEventCount>> next;  // -1: no state (dead)
  std::vector<uint64_t> accepting;
};

Dfa determinise(const std::vector<NfaState>& nfa, int nfa_start) {
  Dfa dfa;
  std::unordered_map<std::vector<int>, int, IntsHash> ids;
  std::vector<std::vector<int>> sets;
  std::vector<char> seen(nfa.size(), 0);
  std::vector<int> stack;  // close()'s scratch space
  // The state of `set`, a new one (copied) the first time the set is met.
  auto intern = [&](const std::vector<int>& set) {
    if (set.empty()) return -1;
    if (const auto it = ids.find(set); it != ids.end()) return it->second;
    if (static_cast<int>(sets.size()) >= Automaton::kMaxStates)
      throw InputError(
          fmt::format("light path expressions: the automaton would have more than {} states; write "
                      "simpler expressions",
                      Automaton::kMaxStates));
    uint64_t accept = 0;
    for (int s : set)
      if (nfa[static_cast<size_t>(s)].tag >= 0)
        accept |= uint64_t{1} << nfa[static_cast<size_t>(s)].tag;
    const int id = static_cast<int>(sets.size());
    ids.emplace(set, id);
    sets.push_back(set);
    dfa.next.emplace_back();
    dfa.accepting.push_back(accept);
    return id;
  };
  std::vector<int> start = {nfa_start};
  close(nfa, &start, &seen, &stack);
  intern(start);
  std::vector<int> target;
  for (size_t d = 0; d < sets.size(); ++d) {
    for (int e = 0; e < kEventCount; ++e) {
      target.clear();
      for (int s : sets[d]) {
        const NfaState& n = nfa[static_cast<size_t>(s)];
        if (n.events & (1u << e)) target.push_back(n.next);
      }
      std::sort(target.begin(), target.end());
      target.erase(std::unique(target.begin(), target.end()), target.end());
      close(nfa, &target, &seen, &stack);
      const int id = intern(target);  // may grow sets and dfa.next
      dfa.next[d][static_cast<size_t>(e)] = id;
    }
  }
  return dfa;
}

// Sends every state that cannot reach a nonzero accept mask to -1. With the Thompson NFAs above
// every NFA state reaches an accept state (no atom matches nothing: the parser rejects empty
// classes), so every nonempty subset is live and this changes nothing; it is kept because
// alive() relies on it, and an empty atom or a new operator (intersection, complement) would
// break that silently.
void remove_dead(Dfa* dfa) {
  const size_t n = dfa->next.size();
  std::vector<std::vector<int>> predecessors(n);
  for (size_t s = 0; s < n; ++s)
    for (int t : dfa->next[s])
      if (t >= 0) predecessors[static_cast<size_t>(t)].push_back(static_cast<int>(s));
  std::vector<char> live(n, 0);
  std::vector<int> stack;
  for (size_t s = 0; s < n; ++s)
    if (dfa->accepting[s] != 0) {
      live[s] = 1;
      stack.push_back(static_cast<int>(s));
    }
  while (!stack.empty()) {
    const int s = stack.back();
    stack.pop_back();
    for (int p : predecessors[static_cast<size_t>(s)])
      if (!live[static_cast<size_t>(p)]) {
        live[static_cast<size_t>(p)] = 1;
        stack.push_back(p);
      }
  }
  for (auto& row : dfa->next)
    for (int& t : row)
      if (t >= 0 && !live[static_cast<size_t>(t)]) t = -1;
}

// Moore's partition refinement: block[s] for every state reachable from 0 (all live but
// possibly state 0 itself); returns the number of blocks. Block ids are given in order of first
// appearance, so the result does not depend on map ordering.
int minimise(const Dfa& dfa, std::vector<int>* block) {
  const size_t n = dfa.next.size();
  block->assign(n, 0);
  {
    std::map<uint64_t, int> by_accept;
    for (size_t s = 0; s < n; ++s) {
      const auto [it, inserted] =
          by_accept.try_emplace(dfa.accepting[s], static_cast<int>(by_accept.size()));
      (*block)[s] = it->second;
    }
  }
  int count = 0;
  for (int b : *block) count = std::max(count, b + 1);
  for (;;) {
    std::unordered_map<std::array<int, kEventCount + 1>, int, IntsHash> by_signature;
    std::vector<int> refined(n);
    for (size_t s = 0; s < n; ++s) {
      std::array<int, kEventCount + 1> signature;
      signature[0] = (*block)[s];
      for (int e = 0; e < kEventCount; ++e) {
        const int t = dfa.next[s][static_cast<size_t>(e)];
        signature[static_cast<size_t>(e) + 1] = t < 0 ? -1 : (*block)[static_cast<size_t>(t)];
      }
      const auto [it, inserted] =
          by_signature.try_emplace(signature, static_cast<int>(by_signature.size()));
      refined[s] = it->second;
    }
    const int refined_count = static_cast<int>(by_signature.size());
    *block = std::move(refined);
    if (refined_count == count) return count;  // refinement only splits: same count, stable
    count = refined_count;
  }
}

}  // namespace

Automaton::Automaton(std::span<const Expression> expressions, Direction direction)
    : expression_count_(static_cast<int>(expressions.size())), direction_(direction) {
  if (expressions.size() > static_cast<size_t>(kMaxExpressions))
    throw InputError(fmt::format("at most {} light path expressions fit one automaton, got {}",
                                 kMaxExpressions, expressions.size()));

  NfaBuilder builder;
  const int nfa_start = builder.add();
  for (size_t i = 0; i < expressions.size(); ++i) {
    const Fragment f =
        builder.build(expressions[i], expressions[i].root(), direction == Direction::kEyeToLight);
    builder.epsilon(nfa_start, f.start);
    builder[f.end].tag = static_cast<int>(i);
  }
  const std::vector<NfaState> nfa = builder.take();

  Dfa dfa = determinise(nfa, nfa_start);
  remove_dead(&dfa);
  std::vector<int> block;
  const int block_count = minimise(dfa, &block);

  // Number the blocks breadth-first from the start; state 0 of `dfa` is the start.
  table_.assign(kEventCount, kDead);
  accepting_.assign(1, 0);
  alive_mask_.assign(1, 0);
  const bool start_live =
      dfa.accepting[0] != 0 ||
      std::any_of(dfa.next[0].begin(), dfa.next[0].end(), [](int t) { return t >= 0; });
  if (!start_live) return;
  std::vector<int> representative(static_cast<size_t>(block_count), -1);
  for (size_t s = dfa.next.size(); s-- > 0;)
    representative[static_cast<size_t>(block[s])] = static_cast<int>(s);
  std::vector<State> number(static_cast<size_t>(block_count), kDead);
  std::vector<int> order = {block[0]};
  number[static_cast<size_t>(block[0])] = 0;
  for (size_t i = 0; i < order.size(); ++i) {
    const int s = representative[static_cast<size_t>(order[i])];
    for (int t : dfa.next[static_cast<size_t>(s)]) {
      if (t < 0) continue;
      const int b = block[static_cast<size_t>(t)];
      if (number[static_cast<size_t>(b)] != kDead) continue;
      number[static_cast<size_t>(b)] = static_cast<State>(order.size());
      order.push_back(b);
    }
  }
  start_ = 0;
  table_.resize((order.size() + 1) * kEventCount);
  accepting_.resize(order.size() + 1);
  for (size_t i = 0; i < order.size(); ++i) {
    const int s = representative[static_cast<size_t>(order[i])];
    accepting_[i + 1] = dfa.accepting[static_cast<size_t>(s)];
    for (int e = 0; e < kEventCount; ++e) {
      const int t = dfa.next[static_cast<size_t>(s)][static_cast<size_t>(e)];
      table_[(i + 1) * kEventCount + static_cast<size_t>(e)] =
          t < 0 ? kDead : number[static_cast<size_t>(block[static_cast<size_t>(t)])];
    }
  }

  // alive_mask: expression i is still possible where a state accepting i is reachable; found
  // backwards from the accepting states, one expression at a time.
  const size_t n = order.size();
  std::vector<std::vector<State>> predecessors(n + 1);
  for (size_t s = 1; s <= n; ++s)
    for (int e = 0; e < kEventCount; ++e) {
      const State t = table_[s * kEventCount + static_cast<size_t>(e)];
      if (t != kDead) predecessors[static_cast<size_t>(t + 1)].push_back(static_cast<State>(s - 1));
    }
  alive_mask_.assign(n + 1, 0);  // row 0 (kDead) stays 0
  for (int i = 0; i < expression_count_; ++i) {
    const uint64_t bit = uint64_t{1} << i;
    std::vector<State> stack;
    for (size_t s = 1; s <= n; ++s)
      if (accepting_[s] & bit) {
        alive_mask_[s] |= bit;
        stack.push_back(static_cast<State>(s - 1));
      }
    while (!stack.empty()) {
      const State s = stack.back();
      stack.pop_back();
      for (State p : predecessors[static_cast<size_t>(s + 1)])
        if (!(alive_mask_[static_cast<size_t>(p + 1)] & bit)) {
          alive_mask_[static_cast<size_t>(p + 1)] |= bit;
          stack.push_back(p);
        }
    }
  }
}

}  // namespace candela::lpe
