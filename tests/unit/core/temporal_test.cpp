#include "ts/core/temporal.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace ts::core {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

TEST(SampleAtTest, InterpolatesLinearlyBetweenSamples) {
  Series s{{0.0, 10.0}, {20.0f, 40.0f}};
  EXPECT_DOUBLE_EQ(*SampleAt(s, 2.5), 25.0);
}

TEST(SampleAtTest, ClampsOutsideTheRecord) {
  Series s{{5.0, 10.0}, {1.0f, 3.0f}};
  EXPECT_DOUBLE_EQ(*SampleAt(s, -100.0), 1.0);
  EXPECT_DOUBLE_EQ(*SampleAt(s, 100.0), 3.0);
}

TEST(SampleAtTest, SkipsADropoutInsteadOfReadingZero) {
  Series s{{0.0, 1.0, 2.0}, {10.0f, kNaN, 30.0f}};
  EXPECT_DOUBLE_EQ(*SampleAt(s, 1.0), 20.0);
}

TEST(SampleAtTest, IrregularStepsUseTheirOwnTimes) {
  Series s{{0.0, 2.0, 32.0}, {0.0f, 2.0f, 32.0f}};
  EXPECT_DOUBLE_EQ(*SampleAt(s, 17.0), 17.0);
}

TEST(SampleAtTest, AllMissingGivesNothing) {
  Series s{{0.0, 1.0}, {kNaN, kNaN}};
  EXPECT_FALSE(SampleAt(s, 0.5).has_value());
  EXPECT_FALSE(SampleAt(Series{}, 0.5).has_value());
}

}  // namespace
}  // namespace ts::core
