// Light path expressions (Heckbert 1990, "Adaptive radiosity textures for bidirectional ray
// tracing", SIGGRAPH '90): regular expressions over the events of a light path, written from the
// light to the eye as in Heckbert and the seed chapter. "L D? S* E" is Whitted ray tracing,
// "L (S|D)* D" what a photon map stores, "L D* E" radiosity. See docs/LPE.md for the syntax.
//
// An Expression is parsed once (errors name the column); a set of expressions is compiled once
// into one deterministic Automaton whose step() is a table lookup, so an integrator classifies a
// path as it grows without building strings:
//
//   Automaton lpe(expressions, Automaton::Direction::kEyeToLight);
//   Automaton::State s = lpe.step(lpe.start(), Event::kEye);
//   s = lpe.step(s, Event::kDiffuse);  // at each surface hit
//   if (!lpe.alive(s)) stop;           // no expression can match any longer
//   uint64_t bits = lpe.accepting(lpe.step(s, Event::kLight));  // bit i: expression i matches
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "candela/core/error.h"

namespace candela::lpe {

// The alphabet. kGlossy is a non-delta, non-diffuse lobe, kSpecular a delta lobe (mirror, smooth
// glass). An expression that never names G treats a glossy event as S (the seed's two-way split
// of reflection into diffuse and specular). kVolume is a scattering event in a participating
// medium (docs/LPE.md, `V`); index-matched `interface` surfaces are no event.
enum class Event : uint8_t {
  kLight = 0,
  kEye = 1,
  kDiffuse = 2,
  kGlossy = 3,
  kSpecular = 4,
  kVolume = 5
};
inline constexpr int kEventCount = 6;

// A set of events as a bit mask: bit static_cast<int>(e) stands for e.
using EventMask = uint8_t;
inline constexpr EventMask kAllEvents = (1u << kEventCount) - 1u;
inline constexpr EventMask event_bit(Event e) {
  return static_cast<EventMask>(1u << static_cast<int>(e));
}

char event_letter(Event e);  // 'L', 'E', 'D', 'G', 'S', 'V'
// The event of an uppercase letter; false for anything else (lowercase included).
bool event_from_letter(char letter, Event* event);

// A syntax error in an expression. what() is one line, "light path expression 'L D? Sx E':
// column 7: expected one of L E D G S . ( [ but found 'x'", followed by the expression and a caret
// under the column on two more lines. column is 1-based (in characters); source.size() + 1 when
// the error is at the end.
class LpeError : public InputError {
 public:
  LpeError(std::string_view source, int column, const std::string& reason);
  int column;
  std::string reason;  // the part of the message after "column N: "
};

// One node of an expression's syntax tree. Concatenations and alternations are flattened (no
// child of a kConcat is a kConcat, no child of a kAlternation a kAlternation) and a repeat never
// directly repeats a repeat (D** is D*, D+? is D*), so equal languages written the same way
// have equal trees.
struct Node {
  enum class Kind : uint8_t { kEvents, kConcat, kAlternation, kStar, kPlus, kOptional };
  Kind kind = Kind::kEvents;
  // kEvents: the events this atom matches, as written (a letter, '.', or a class; no G-as-S
  // mapping applied here, see effective_events()).
  EventMask events = 0;
  int column = 0;             // 1-based column of the atom's first character (for errors)
  std::vector<int> children;  // indices into Expression::nodes(); one child for the repeats
};

class Expression {
 public:
  // Parses text; throws LpeError. Whitespace is ignored. Lowercase letters are rejected with a
  // hint (the notation is exact: 'd' is not 'D').
  static Expression parse(std::string_view text);

  // Canonical form: letters in the order L E D G S inside classes, single spaces between
  // concatenated items, "|" between alternatives that are atoms and " | " otherwise, parentheses
  // only where precedence needs them. parse(to_string()) has the same language and the same
  // to_string() (round trip).
  std::string to_string() const;

  // True if the letter G appears in the expression (in a class or on its own). Otherwise every
  // glossy event is matched as if it were S.
  bool uses_glossy() const { return uses_glossy_; }
  // Makes G its own event in this expression even though the letter is not written: a render
  // with several expressions calls it on all of them when any one uses G, so that, e.g.,
  // "L .* G E" and "L .* S E" stay disjoint (docs/LPE.md).
  void distinguish_glossy() { uses_glossy_ = true; }
  // The events an atom matches once the G-as-S rule is applied: for an expression without G,
  // G matches exactly where S does.
  EventMask effective_events(const Node& atom) const;

  const std::string& source() const { return source_; }
  const std::vector<Node>& nodes() const { return nodes_; }
  int root() const { return root_; }

 private:
  friend class Parser;
  std::string source_;
  std::vector<Node> nodes_;
  int root_ = -1;
  bool uses_glossy_ = false;
};

// Up to 64 expressions compiled into one deterministic finite automaton: a Thompson (1968) NFA of
// their union with one accept tag per expression, determinised by the subset construction (Rabin
// and Scott 1959), states that cannot reach acceptance merged into kDead, then minimised by
// partition refinement (Moore 1956). States are numbered 0 .. state_count() - 1 in breadth-first
// order from start().
class Automaton {
 public:
  // kEyeToLight reads a path in the order a path tracer builds it (E, each surface event, then
  // L): it recognises the reversed languages of the expressions as written. kLightToEye reads
  // them as written (photon and light tracing).
  enum class Direction { kEyeToLight, kLightToEye };
  using State = int32_t;
  static constexpr State kDead = -1;
  static constexpr int kMaxExpressions = 64;
  // More throws InputError (the expressions blow up). Expressions written for renders have tens
  // of states; fuzz/fuzz_lpe found 90-character ones with 23 000 and 36 000 (0.5 to 0.9 s to
  // compile in Release, 30 s under the sanitizers).
  static constexpr int kMaxStates = 1 << 14;

  Automaton() : Automaton(std::span<const Expression>{}, Direction::kEyeToLight) {}
  // Throws InputError for more than kMaxExpressions expressions or more than kMaxStates states.
  Automaton(std::span<const Expression> expressions, Direction direction);
  Automaton(const Expression& expression, Direction direction)
      : Automaton(std::span<const Expression>(&expression, 1), direction) {}

  // kDead when no expression accepts anything (no expressions).
  State start() const { return start_; }
  // One table lookup; step(kDead, e) == kDead.
  State step(State s, Event e) const {
    return table_[static_cast<size_t>(s + 1) * kEventCount + static_cast<size_t>(e)];
  }
  // Bit i set if expression i matches the events read so far.
  uint64_t accepting(State s) const { return accepting_[static_cast<size_t>(s + 1)]; }
  // Some continuation is accepted by some expression. Every state but kDead is alive (dead
  // states are removed), so this is a comparison; stop extending a path when it is false.
  bool alive(State s) const { return s != kDead; }
  // Bit i set if some continuation (possibly the empty one) is accepted by expression i.
  uint64_t alive_mask(State s) const { return alive_mask_[static_cast<size_t>(s + 1)]; }

  int state_count() const { return static_cast<int>(accepting_.size()) - 1; }
  int expression_count() const { return expression_count_; }
  Direction direction() const { return direction_; }

 private:
  // Row 0 is kDead; state s lives in row s + 1, so step() needs no branch for kDead.
  std::vector<State> table_;
  std::vector<uint64_t> accepting_, alive_mask_;
  State start_ = kDead;
  int expression_count_ = 0;
  Direction direction_ = Direction::kEyeToLight;
};

}  // namespace candela::lpe
