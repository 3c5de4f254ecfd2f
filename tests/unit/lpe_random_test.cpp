// The light path expression engine against a reference: random expressions (random syntax trees
// over the whole grammar, depth-limited, written with random spacing and redundant parentheses)
// are turned into ECMAScript std::regex patterns by this test alone, and the automaton must
// accept exactly the event strings that std::regex_match accepts, in both reading directions.
// Also: several expressions in one automaton, canonical forms keep the language (checked exactly
// on a product automaton), alive() against brute force, minimality against the table-filling
// algorithm, and state counts. All seeds are fixed.
// GCC 12 with sanitizers at -O2 warns falsely inside libstdc++'s <regex> (a known false positive,
// -Wmaybe-uninitialized in std::function moves); the pragma must precede every include.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <regex>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "candela/core/rng.h"
#include "candela/lpe/lpe.h"

namespace candela::lpe {
namespace {

using Direction = Automaton::Direction;
constexpr char kLetters[] = "LEDGS";  // in Event order
constexpr int kMaxLength = 10;

// --- a random expression, kept by the test as its own syntax tree ----------------------------

struct TestNode {
  enum Kind { kAtom, kConcat, kAlternation, kStar, kPlus, kOptional } kind = kAtom;
  std::string atom;  // kAtom: "D", ".", "[DG]" or "[^S]" as written
  std::vector<TestNode> children;
};

struct RandomExpression {
  TestNode tree;
  std::string text;          // as handed to Expression::parse
  std::string pattern;       // ECMAScript, over the letters L E D G S
  bool uses_glossy = false;  // the letter G is written somewhere
};

class Generator {
 public:
  explicit Generator(uint64_t seed) : rng_(seed, 0x5eed) {}

  // Half of them of the form L ... E, like most expressions a user writes; the top is never a
  // single atom.
  RandomExpression expression(int max_depth) {
    RandomExpression r;
    allow_glossy_ = rng_.uniform_u32(2) == 0;
    r.tree = node(max_depth, /*top=*/true);
    if (rng_.uniform_u32(2)) {
      TestNode light, eye, path;
      light.atom = "L";
      eye.atom = "E";
      path.kind = TestNode::kConcat;
      path.children = {light, std::move(r.tree), eye};
      r.tree = std::move(path);
    }
    r.text = text(r.tree, 0);
    r.pattern = pattern(r.tree);
    r.uses_glossy = r.text.find('G') != std::string::npos;
    return r;
  }

  Pcg32& rng() { return rng_; }

 private:
  char letter() {
    return allow_glossy_ ? kLetters[rng_.uniform_u32(5)] : "LEDS"[rng_.uniform_u32(4)];
  }

  // 1 to `most` distinct letters, in random order.
  std::string distinct_letters(uint32_t most) {
    std::string pool = allow_glossy_ ? "LEDGS" : "LEDS";
    for (size_t i = pool.size(); i > 1; --i)
      std::swap(pool[i - 1], pool[rng_.uniform_u32(static_cast<uint32_t>(i))]);
    return pool.substr(0, 1 + rng_.uniform_u32(std::min<uint32_t>(most, pool.size())));
  }

  TestNode node(int depth, bool top = false) {
    TestNode n;
    const uint32_t pick = depth <= 0 ? 0 : top ? 35 + rng_.uniform_u32(65) : rng_.uniform_u32(100);
    if (pick < 35) {
      const uint32_t atom = rng_.uniform_u32(10);
      if (atom < 6)
        n.atom = std::string(1, letter());
      else if (atom < 7)
        n.atom = ".";
      else if (atom < 9)
        n.atom = "[" + distinct_letters(5) + "]";
      else
        n.atom = "[^" + distinct_letters(3) + "]";  // at least 2 of 5 (1 of L E D S) left
      return n;
    }
    if (pick < 60)
      n.kind = TestNode::kConcat;
    else if (pick < 75)
      n.kind = TestNode::kAlternation;
    else if (pick < 85)
      n.kind = TestNode::kStar;
    else if (pick < 93)
      n.kind = TestNode::kPlus;
    else
      n.kind = TestNode::kOptional;
    const bool repeat = n.kind >= TestNode::kStar;
    const uint32_t count = repeat ? 1 : 2 + rng_.uniform_u32(2);
    for (uint32_t i = 0; i < count; ++i) n.children.push_back(node(depth - 1));
    return n;
  }

