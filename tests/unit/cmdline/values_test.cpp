#include "ts/cmdline/values.h"

#include <gtest/gtest.h>

namespace ts::cmdline {
namespace {

TEST(CmdlineValuesTest, ANumberIsTheWholeTextAndFinite) {
  EXPECT_EQ(ParseNumber("1.5"), 1.5);
  EXPECT_EQ(ParseNumber("-3e2"), -300);
  for (const char* bad : {"", " 1", "1 ", "1x", "nan", "inf", "1,5"}) EXPECT_FALSE(ParseNumber(bad)) << bad;
}

TEST(CmdlineValuesTest, AWholeNumberHasNoSignForUnsignedTypesAndNoFraction) {
  EXPECT_EQ(ParseWhole<int>("-4"), -4);
  EXPECT_EQ(ParseWhole<unsigned>("4"), 4u);
  EXPECT_FALSE(ParseWhole<unsigned>("-4"));
  EXPECT_FALSE(ParseWhole<int>("4.0"));
  EXPECT_FALSE(ParseWhole<int>("+4"));
}

TEST(CmdlineValuesTest, RangesAreInclusiveAndTheRefusalQuotesTheText) {
  const auto n = Number("a number from 0.5 to 4", 0.5, 4);
  EXPECT_TRUE(n("0.5").ok());
  EXPECT_TRUE(n("4").ok());
  EXPECT_EQ(n("4.01").status().message(), "'4.01' is not a number from 0.5 to 4");
  const auto w = Whole<int>("1 to 3", 1, 3);
  EXPECT_EQ(*w("3"), 3);
  EXPECT_FALSE(w("0").ok());
}

TEST(CmdlineValuesTest, DimensionsAreWholeSidesJoinedByX) {
  EXPECT_EQ(ParseDimensions("640x360", 2, 1, 16384), (std::vector<int>{640, 360}));
  EXPECT_EQ(ParseDimensions("100x16x16", 3, 1, 1000), (std::vector<int>{100, 16, 16}));
  for (const char* bad : {"640", "64x", "x64", "0x10", "640x360x2"}) EXPECT_FALSE(ParseDimensions(bad, 2, 1, 16384)) << bad;
  EXPECT_FALSE(ParseDimensions("10x10", 3, 1, 1000));
  EXPECT_EQ(Dimensions("WxH", 2, 1, 64)("65x1").status().message(), "'65x1' is not WxH");
}

TEST(CmdlineValuesTest, OneOfMapsWordsToValues) {
  const auto quality = OneOf<int>({{"fast", 1}, {"full", 2}}, "fast or full");
  EXPECT_EQ(*quality("full"), 2);
  EXPECT_EQ(quality("best").status().message(), "'best' is not fast or full");
}

TEST(CmdlineValuesTest, TextRefusesOnlyTheEmptyTextAndVerbatimNothing) {
  EXPECT_EQ(Text("a file name")("").status().message(), "'' is not a file name");
  EXPECT_EQ(*Text("a file name")("a b"), "a b");
  EXPECT_EQ(*Verbatim()(""), "");
}

}  // namespace
}  // namespace ts::cmdline
