#include "ts/core/quantize.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace ts::core {
namespace {

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();

// The largest |decoded - input| over the finite inputs.
double WorstError(const std::vector<float>& in, const std::vector<float>& out) {
  double worst = 0;
  for (std::size_t i = 0; i < in.size(); ++i)
    if (!std::isnan(in[i])) worst = std::max(worst, std::abs(static_cast<double>(out[i]) - in[i]));
  return worst;
}

std::vector<float> RandomField(std::size_t n, float lo, float hi, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(lo, hi);
  std::vector<float> v(n);
  for (auto& x : v) x = u(rng);
  return v;
}

TEST(QuantizeTest, SixteenBitErrorStaysWithinTheStatedBound) {
  const auto in = RandomField(10000, 11.1f, 1100.0f, 1);
  auto q = Quantize(in, QuantizeBits::k16);
  ASSERT_TRUE(q.ok());
  const auto out = *Dequantize(*q);
  EXPECT_LE(WorstError(in, out), q->max_abs_error);
  EXPECT_NEAR(q->max_abs_error, (1100.0 - 11.1) / 65534 / 2, 1e-4);
}

TEST(QuantizeTest, EightBitErrorStaysWithinTheStatedBoundAndNearlyReachesIt) {
  const auto in = RandomField(10000, 0.0f, 20.95f, 2);
  auto q = Quantize(in, QuantizeBits::k8);
  const auto out = *Dequantize(*q);
  const double worst = WorstError(in, out);
  EXPECT_LE(worst, q->max_abs_error);
  EXPECT_GT(worst, 0.9 * q->scale / 2);  // the bound is tight, not a loose guess
}

TEST(QuantizeTest, PayloadIsOneOrTwoBytesPerValue) {
  const auto in = RandomField(1000, -5, 5, 3);
  EXPECT_EQ(Quantize(in, QuantizeBits::k8)->payload_bytes(), 1000u);
  EXPECT_EQ(Quantize(in, QuantizeBits::k16)->payload_bytes(), 2000u);
}

TEST(QuantizeTest, NanKeepsTheReservedCodeAndComesBackAsNan) {
  const std::vector<float> in{1.0f, kNan, 3.0f, kNan};
  auto q = Quantize(in, QuantizeBits::k8);
  EXPECT_EQ(q->Code(1), NanCode(QuantizeBits::k8));
  const auto out = *Dequantize(*q);
  EXPECT_TRUE(std::isnan(out[1]) && std::isnan(out[3]));
  EXPECT_FLOAT_EQ(out[0], 1.0f);
  EXPECT_FLOAT_EQ(out[2], 3.0f);
}

TEST(QuantizeTest, FiniteValuesNeverUseTheNanCode) {
  const std::vector<float> in{0.0f, 1.0f, 0.99999f, 1.0f};
  auto q = Quantize(in, QuantizeBits::k16);
  for (std::size_t i = 0; i < in.size(); ++i) EXPECT_LT(q->Code(i), NanCode(QuantizeBits::k16));
}

TEST(QuantizeTest, ExtremesDecodeToThemselves) {
  const std::vector<float> in{-40.5f, 7.25f, 1350.0f};
  const auto out = *Dequantize(*Quantize(in, QuantizeBits::k8));
  EXPECT_FLOAT_EQ(out[0], -40.5f);
  EXPECT_NEAR(out[2], 1350.0f, 1e-3);
}

TEST(QuantizeTest, ConstantFrameHasZeroScaleAndDecodesExactly) {
  const std::vector<float> in(50, 20.95f);
  auto q = Quantize(in, QuantizeBits::k8);
  EXPECT_EQ(q->scale, 0.0f);
  EXPECT_EQ(q->max_abs_error, 0.0);
  EXPECT_EQ((*Dequantize(*q))[7], 20.95f);
}

TEST(QuantizeTest, AllNanFrameDecodesToAllNan) {
  const std::vector<float> in(5, kNan);
  const auto out = *Dequantize(*Quantize(in, QuantizeBits::k16));
  for (float v : out) EXPECT_TRUE(std::isnan(v));
}

TEST(QuantizeTest, EmptyFrameIsEmpty) {
  auto q = Quantize({}, QuantizeBits::k16);
  ASSERT_TRUE(q.ok());
  EXPECT_TRUE(Dequantize(*q)->empty());
}

TEST(QuantizeTest, InfiniteValueIsRefused) {
  const std::vector<float> in{1.0f, std::numeric_limits<float>::infinity()};
  auto q = Quantize(in, QuantizeBits::k16);
  ASSERT_FALSE(q.ok());
  EXPECT_EQ(q.status().code(), StatusCode::kInvalidArgument);
}

TEST(QuantizeTest, FullFloatRangeStaysFiniteAndWithinTheBound) {
  const float big = std::numeric_limits<float>::max();
  const std::vector<float> in{-big, 0.0f, big, big * 0.3f};
  auto q = Quantize(in, QuantizeBits::k16);
  const auto out = *Dequantize(*q);
  for (float v : out) EXPECT_TRUE(std::isfinite(v));
  EXPECT_LE(WorstError(in, out), q->max_abs_error);
}

TEST(QuantizeTest, TinyRangeFarFromZeroKeepsTheBoundHonest) {
  // The range is a few float ulps: the float rounding of the decoded value dominates scale / 2.
  const std::vector<float> in{1000.0f, std::nextafter(1000.0f, 2000.0f), std::nextafter(1000.0f, 0.0f)};
  auto q = Quantize(in, QuantizeBits::k16);
  EXPECT_LE(WorstError(in, *Dequantize(*q)), q->max_abs_error);
}

TEST(QuantizeTest, MismatchedOutputSizeIsRefused) {
  auto q = Quantize(std::vector<float>{1, 2, 3}, QuantizeBits::k8);
  std::vector<float> out(2);
  EXPECT_EQ(Dequantize(*q, out).code(), StatusCode::kInvalidArgument);
}

TEST(QuantizeTest, TruncatedPayloadIsRefused) {
  auto q = *Quantize(std::vector<float>{1, 2, 3}, QuantizeBits::k16);
  q.codes.pop_back();
  EXPECT_FALSE(Dequantize(q).ok());
}

}  // namespace
}  // namespace ts::core