  std::string space() {
    const uint32_t r = rng_.uniform_u32(8);
    return r < 4 ? "" : r < 7 ? " " : "\t ";
  }

  // Written with parentheses where precedence needs them, and now and then where it does not.
  std::string text(const TestNode& n, int context /* 0 top, 1 alternative, 2 item, 3 repeated */) {
    std::string s;
    bool needs_group = false;
    switch (n.kind) {
      case TestNode::kAtom:
        s = n.atom;
        break;
      case TestNode::kConcat:
        for (const TestNode& c : n.children) s += text(c, 2) + (rng_.uniform_u32(3) ? " " : "");
        needs_group = context == 3;
        break;
      case TestNode::kAlternation:
        for (size_t i = 0; i < n.children.size(); ++i)
          s += (i ? space() + "|" + space() : "") + text(n.children[i], 1);
        needs_group = context >= 2;
        break;
      default:
        s = text(n.children[0], 3) + space() + "*+?"[n.kind - TestNode::kStar];
        break;
    }
    if (needs_group || rng_.uniform_u32(10) == 0) s = "(" + space() + s + space() + ")";
    return space() + s;
  }

  // Every operand in a non-capturing group, so precedence and quantifiers cannot mix.
  static std::string pattern(const TestNode& n) {
    std::string s;
    switch (n.kind) {
      case TestNode::kAtom:
        return n.atom == "." ? "[LEDGS]" : n.atom;
      case TestNode::kConcat:
        for (const TestNode& c : n.children) s += "(?:" + pattern(c) + ")";
        return s;
      case TestNode::kAlternation:
        for (size_t i = 0; i < n.children.size(); ++i)
          s += (i ? "|" : "") + std::string("(?:") + pattern(n.children[i]) + ")";
        return s;
      default:
        return "(?:" + pattern(n.children[0]) + ")" + "*+?"[n.kind - TestNode::kStar];
    }
  }

