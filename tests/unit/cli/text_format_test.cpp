// The readable tables' number and column formatting (text_format.h, ts/text_pad.h): the bytes the
// snprintf buffers wrote before fmt replaced them.
#include "text_format.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ts/text_pad.h"

namespace ts::cli {
namespace {

TEST(FixedTest, WritesTheDecimalsAskedFor) {
  EXPECT_EQ(Fixed(1.005, 2), "1.00");  // the double just below 1.005, rounded as printf does
  EXPECT_EQ(Fixed(2.5, 0), "2");       // ties to even, as printf
  EXPECT_EQ(Fixed(-0.04, 1), "-0.0");
  EXPECT_EQ(Fixed(1234.5678), "1234.57");
}

TEST(FixedTest, NotFiniteIsADash) {
  EXPECT_EQ(Fixed(std::nan(""), 2), "-");
  EXPECT_EQ(Fixed(std::numeric_limits<double>::infinity(), 2), "-");
}

TEST(TextPadTest, PadsByBytesAsPrintfDid) {
  EXPECT_EQ(PadRight("ab", 5), "ab   ");
  EXPECT_EQ(PadLeft("ab", 5), "   ab");
  // "é" is two bytes: "%-5s" gave three spaces, not four.
  EXPECT_EQ(PadRight("\xc3\xa9", 5), "\xc3\xa9   ");
  EXPECT_EQ(PadLeft("\xc3\xa9", 5), "   \xc3\xa9");
  EXPECT_EQ(PadRight("longer than five", 5), "longer than five");
  EXPECT_EQ(PadLeft("", 0), "");
}

}  // namespace
}  // namespace ts::cli
