#include "core/text.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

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

TEST(Text, ParseDecimalGivesStrtodsValuesAndRefusesWhatIsNotADecimalNumber) {
  // the values strtod gives (both correctly rounded), over the forms the writers use and others
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> mantissa(-10.0, 10.0);
  std::uniform_int_distribution<int> exponent(-300, 300);
  char text[400];  // %.3f of 1e300 has 304 characters
  for (int i = 0; i < 20000; ++i) {
    const double x = mantissa(random) * std::pow(10.0, exponent(random));
    for (const char* format : {"%.17g", "%.6g", "%.3f", "%.12e"}) {
      std::snprintf(text, sizeof text, format, x);
      double value = 0.0;
      ASSERT_EQ(parse_decimal(text, value), DecimalParse::kOk) << text;
      EXPECT_EQ(value, std::strtod(text, nullptr)) << text;
    }
  }
  double v = 0.0;
  for (const char* ok : {"0", "-0", "+1.5", "+.5", ".5", "5.", "1e5", "1E-5", "-2.5e+3"}) EXPECT_EQ(parse_decimal(ok, v), DecimalParse::kOk) << ok;
  EXPECT_EQ(parse_decimal("+.5", v), DecimalParse::kOk);
  EXPECT_EQ(v, 0.5);
  for (const char* bad : {"", "+", "-", "+-1", "++1", "1e", "1.2.3", " 1", "1 ", "inf", "nan", "0x1p3", "1,5", "e5", "--1"})
    EXPECT_EQ(parse_decimal(bad, v), DecimalParse::kNotANumber) << "'" << bad << "'";
  EXPECT_EQ(parse_decimal("1e999", v), DecimalParse::kOutOfRange);
  EXPECT_EQ(parse_decimal("-1e999", v), DecimalParse::kOutOfRange);
}

}  // namespace
}  // namespace wearplace
