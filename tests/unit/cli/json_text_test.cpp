// JsonText: the CLI's --json spelling of an nlohmann-json document (compact, insertion order, the
// shortest round-trip doubles of std::to_chars, NaN and infinities as null).
#include "json_text.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace ts::cli {
namespace {

TEST(JsonTextTest, WritesCompactlyWithMembersInInsertionOrder) {
  const Json document = {{"z", 1}, {"a", {{"y", true}, {"b", nullptr}}}, {"list", Json::array({1, "two", false})}};
  EXPECT_EQ(JsonText(document), R"({"z":1,"a":{"y":true,"b":null},"list":[1,"two",false]})");
  EXPECT_EQ(JsonText(Json::object()), "{}");
  EXPECT_EQ(JsonText(Json::array()), "[]");
}

TEST(JsonTextTest, WritesDoublesInTheirShortestRoundTripForm) {
  // nlohmann's dump() would write 2.0, 100000000000000000000.0 and 1e-05 differently or longer.
  EXPECT_EQ(JsonText(Json::array({2.0, 1e20, 1e-5, 0.1, -0.0, 1234.5, 1.0 / 3})),
            "[2,1e+20,1e-05,0.1,-0,1234.5,0.3333333333333333]");
  EXPECT_EQ(JsonText(Json(20.1f)), "20.100000381469727");  // a float, widened to the double it is
}

TEST(JsonTextTest, WritesNonFiniteNumbersAsNull) {
  EXPECT_EQ(JsonText(Json::array(
                {std::nan(""), std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()})),
            "[null,null,null]");
}

TEST(JsonTextTest, WritesIntegersAndStringsAsNlohmannDoes) {
  EXPECT_EQ(JsonText(Json::array({-9223372036854775807LL - 1, 18446744073709551615ULL})),
            "[-9223372036854775808,18446744073709551615]");
  EXPECT_EQ(JsonText(Json("a\"b\\c\nd\te\x01 \xC3\xA9")), "\"a\\\"b\\\\c\\nd\\te\\u0001 \xC3\xA9\"");
  EXPECT_EQ(JsonText(Json("bad \xFF byte")), "\"bad \xEF\xBF\xBD byte\"");  // U+FFFD, never an exception
  EXPECT_EQ(JsonText({{"k\"ey", 1}}), R"({"k\"ey":1})");
}

}  // namespace
}  // namespace ts::cli
