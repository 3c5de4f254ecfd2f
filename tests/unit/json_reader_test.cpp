// The typed JSON reader behind the scene loader: pointers, found-value text, did-you-mean.
#include "candela/scene/json_reader.h"

#include <gtest/gtest.h>

#include "candela/core/error.h"

namespace candela::scene_json {
namespace {

TEST(JsonReader, EditDistanceCountsTranspositionsAndIgnoresCase) {
  EXPECT_EQ(edit_distance("postion", "position"), 1u);  // a deletion
  EXPECT_EQ(edit_distance("phtoon", "photon"), 1u);     // a transposition
  EXPECT_EQ(edit_distance("Position", "position"), 0u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);  // the classic Levenshtein example
}

TEST(JsonReader, ClosestMatchOnlySuggestsLikelyTypos) {
  const std::vector<std::string> keys = {"type", "position", "intensity", "ambient"};
  EXPECT_EQ(closest_match("postion", keys), "position");
  EXPECT_EQ(closest_match("intensty", keys), "intensity");
  EXPECT_EQ(closest_match("colour", keys), "");  // nothing close
  EXPECT_EQ(closest_match("x", {"k"}), "");      // one letter for one letter is no hint
  EXPECT_EQ(did_you_mean("tpye", keys), "did you mean 'type'? ");
  EXPECT_EQ(did_you_mean("zzz", keys), "");
}

TEST(JsonReader, FoundTextIsCompactAndTruncated) {
  EXPECT_EQ(found_text(Json::parse("[1, 2.5, \"a\"]")), "[1,2.5,\"a\"]");
  const std::string long_text = found_text(Json(std::string(100, 'a')));
  EXPECT_EQ(long_text.size(), 60u);
  EXPECT_EQ(long_text.substr(57), "...");
  EXPECT_EQ(found_text(Json(kInfinity)), "inf");  // dump() would say null
}

TEST(JsonReader, PointersEscapeSlashAndTilde) {
  EXPECT_EQ(child_pointer("/materials", "a/b~c"), "/materials/a~1b~0c");
}

TEST(JsonReader, RangesDescribeThemselves) {
  EXPECT_EQ(greater_than(0).describe(), "a number > 0");
  EXPECT_EQ(at_least(0).describe(), "a number >= 0");
  EXPECT_EQ(closed(0, 1).describe(), "a number in [0, 1]");
  EXPECT_EQ(open(0, 180).describe(), "a number in (0, 180)");
  EXPECT_EQ(any_number().describe(), "a number");
  EXPECT_FALSE(open(0, 180).contains(180));
  EXPECT_TRUE(closed(0, 1).contains(1));
}

TEST(JsonReader, NonFiniteAndOutOfRangeNumbers) {
  FileContext context{"f.json", "/"};
  const Json inf(kInfinity);
  try {
    Node(inf, "/x", context).number();
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "f.json: /x: expected a finite number, found inf");
  }
  const Json big = Json::parse("18446744073709551615");  // 2^64 - 1, an unsigned integer
  try {
    Node(big, "/seed", context).integer(0);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "f.json: /seed: expected an integer in [0, 9223372036854775807], found "
                 "18446744073709551615");
  }
  const Json huge_float = Json::parse("1e30");
  EXPECT_THROW(Node(huge_float, "/n", context).integer(0), InputError);
}

TEST(JsonReader, DuplicateKeysInNestedArrays) {
  try {
    parse_json(R"({"shapes": [{}, {"a": [1, {"k": 1, "k": 2}]}]})", "s.json");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "s.json: /shapes/1/a/1/k: duplicate key (each key may appear once per "
                 "object)");
  }
}

}  // namespace
}  // namespace candela::scene_json
