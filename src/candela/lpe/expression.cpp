// The event alphabet and the canonical text of an expression (Expression::to_string).
#include <bit>
#include <string>
#include <string_view>

#include "candela/lpe/lpe.h"

namespace candela::lpe {

namespace {

constexpr EventMask kGlossyBit = event_bit(Event::kGlossy);
constexpr EventMask kSpecularBit = event_bit(Event::kSpecular);

// The letters of mask in the order L E D G S, after `prefix` and before `suffix` (appended one
// by one: GCC 12 warns falsely, -Wrestrict, about "[" + std::string).
std::string letters(EventMask mask, std::string_view prefix = {}, std::string_view suffix = {}) {
  std::string s(prefix);
  for (int e = 0; e < kEventCount; ++e)
    if (mask & (1u << e)) s += event_letter(static_cast<Event>(e));
  s += suffix;
  return s;
}

std::string parenthesised(const std::string& inner) {
  std::string s = "(";
  s += inner;
  s += ')';
  return s;
}

// Prints the nodes of one expression. An expression without G is printed over the alphabet
// L E D S (its G bits do not matter: a glossy event is matched as S). An expression with G whose
// atoms all give G and S the same bit has the same language without G, and is printed that way
// ("L [LEDGS] E" is "L . E"). Otherwise the text must keep a G, or reading it back would switch
// the G-as-S rule on; if the shortest form of every atom hides G (". S" for "[LEDGS] S", "[^S]"
// for "[LEDG]"), one atom is printed in its other form, which shows it: the first whose events
// include G ("[LEDGS] S"), else the first atom ("[^LEGS]" for a D).
class Printer {
 public:
  explicit Printer(const Expression& e)
      : e_(e), glossy_letter_(e.uses_glossy() && distinguishes_glossy()) {}

  std::string print() {
    std::string s = print(e_.root(), Context::kTop);
    if (glossy_letter_ && !printed_glossy_) {
      other_form_atom_ = first_atom_showing_glossy();
      s = print(e_.root(), Context::kTop);
    }
    return s;
  }

 private:
  enum class Context { kTop, kAlternative, kConcatItem, kRepeated };

  bool distinguishes_glossy() const {
    for (const Node& n : e_.nodes()) {
      const bool glossy = n.events & kGlossyBit, specular = n.events & kSpecularBit;
      if (n.kind == Node::Kind::kEvents && glossy != specular) return true;
    }
    return false;
  }

  // Nodes are stored in pre-order, the order in which they are printed.
  int first_atom_showing_glossy() const {
    int first_atom = -1;
    for (size_t i = 0; i < e_.nodes().size(); ++i) {
      const Node& n = e_.nodes()[i];
      if (n.kind != Node::Kind::kEvents) continue;
      if (n.events & kGlossyBit) return static_cast<int>(i);
      if (first_atom < 0) first_atom = static_cast<int>(i);
    }
    return first_atom;
  }

  std::string print(int index, Context context) {
    const Node& n = e_.nodes()[static_cast<size_t>(index)];
    switch (n.kind) {
      case Node::Kind::kEvents:
        return print_atom(n.events, index == other_form_atom_);
      case Node::Kind::kStar:
        return print(n.children[0], Context::kRepeated) + "*";
      case Node::Kind::kPlus:
        return print(n.children[0], Context::kRepeated) + "+";
      case Node::Kind::kOptional:
        return print(n.children[0], Context::kRepeated) + "?";
      case Node::Kind::kConcat: {
        std::string s;
        for (int child : n.children) {
          if (!s.empty()) s += ' ';
          s += print(child, Context::kConcatItem);
        }
        return context == Context::kRepeated ? parenthesised(s) : s;
      }
      case Node::Kind::kAlternation: {
        // "(S|D)" as in the seed, but "L D E | L S E": spaces when an alternative has spaces.
        bool all_atoms = true;
        for (int child : n.children)
          if (e_.nodes()[static_cast<size_t>(child)].kind == Node::Kind::kConcat) all_atoms = false;
        std::string s;
        for (int child : n.children) {
          if (!s.empty()) s += all_atoms ? "|" : " | ";
          s += print(child, Context::kAlternative);
        }
        const bool group = context == Context::kConcatItem || context == Context::kRepeated;
        return group ? parenthesised(s) : s;
      }
    }
    return {};
  }

  // A single letter, '.', or the shorter of [..] and [^..] (ties: [..]); other_form: the form
  // that shows G (only asked for in an expression with G).
  std::string print_atom(EventMask events, bool other_form) {
    const EventMask universe = glossy_letter_ ? kAllEvents : (kAllEvents & ~kGlossyBit);
    const EventMask set = events & universe;
    const EventMask complement = universe & ~set;
    std::string s;
    if (other_form) {
      s = (set & kGlossyBit) ? letters(set, "[", "]") : letters(complement, "[^", "]");
    } else if (complement == 0) {
      s.push_back('.');
    } else if (std::popcount(set) == 1) {
      s = letters(set);
    } else if (std::popcount(complement) < std::popcount(set)) {
      s = letters(complement, "[^", "]");
    } else {
      s = letters(set, "[", "]");
    }
    if (s.find('G') != std::string::npos) printed_glossy_ = true;
    return s;
  }

  const Expression& e_;
  const bool glossy_letter_;  // G is printed as a letter of its own (else folded into S)
  bool printed_glossy_ = false;
  int other_form_atom_ = -1;
};

}  // namespace

char event_letter(Event e) {
  switch (e) {
    case Event::kLight:
      return 'L';
    case Event::kEye:
      return 'E';
    case Event::kDiffuse:
      return 'D';
    case Event::kGlossy:
      return 'G';
    case Event::kSpecular:
      return 'S';
    case Event::kVolume:
      return 'V';
  }
  return '?';
}

bool event_from_letter(char letter, Event* event) {
  for (int e = 0; e < kEventCount; ++e) {
    if (event_letter(static_cast<Event>(e)) == letter) {
      *event = static_cast<Event>(e);
      return true;
    }
  }
  return false;
}

EventMask Expression::effective_events(const Node& atom) const {
  if (uses_glossy_) return atom.events;
  const EventMask without_glossy = atom.events & ~kGlossyBit;
  return (atom.events & kSpecularBit) ? (without_glossy | kGlossyBit) : without_glossy;
}

std::string Expression::to_string() const {
  return Printer(*this).print();
}

}  // namespace candela::lpe
