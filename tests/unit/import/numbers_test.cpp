#include "numbers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>

namespace ts::import {
namespace {

TEST(NumbersTest, ParsesFortranAndPlainNumbers) {
  EXPECT_EQ(ParseDouble(" 2.0000000E+001"), 20.0);
  EXPECT_EQ(ParseDouble("+1.5"), 1.5);
  EXPECT_EQ(ParseDouble("-7e-3 "), -7e-3);
  EXPECT_EQ(ParseFloat("9.58"), 9.58f);
}

TEST(NumbersTest, RejectsPartialAndNonFiniteNumbers) {
  for (const char* bad : {"12abc", "abc", "", " ", "inf", "-inf", "nan", "NaN", "1e400", "0x10", "+-1", "1,5"})
    EXPECT_FALSE(ParseDouble(bad).has_value()) << bad;
  EXPECT_FALSE(ParseFloat("1e39").has_value());
}

TEST(NumbersTest, OnlyEmptyAndNaNAreMissing) {
  EXPECT_TRUE(IsMissingCell(""));
  EXPECT_TRUE(IsMissingCell(" NaN"));
  EXPECT_FALSE(IsMissingCell("nan"));
  EXPECT_FALSE(IsMissingCell("0"));
}

TEST(NumbersTest, FloatsRoundTripBitForBit) {
  std::mt19937 rng(42);
  for (int i = 0; i < 200000; ++i) {
    std::uint32_t bits = static_cast<std::uint32_t>(rng());
    float f;
    std::memcpy(&f, &bits, sizeof f);
    if (!std::isfinite(f)) continue;
    std::optional<float> back = ParseFloat(FormatFloat(f));
    ASSERT_TRUE(back.has_value()) << FormatFloat(f);
    ASSERT_EQ(std::memcmp(&f, &*back, sizeof f), 0) << FormatFloat(f);
  }
}

TEST(NumbersTest, DoublesRoundTripBitForBit) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 200000; ++i) {
    std::uint64_t bits = rng();
    double d;
    std::memcpy(&d, &bits, sizeof d);
    if (!std::isfinite(d)) continue;
    std::optional<double> back = ParseDouble(FormatDouble(d));
    ASSERT_TRUE(back.has_value()) << FormatDouble(d);
    ASSERT_EQ(std::memcmp(&d, &*back, sizeof d), 0) << FormatDouble(d);
  }
}

TEST(NumbersTest, FormatsPlainDecimalsWhenShort) {
  EXPECT_EQ(FormatDouble(100000.0), "100000");
  EXPECT_EQ(FormatDouble(0.1), "0.1");
  EXPECT_EQ(FormatDouble(1e-30), "1e-30");
  EXPECT_EQ(FormatFloat(36.7f), "36.7");
}

}  // namespace
}  // namespace ts::import
