// Light path expression parser (src/candela/lpe/parser.cpp, expression.cpp): canonical forms
// and their round trip, the syntax tree, and the column of every kind of syntax error.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "candela/lpe/lpe.h"

namespace candela::lpe {
namespace {

struct RoundTrip {
  const char* text;
  const char* canonical;
};

// Inputs and their canonical forms, written out by hand from the rules in lpe.h / docs/LPE.md.
const RoundTrip kRoundTrips[] = {
    {"L D? S* E", "L D? S* E"},  // Whitted (the seed)
    {"L (S|D)* D E", "L (S|D)* D E"},
    {"L (S|D)* D", "L (S|D)* D"},  // what a photon map stores
    {"L D* E", "L D* E"},          // radiosity
    {"L S+ D E", "L S+ D E"},      // caustics
    {"L D E", "L D E"},
    {"L .* E", "L .* E"},
    {"L [DG]+ E", "L [DG]+ E"},
    {"L [DG] E", "L [DG] E"},
    {"LDE", "L D E"},
    {"  L  ( D | S ) *E ", "L (D|S)* E"},
    {"L\tD\nE", "L D E"},
    {"((L))((D))E", "L D E"},
    {"L (D E)", "L D E"},
    {"L (D (S|G)+)* E", "L (D (S|G)+)* E"},
    {"L D E|L S E", "L D E | L S E"},
    {"(L|E)|D", "L|E|D"},
    {"L ((D|S)|G) E", "L (D|S|G) E"},
    {"L (D|S E)", "L (D | S E)"},
    {"(L D E)*", "(L D E)*"},
    {"L D** E", "L D* E"},
    {"L D+? E", "L D* E"},
    {"L D?? E", "L D? E"},
    {"L (D*)+ E", "L D* E"},
    {"L ((D+)+)+ E", "L D+ E"},
    {"L [SD] E", "L [DS] E"},
    {"L [DD] E", "L D E"},
    {"L [ D S ] E", "L [DS] E"},
    {"L [^S] E", "L [^S] E"},
    {"L [^D]* D E", "L [^D]* D E"},
    {"L [LEDSV] E", "L . E"},         // the whole alphabet of an expression without G
    {"L [LEDGSV] E", "L . E"},        // G and S alike in every atom: the same language without G
    {"L [LEDS] E", "L [^V] E"},       // all but volume scattering
    {"L [DGS] E", "L [DS] E"},        // likewise
    {"L [LEDV] E", "L [^S] E"},       // without G: the complement in L E D S V
    {"L [LEDV] G E", "L [^GS] G E"},  // with G: the complement in L E D G S V
    {"[LEDGS] S", "[LEDGS] S"},       // "." would lose the G and let S match glossy events
    {"[LEDG] S", "[LEDG] S"},         // "[^S]" likewise
    {"[^LEGS] S", "[^LEGS] S"},       // a D written with G, which keeps S from matching G
    {"L S+ D (S|D)* E", "L S+ D (S|D)* E"},  // docs/LPE.md
    {"L D D+ E", "L D D+ E"},
    {"L [^S]* E", "L [^S]* E"},
    {"E", "E"},
    {".", "."},
};

TEST(LpeParser, CanonicalFormsOfHandWrittenExpressions) {
  for (const RoundTrip& r : kRoundTrips) {
    const Expression e = Expression::parse(r.text);
    EXPECT_EQ(e.to_string(), r.canonical) << "input '" << r.text << "'";
    EXPECT_EQ(e.source(), r.text);
  }
}

TEST(LpeParser, CanonicalFormIsIdempotent) {
  for (const RoundTrip& r : kRoundTrips) {
    const std::string once = Expression::parse(r.text).to_string();
    EXPECT_EQ(Expression::parse(once).to_string(), once) << "input '" << r.text << "'";
  }
}

TEST(LpeParser, UsesGlossyMeansTheLetterGIsWritten) {
  EXPECT_FALSE(Expression::parse("L D? S* E").uses_glossy());
  EXPECT_FALSE(Expression::parse("L .* E").uses_glossy());
  EXPECT_FALSE(Expression::parse("L [^S] E").uses_glossy());
  EXPECT_TRUE(Expression::parse("L G E").uses_glossy());
  EXPECT_TRUE(Expression::parse("L [DG] E").uses_glossy());
  EXPECT_TRUE(Expression::parse("L [^G] E").uses_glossy());
}

TEST(LpeParser, TreeIsFlattenedAndInPreOrder) {
  const Expression e = Expression::parse("L ((D) (S|(G|D)))* E");
  // concat(L, star(concat(D, alternation(S, G, D))), E)
  const std::vector<Node>& n = e.nodes();
  ASSERT_EQ(e.root(), 0);
  ASSERT_EQ(n.size(), 10u);
  EXPECT_EQ(n[0].kind, Node::Kind::kConcat);
  EXPECT_EQ(n[0].children, (std::vector<int>{1, 2, 9}));
  EXPECT_EQ(n[1].events, event_bit(Event::kLight));
  EXPECT_EQ(n[1].column, 1);
  EXPECT_EQ(n[2].kind, Node::Kind::kStar);
  EXPECT_EQ(n[2].children, (std::vector<int>{3}));
  EXPECT_EQ(n[3].kind, Node::Kind::kConcat);
  EXPECT_EQ(n[3].children, (std::vector<int>{4, 5}));
  EXPECT_EQ(n[5].kind, Node::Kind::kAlternation);
  EXPECT_EQ(n[5].children, (std::vector<int>{6, 7, 8}));
  EXPECT_EQ(n[7].events, event_bit(Event::kGlossy));
  EXPECT_EQ(n[7].column, 12);
  EXPECT_EQ(n[9].events, event_bit(Event::kEye));
  EXPECT_EQ(n[9].column, 20);
}

TEST(LpeParser, GlossyCountsAsSpecularOnlyWithoutG) {
  const Expression without = Expression::parse("L S E");
  const Expression with = Expression::parse("L S G E");
  const Node& s_without = without.nodes()[2];
  const Node& s_with = with.nodes()[2];
  EXPECT_EQ(without.effective_events(s_without),
            event_bit(Event::kSpecular) | event_bit(Event::kGlossy));
  EXPECT_EQ(with.effective_events(s_with), event_bit(Event::kSpecular));
}

// --- errors --------------------------------------------------------------------------------

struct BadInput {
  const char* text;
  int column;
  const char* reason;
};

const BadInput kBadInputs[] = {
    {"", 1, "empty expression: expected one of L E D G S V . ( ["},
    {"   ", 4, "empty expression: expected one of L E D G S V . ( ["},
    {"L D? Sx E", 7, "expected one of L E D G S V . ( [ but found 'x'"},
    {"L d E", 3,
     "expected one of L E D G S V . ( [ but found 'd' (event letters are uppercase: did you mean "
     "'D'?)"},
    {"L (D E", 7, "missing ')' to close the '(' at column 3"},
    {"L D) E", 4, "unbalanced ')': no '(' before it"},
    {")", 1, "unbalanced ')': no '(' before it"},
    {"L () E", 4, "empty group: expected one of L E D G S V . ( [ before ')'"},
    {"L (D|) E", 6, "expected one of L E D G S V . ( [ but found ')'"},
    {"* L", 1, "'*' has nothing to repeat: expected one of L E D G S V . ( [ before it"},
    {"L (+D) E", 4, "'+' has nothing to repeat: expected one of L E D G S V . ( [ before it"},
    {"L | ? E", 5, "'?' has nothing to repeat: expected one of L E D G S V . ( [ before it"},
    {"L | | E", 5, "expected one of L E D G S V . ( [ before '|' (an alternative is empty)"},
    {"| L", 1, "expected one of L E D G S V . ( [ before '|' (an alternative is empty)"},
    {"L |", 4, "expected one of L E D G S V . ( [ but found the end"},
    {"L [] E", 4, "empty class: expected one of L E D G S V before ']'"},
    {"L [^] E", 5, "empty class: expected one of L E D G S V before ']'"},
    {"L [DX] E", 5, "expected one of L E D G S V ] but found 'X'"},
    {"L [D.] E", 5, "expected one of L E D G S V ] but found '.'"},
    {"L [s] E", 4,
     "expected one of L E D G S V ] but found 's' (event letters are uppercase: did you mean "
     "'S'?)"},
    {"L [D E", 7, "missing ']' to close the '[' at column 3"},
    {"L ] E", 3, "expected one of L E D G S V . ( [ but found ']'"},
    {"L [^LEDGSV] E", 3, "class matches no event"},
    {"L [^LEDSV] E", 3,
     "class matches no event (the expression names no G, so a glossy event counts as S)"},
    {"L D E \xC3\xA9", 7, "expected one of L E D G S V . ( [ but found '\xC3\xA9'"},  // é
    {"L \xC3\xA9", 3, "expected one of L E D G S V . ( [ but found '\xC3\xA9'"},
};

TEST(LpeParser, ErrorsNameTheColumn) {
  for (const BadInput& b : kBadInputs) {
    try {
      (void)Expression::parse(b.text);
      ADD_FAILURE() << "'" << b.text << "' parsed";
    } catch (const LpeError& e) {
      EXPECT_EQ(e.column, b.column) << "'" << b.text << "': " << e.what();
      EXPECT_EQ(e.reason, b.reason) << "'" << b.text << "'";
    }
  }
}

TEST(LpeParser, ErrorMessageHasTheExpressionAndACaret) {
  try {
    (void)Expression::parse("L D? Sx E");
    FAIL() << "parsed";
  } catch (const InputError& e) {  // an LpeError is an InputError: the CLI reports it
    EXPECT_STREQ(e.what(),
                 "light path expression 'L D? Sx E': column 7: expected one of L E D G S V . ( [ "
                 "but found 'x'\n"
                 "  L D? Sx E\n"
                 "        ^");
  }
}

TEST(LpeParser, GlossyClassIsValidWhenTheExpressionNamesG) {
  const Expression e = Expression::parse("L [^LEDSV] G E");  // [^LEDSV] is G here
  EXPECT_EQ(e.to_string(), "L G G E");
}

TEST(LpeParser, DeepNestingIsAnErrorNotACrash) {
  EXPECT_NO_THROW((void)Expression::parse(std::string(200, '(') + "D" + std::string(200, ')')));
  try {
    (void)Expression::parse(std::string(201, '(') + "D" + std::string(201, ')'));
    FAIL() << "parsed";
  } catch (const LpeError& e) {
    EXPECT_EQ(e.column, 201);
  }
}

}  // namespace
}  // namespace candela::lpe