  Pcg32 rng_;
  bool allow_glossy_ = false;
};

// The letters an atom matches, with the G-as-S rule when the expression has no G.
std::string atom_letters(const std::string& atom, bool uses_glossy) {
  std::string listed;
  bool negated = false;
  if (atom == ".")
    listed = kLetters;
  else if (atom[0] != '[')
    listed = atom;
  else {
    negated = atom[1] == '^';
    listed = atom.substr(negated ? 2 : 1, atom.size() - (negated ? 3 : 2));
  }
  std::string matched;
  for (char c : std::string(kLetters))
    if ((listed.find(c) != std::string::npos) != negated) matched += c;
  if (!uses_glossy) {
    std::erase(matched, 'G');
    if (matched.find('S') != std::string::npos) matched += 'G';
  }
  return matched;
}

// A string the expression matches, by a random walk over its tree.
void sample(const TestNode& n, bool uses_glossy, Pcg32& rng, std::string* out) {
  switch (n.kind) {
    case TestNode::kAtom: {
      const std::string letters = atom_letters(n.atom, uses_glossy);
      *out += letters[rng.uniform_u32(static_cast<uint32_t>(letters.size()))];
      return;
    }
    case TestNode::kConcat:
      for (const TestNode& c : n.children) sample(c, uses_glossy, rng, out);
      return;
    case TestNode::kAlternation:
      sample(n.children[rng.uniform_u32(static_cast<uint32_t>(n.children.size()))], uses_glossy,
             rng, out);
      return;
    default: {
      uint32_t count = n.kind == TestNode::kPlus ? 1 : 0;
      if (n.kind == TestNode::kOptional)
        count = rng.uniform_u32(2);
      else
        while (count < 4 && rng.uniform_u32(2)) ++count;
      for (uint32_t i = 0; i < count; ++i) sample(n.children[0], uses_glossy, rng, out);
      return;
    }
  }
}

std::string uniform_string(Pcg32& rng) {
  std::string s(rng.uniform_u32(kMaxLength + 1), ' ');
  for (char& c : s) c = kLetters[rng.uniform_u32(5)];
  return s;
}

// Half the strings are sampled from the expression, a quarter are one edit away from a sample,
// a quarter are uniform; all have length 0..kMaxLength.
std::string test_string(const RandomExpression& r, Pcg32& rng, int i) {
  if (i % 4 == 3) return uniform_string(rng);
  std::string s;
  for (int attempt = 0; attempt < 8; ++attempt) {
    s.clear();
    sample(r.tree, r.uses_glossy, rng, &s);
    if (s.size() <= kMaxLength) break;
  }
  if (s.size() > kMaxLength) return uniform_string(rng);
  if (i % 4 == 2) {
    const uint32_t edit = rng.uniform_u32(3),
                   at = rng.uniform_u32(static_cast<uint32_t>(s.size()) + 1);
    const char c = kLetters[rng.uniform_u32(5)];
    if (edit == 0 && at < s.size())
      s[at] = c;
    else if (edit == 1 && s.size() < kMaxLength)
      s.insert(s.begin() + at, c);
    else if (at < s.size())
      s.erase(s.begin() + at);
  }
  return s;
}

// The reference: std::regex_match, with G read as S for an expression that has no G.
struct Reference {
  explicit Reference(const RandomExpression& r)
      : regex(r.pattern, std::regex::ECMAScript), uses_glossy(r.uses_glossy) {}
  bool matches(std::string s) const {
    if (!uses_glossy) std::replace(s.begin(), s.end(), 'G', 'S');
    return std::regex_match(s, regex);
  }
  std::regex regex;
  bool uses_glossy;
};

Event event_of(char c) {
  Event e{};
  event_from_letter(c, &e);
  return e;
}

uint64_t run(const Automaton& a, const std::string& s, bool reversed) {
  Automaton::State state = a.start();
  if (reversed)
    for (auto it = s.rbegin(); it != s.rend(); ++it) state = a.step(state, event_of(*it));
  else
    for (char c : s) state = a.step(state, event_of(c));
  return a.accepting(state);
}

std::vector<RandomExpression> random_expressions(uint64_t seed, int count) {
  Generator g(seed);
  std::vector<RandomExpression> out;
  for (int i = 0; i < count; ++i) out.push_back(g.expression(4));
  return out;
}

TEST(LpeRandom, AutomatonAgreesWithStdRegexOnFiftyExpressions) {
  const std::vector<RandomExpression> expressions = random_expressions(1990, 50);
  Pcg32 rng(7, 11);
  long matched = 0, total = 0;
  for (const RandomExpression& r : expressions) {
    SCOPED_TRACE("expression '" + r.text + "', regex " + r.pattern);
    const Expression e = Expression::parse(r.text);
    ASSERT_EQ(e.uses_glossy(), r.uses_glossy);
    const Automaton from_light(e, Direction::kLightToEye), from_eye(e, Direction::kEyeToLight);
    const Reference reference(r);
    int mismatches = 0;
    for (int i = 0; i < 10000; ++i) {
      const std::string s = test_string(r, rng, i);
      const bool expected = reference.matches(s);
      matched += expected;
      ++total;
      const bool light = run(from_light, s, false) & 1, eye = run(from_eye, s, true) & 1;
      if ((light != expected || eye != expected) && ++mismatches <= 3)
        ADD_FAILURE() << "'" << s << "' (light to eye): regex " << expected << ", light to eye "
                      << light << ", eye to light " << eye;
    }
    EXPECT_EQ(mismatches, 0);
  }
  std::printf("%ld of %ld strings match\n", matched, total);
  // The strings exercise both answers.
  EXPECT_GT(matched, total / 4);
  EXPECT_LT(matched, total - total / 10);
}

TEST(LpeRandom, EveryBitOfAMultiExpressionAutomatonAgreesWithItsRegex) {
  Generator g(2024);
  Pcg32& rng = g.rng();
  for (int group = 0; group < 10; ++group) {
    const int count = 4 + static_cast<int>(rng.uniform_u32(5));
    std::vector<RandomExpression> random;
    std::vector<Expression> parsed;
    std::vector<Reference> references;
    for (int i = 0; i < count; ++i) {
      random.push_back(g.expression(3));
      parsed.push_back(Expression::parse(random.back().text));
    }
    for (const RandomExpression& r : random) references.emplace_back(r);
    const Automaton from_light(parsed, Direction::kLightToEye);
    const Automaton from_eye(parsed, Direction::kEyeToLight);
    int mismatches = 0;
    for (int i = 0; i < 4000; ++i) {
      const std::string s = test_string(random[static_cast<size_t>(i % count)], rng, i / count);
      const uint64_t light = run(from_light, s, false), eye = run(from_eye, s, true);
      for (int k = 0; k < count; ++k) {
        const bool expected = references[static_cast<size_t>(k)].matches(s);
        if (((light >> k & 1) != expected || (eye >> k & 1) != expected) && ++mismatches <= 3)
          ADD_FAILURE() << "group " << group << ", expression " << k << " '"
                        << random[static_cast<size_t>(k)].text << "', string '" << s << "'";
      }
    }
    EXPECT_EQ(mismatches, 0) << "group " << group;
  }
}

// Exact: in the product automaton of e and parse(e.to_string()) every reachable state (all of
// them: states are numbered from the start) has both accept bits equal.
TEST(LpeRandom, CanonicalFormKeepsTheLanguageAndIsIdempotent) {
  for (const RandomExpression& r : random_expressions(1990, 50)) {
    const Expression e = Expression::parse(r.text);
    const std::string canonical = e.to_string();
    const Expression again = Expression::parse(canonical);
    EXPECT_EQ(again.to_string(), canonical) << "from '" << r.text << "'";
    const std::vector<Expression> both = {e, again};
    const Automaton a(both, Direction::kLightToEye);
    for (Automaton::State s = 0; s < a.state_count(); ++s) {
      const uint64_t bits = a.accepting(s);
      ASSERT_TRUE(bits == 0 || bits == 3) << "'" << r.text << "' and '" << canonical << "'";
    }
  }
}

// Brute force: a state is alive iff some string of length <= 6 leads from it to acceptance; for
// an automaton of at most 7 states that is exact (a shortest path to acceptance has fewer steps
// than states). alive_mask is checked bit by bit the same way.
uint64_t reachable_accepts(const Automaton& a, Automaton::State s, int length) {
  uint64_t bits = a.accepting(s);
  if (length == 0 || s == Automaton::kDead) return bits;
  for (int e = 0; e < kEventCount; ++e)
    bits |= reachable_accepts(a, a.step(s, static_cast<Event>(e)), length - 1);
  return bits;
}

TEST(LpeRandom, AliveMeansSomeContinuationIsAccepted) {
  std::vector<Expression> small = {Expression::parse("L D E"),      Expression::parse("L D? S* E"),
                                   Expression::parse("L (S|D)* D"), Expression::parse("L S+ D E"),
                                   Expression::parse("L [DG] E"),   Expression::parse("L .* E")};
  for (const RandomExpression& r : random_expressions(77, 200)) {
    Expression e = Expression::parse(r.text);
    if (Automaton(e, Direction::kEyeToLight).state_count() <= 7 &&
        Automaton(e, Direction::kLightToEye).state_count() <= 7)
      small.push_back(std::move(e));
  }
  ASSERT_GE(small.size(), 30u);
  int checked = 0;
  for (const Expression& e : small) {
    for (Direction d : {Direction::kEyeToLight, Direction::kLightToEye}) {
      const Automaton a(e, d);
      for (Automaton::State s = 0; s < a.state_count(); ++s, ++checked) {
        const uint64_t reachable = reachable_accepts(a, s, 6);
        EXPECT_EQ(a.alive(s), reachable != 0) << e.source() << ", state " << s;
        EXPECT_EQ(a.alive_mask(s), reachable) << e.source() << ", state " << s;
      }
    }
  }
  EXPECT_GT(checked, 200);
  // Several expressions in one automaton, bit by bit.
  const std::vector<Expression> three = {Expression::parse("L D E"), Expression::parse("L S E"),
                                         Expression::parse("L [DG] E")};
  const Automaton a(three, Direction::kEyeToLight);
  ASSERT_LE(a.state_count(), 8);
  for (Automaton::State s = 0; s < a.state_count(); ++s) {
    EXPECT_TRUE(a.alive(s));
    EXPECT_EQ(a.alive_mask(s), reachable_accepts(a, s, 7)) << "state " << s;
  }
}

// Myhill-Nerode table filling (independent of the compiler's Moore refinement): no two states
// of the automaton are equivalent.
void expect_minimal(const Automaton& a, const std::string& what) {
  const int n = a.state_count();
  auto index = [](Automaton::State s) { return static_cast<size_t>(s + 1); };  // kDead is 0
  std::vector<char> distinct(static_cast<size_t>((n + 1) * (n + 1)), 0);
  auto at = [&](Automaton::State p, Automaton::State q) -> char& {
    return distinct[index(p) * static_cast<size_t>(n + 1) + index(q)];
  };
  for (Automaton::State p = -1; p < n; ++p)
    for (Automaton::State q = -1; q < n; ++q) at(p, q) = a.accepting(p) != a.accepting(q);
  for (bool changed = true; changed;) {
    changed = false;
    for (Automaton::State p = -1; p < n; ++p)
      for (Automaton::State q = -1; q < n; ++q) {
        if (at(p, q)) continue;
        for (int e = 0; e < kEventCount; ++e)
          if (at(a.step(p, static_cast<Event>(e)), a.step(q, static_cast<Event>(e)))) {
            at(p, q) = 1;
            changed = true;
            break;
          }
      }
  }
  for (Automaton::State p = -1; p < n; ++p)
    for (Automaton::State q = p + 1; q < n; ++q)
      ASSERT_TRUE(at(p, q)) << what << ": states " << p << " and " << q << " are equivalent";
}

TEST(LpeRandom, AutomataAreMinimalAndSmall) {
  const std::vector<RandomExpression> expressions = random_expressions(1990, 50);
  int largest = 0;
  std::vector<Expression> parsed;
  for (const RandomExpression& r : expressions) {
    parsed.push_back(Expression::parse(r.text));
    for (Direction d : {Direction::kEyeToLight, Direction::kLightToEye}) {
      const Automaton a(parsed.back(), d);
      EXPECT_LT(a.state_count(), 1000) << r.text;
      largest = std::max(largest, a.state_count());
      if (a.state_count() <= 200) expect_minimal(a, r.text);
    }
  }
  std::printf("largest automaton of the 50 random expressions: %d states\n", largest);
  // Eight of them at once (the product): still minimal.
  const Automaton product(std::span<const Expression>(parsed.data(), 8), Direction::kEyeToLight);
  EXPECT_LT(product.state_count(), 1000);
  if (product.state_count() <= 300) expect_minimal(product, "the first 8 expressions");
}

}  // namespace
}  // namespace candela::lpe
