#include "core/text.hpp"

#include <gtest/gtest.h>

namespace wearplace {
namespace {

TEST(Text, EditDistanceCountsInsertionsDeletionsSubstitutions) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("abc", ""), 3u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("spacing", "spcaing"), 2u);
}

TEST(Text, ClosestMatchSuggestsTyposOnly) {
  const std::vector<std::string> keys = {"spacing", "region", "anchor", "height"};
  EXPECT_EQ(closest_match("spcing", keys), "spacing");
  EXPECT_EQ(closest_match("Region", keys), "region");
  EXPECT_EQ(closest_match("zzzzzz", keys), "");
  EXPECT_EQ(did_you_mean("anchr", keys), " (did you mean 'anchor'?)");
  EXPECT_EQ(did_you_mean("qqq", keys), "");
}

TEST(Text, QuotedListShortensLongLists) {
  EXPECT_EQ(quoted_list({"a", "b"}), "'a', 'b'");
  EXPECT_EQ(quoted_list({"a", "b", "c"}, 2), "'a', 'b' ... and 1 more");
}

TEST(Text, AShortenedNameSuggestsTheOneCandidateItStarts) {
  EXPECT_EQ(closest_match("upper_arm", {"upper_arm_link", "forearm_link"}), "upper_arm_link");
  EXPECT_EQ(closest_match("wrist", {"wrist_1_link", "wrist_2_link"}), "");  // ambiguous
  EXPECT_EQ(closest_match("up", {"upper_arm_link"}), "");                    // too short to mean it
}

}  // namespace
}  // namespace wearplace
