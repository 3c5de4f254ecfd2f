// The light path expression automaton (src/candela/lpe/compiler.cpp) on hand-written paths: the
// seed's expressions, both reading directions, the G-as-S rule, several expressions at once,
// early termination, and the limits.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "candela/lpe/lpe.h"

namespace candela::lpe {
namespace {

using Direction = Automaton::Direction;

Event event_of(char c) {
  Event e{};
  EXPECT_TRUE(event_from_letter(c, &e)) << c;
  return e;
}

// Runs `path`, a string of event letters in the order the automaton reads them.
Automaton::State run(const Automaton& a, std::string_view path) {
  Automaton::State s = a.start();
  for (char c : path) s = a.step(s, event_of(c));
  return s;
}

bool matches(const Automaton& a, std::string_view path) {
  return a.accepting(run(a, path)) & 1;
}

// An automaton for one expression that reads eye to light, fed the path as written (light to
// eye): the test reverses it, as a path tracer would produce it.
bool matches_written(std::string_view expression, std::string_view light_to_eye) {
  const Automaton a(Expression::parse(expression), Direction::kEyeToLight);
  return matches(a, std::string(light_to_eye.rbegin(), light_to_eye.rend()));
}

TEST(LpeAutomaton, EventLetters) {
  EXPECT_EQ(event_letter(Event::kLight), 'L');
  EXPECT_EQ(event_letter(Event::kEye), 'E');
  EXPECT_EQ(event_letter(Event::kDiffuse), 'D');
  EXPECT_EQ(event_letter(Event::kGlossy), 'G');
  EXPECT_EQ(event_letter(Event::kSpecular), 'S');
  Event e;
  EXPECT_FALSE(event_from_letter('d', &e));
  EXPECT_FALSE(event_from_letter('.', &e));
}

TEST(LpeAutomaton, WhittedSelectsAtMostOneDiffuseBounceNextToTheLight) {
  const char* kWhitted = "L D? S* E";
  EXPECT_TRUE(matches_written(kWhitted, "LE"));
  EXPECT_TRUE(matches_written(kWhitted, "LDE"));
  EXPECT_TRUE(matches_written(kWhitted, "LSE"));
  EXPECT_TRUE(matches_written(kWhitted, "LDSSSE"));
  EXPECT_FALSE(matches_written(kWhitted, "LDDE"));
  EXPECT_FALSE(matches_written(kWhitted, "LSDE"));
  EXPECT_FALSE(matches_written(kWhitted, "LDSDE"));
  EXPECT_FALSE(matches_written(kWhitted, "LDS"));  // no eye
  EXPECT_FALSE(matches_written(kWhitted, ""));
}

TEST(LpeAutomaton, SeedExpressions) {
  EXPECT_TRUE(matches_written("L D* E", "LDDDE"));  // radiosity
  EXPECT_FALSE(matches_written("L D* E", "LDSDE"));
  EXPECT_TRUE(matches_written("L S+ D E", "LSSDE"));  // caustics
  EXPECT_FALSE(matches_written("L S+ D E", "LDE"));
  EXPECT_TRUE(matches_written("L .* E", "LDSGDE"));
  EXPECT_FALSE(matches_written("L .* E", "LDSD"));
  EXPECT_TRUE(matches_written("L D E | L S E", "LSE"));
  EXPECT_FALSE(matches_written("L D E | L S E", "LDSE"));
}

TEST(LpeAutomaton, DirectionsReadOppositeEnds) {
  const Expression e = Expression::parse("L D S E");
  const Automaton from_eye(e, Direction::kEyeToLight);
  const Automaton from_light(e, Direction::kLightToEye);
  EXPECT_EQ(from_eye.direction(), Direction::kEyeToLight);
  EXPECT_TRUE(matches(from_eye, "ESDL"));
  EXPECT_FALSE(matches(from_eye, "LDSE"));
  EXPECT_TRUE(matches(from_light, "LDSE"));
  EXPECT_FALSE(matches(from_light, "ESDL"));
}

TEST(LpeAutomaton, PhotonMapPathsReadFromTheLight) {
  // Jensen's photon map stores photons on paths L (S|D)* D, traced from the light.
  const Automaton a(Expression::parse("L (S|D)* D"), Direction::kLightToEye);
  EXPECT_TRUE(matches(a, "LD"));
  EXPECT_TRUE(matches(a, "LSD"));
  EXPECT_TRUE(matches(a, "LDSDD"));
  EXPECT_FALSE(matches(a, "LS"));
  EXPECT_FALSE(matches(a, "LDS"));
  EXPECT_TRUE(matches(a, "LGD"));  // glossy counts as S
  // After "L S" some photon path can still be stored; after "D" without L, none.
  EXPECT_TRUE(a.alive(run(a, "LS")));
  EXPECT_FALSE(a.alive(run(a, "D")));
}

TEST(LpeAutomaton, GlossyCountsAsSpecularUnlessTheExpressionNamesG) {
  EXPECT_TRUE(matches_written("L S E", "LGE"));
  EXPECT_TRUE(matches_written("L D? S* E", "LDGSGE"));
  EXPECT_FALSE(matches_written("L G E", "LSE"));
  EXPECT_TRUE(matches_written("L G E", "LGE"));
  EXPECT_TRUE(matches_written("L [DG] E", "LGE"));
  EXPECT_FALSE(matches_written("L [DG] E", "LSE"));
  EXPECT_FALSE(matches_written("L [^S] E", "LGE"));  // "not specular": glossy is specular here
  EXPECT_TRUE(matches_written("L [^S] E", "LDE"));
  EXPECT_TRUE(matches_written("L [^S] G? E", "LGE"));  // names G: [^S] includes G
}

TEST(LpeAutomaton, EachExpressionHasItsOwnBitAndItsOwnGlossyRule) {
  const std::vector<Expression> expressions = {
      Expression::parse("L S E"), Expression::parse("L G E"), Expression::parse("L [DG] E"),
      Expression::parse("L .* E")};
  const Automaton a(expressions, Direction::kEyeToLight);
  EXPECT_EQ(a.expression_count(), 4);
  EXPECT_EQ(a.accepting(run(a, "EGL")), 0b1111u);
  EXPECT_EQ(a.accepting(run(a, "ESL")), 0b1001u);
  EXPECT_EQ(a.accepting(run(a, "EDL")), 0b1100u);
  EXPECT_EQ(a.accepting(run(a, "EDDL")), 0b1000u);
  EXPECT_EQ(a.accepting(run(a, "EDD")), 0u);
  EXPECT_EQ(a.alive_mask(run(a, "ED")), 0b1100u);
  EXPECT_EQ(a.alive_mask(run(a, "EDD")), 0b1000u);
  EXPECT_EQ(a.alive_mask(run(a, "EDDL")), 0b1000u);  // L .* E: an L may still follow
}

TEST(LpeAutomaton, DeadStaysDeadAndStopsPathsEarly) {
  const Automaton a(Expression::parse("L D E"), Direction::kEyeToLight);
  for (int e = 0; e < kEventCount; ++e)
    EXPECT_EQ(a.step(Automaton::kDead, static_cast<Event>(e)), Automaton::kDead);
  EXPECT_EQ(a.accepting(Automaton::kDead), 0u);
  EXPECT_EQ(a.alive_mask(Automaton::kDead), 0u);
  EXPECT_FALSE(a.alive(Automaton::kDead));
  EXPECT_TRUE(a.alive(run(a, "ED")));
  EXPECT_EQ(run(a, "ES"), Automaton::kDead);  // no suffix makes E S ... match L D E
  EXPECT_EQ(run(a, "EDD"), Automaton::kDead);
  EXPECT_EQ(run(a, "D"), Automaton::kDead);  // a path starts at the eye
  EXPECT_EQ(a.step(run(a, "EDL"), Event::kDiffuse), Automaton::kDead);
}

TEST(LpeAutomaton, MinimalStateCounts) {
  // The minimal DFA of the reversed language E D L: start, E, E D, E D L (accepting).
  EXPECT_EQ(Automaton(Expression::parse("L D E"), Direction::kEyeToLight).state_count(), 4);
  // L .* E read from the eye: start, "E ..." (waiting for L), "E ... L" (accepting, may go on).
  EXPECT_EQ(Automaton(Expression::parse("L .* E"), Direction::kEyeToLight).state_count(), 3);
  // Equivalent expressions written differently give the same automaton size.
  EXPECT_EQ(Automaton(Expression::parse("L (D|S)* E"), Direction::kEyeToLight).state_count(),
            Automaton(Expression::parse("L (D* S*)* E"), Direction::kEyeToLight).state_count());
}

TEST(LpeAutomaton, StatesAreNumberedFromTheStart) {
  const Automaton a(Expression::parse("L D? S* E"), Direction::kEyeToLight);
  EXPECT_EQ(a.start(), 0);
  for (Automaton::State s = 0; s < a.state_count(); ++s)
    for (int e = 0; e < kEventCount; ++e) {
      const Automaton::State t = a.step(s, static_cast<Event>(e));
      EXPECT_TRUE(t == Automaton::kDead || (t >= 0 && t < a.state_count()));
    }
}

TEST(LpeAutomaton, EmptySetOfExpressionsAcceptsNothing) {
  const Automaton a;
  EXPECT_EQ(a.start(), Automaton::kDead);
  EXPECT_EQ(a.state_count(), 0);
  EXPECT_EQ(a.accepting(a.step(a.start(), Event::kEye)), 0u);
  EXPECT_FALSE(a.alive(a.start()));
}

TEST(LpeAutomaton, SixtyFourExpressionsFitAndSixtyFiveDoNot) {
  // Expression i accepts exactly the paths with i diffuse bounces: L D{i} E.
  std::vector<Expression> expressions;
  std::string text = "L";
  for (int i = 0; i < 64; ++i) {
    expressions.push_back(Expression::parse(text + " E"));
    text += " D";
  }
  const Automaton a(expressions, Direction::kEyeToLight);
  std::string path = "E";
  for (int i = 0; i < 64; ++i) {
    EXPECT_EQ(a.accepting(run(a, path + "L")), uint64_t{1} << i) << i;
    path += "D";
  }
  expressions.push_back(Expression::parse("L E"));
  EXPECT_THROW(Automaton(expressions, Direction::kEyeToLight), InputError);
}

TEST(LpeAutomaton, ExponentialBlowUpIsAnInputError) {
  // From the light, "L .* D . . . ... E" with k dots must remember the last k + 1 events: the
  // minimal DFA has more than 2^k states (the classic subset-construction worst case).
  std::string text = "L .* D";
  for (int i = 0; i < 17; ++i) text += " .";
  const Expression e = Expression::parse(text);
  EXPECT_THROW(Automaton(e, Direction::kLightToEye), InputError);
  // Read the other way the same language needs only a counter.
  EXPECT_LT(Automaton(e, Direction::kEyeToLight).state_count(), 40);
}

// What fuzz/fuzz_lpe found (fuzz/regressions/lpe/): an expression whose eye-to-light automaton
// has 23 095 states took 38 s to compile in the fuzz build (a libFuzzer timeout) and 0.67 s in
// Release. Its subset construction now stops at kMaxStates (16 384) with the clear error; the
// light-to-eye automaton of the same expression is small, and the minimal DFA of a language is
// unique (Myhill-Nerode), so its 883 states (as the std::map construction before the hashing
// gave) are the check that the construction is still right.
TEST(LpeAutomaton, FuzzBlowUpIsRefusedAndItsReverseStillCompiles) {
  // (file, minimal states of the light-to-eye automaton; eye to light: 23 095 and 35 888)
  const std::pair<const char*, int> cases[] = {{"blowup_23095_states.lpe", 883},
                                               {"blowup_35888_states.lpe", 35}};
  for (const auto& [file, light_to_eye_states] : cases) {
    std::ifstream in(std::string(CANDELA_SOURCE_DIR) + "/fuzz/regressions/lpe/" + file);
    std::stringstream text;
    text << in.rdbuf();
    ASSERT_FALSE(text.str().empty()) << file;
    const Expression e = Expression::parse(text.str());
    try {
      const Automaton eye(e, Direction::kEyeToLight);
      ADD_FAILURE() << file << " compiled to " << eye.state_count() << " states";
    } catch (const InputError& error) {
      EXPECT_STREQ(error.what(),
                   "light path expressions: the automaton would have more than 16384 states; "
                   "write simpler expressions");
    }
    EXPECT_EQ(Automaton(e, Direction::kLightToEye).state_count(), light_to_eye_states) << file;
  }
}

}  // namespace
}  // namespace candela::lpe
