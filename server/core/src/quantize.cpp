#include "ts/core/quantize.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace ts::core {
namespace {

std::size_t BytesPerCode(QuantizeBits bits) { return bits == QuantizeBits::k8 ? 1 : 2; }

// Half a float ulp at magnitude m: the rounding of a decoded value to float.
double HalfFloatUlp(double m) {
  constexpr double kSmallest = 0x1p-150;  // half the smallest subnormal float
  if (!(m > 0)) return 0;
  if (m < std::numeric_limits<float>::min()) return kSmallest;
  return std::ldexp(1.0, std::ilogb(m) - 24);
}

void PutCode(QuantizedFrame& f, std::size_t i, std::uint32_t code) {
  if (f.bits == QuantizeBits::k8) {
    f.codes[i] = static_cast<std::uint8_t>(code);
  } else {
    f.codes[2 * i] = static_cast<std::uint8_t>(code & 0xFFu);
    f.codes[2 * i + 1] = static_cast<std::uint8_t>(code >> 8);
  }
}

}  // namespace

std::uint32_t QuantizedFrame::Code(std::size_t i) const {
  if (bits == QuantizeBits::k8) return codes[i];
  return static_cast<std::uint32_t>(codes[2 * i]) | (static_cast<std::uint32_t>(codes[2 * i + 1]) << 8);
}

Result<QuantizedFrame> Quantize(std::span<const float> values, QuantizeBits bits) {
  QuantizedFrame f;
  f.bits = bits;
  f.count = values.size();
  f.codes.resize(values.size() * BytesPerCode(bits));
  float lo = std::numeric_limits<float>::infinity(), hi = -lo;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const float v = values[i];
    if (std::isinf(v)) return Status::InvalidArgument("quantize: value " + std::to_string(i) + " is infinite");
    if (std::isnan(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  const std::uint32_t nan_code = NanCode(bits);
  if (!(lo <= hi)) {  // no finite value: every code is the NaN code
    for (std::size_t i = 0; i < values.size(); ++i) PutCode(f, i, nan_code);
    return f;
  }
  // Codes 0 .. top are finite; the scale is rounded up until top steps reach the maximum, so that
  // no value needs clamping and the rounding error stays within half a step.
  const double top = nan_code - 1;
  const double range = static_cast<double>(hi) - static_cast<double>(lo);
  float scale = static_cast<float>(range / top);
  while (static_cast<double>(scale) * top < range) scale = std::nextafter(scale, std::numeric_limits<float>::max());
  f.offset = lo;
  f.scale = scale;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const float v = values[i];
    std::uint32_t code = nan_code;
    if (!std::isnan(v)) {
      const double c = scale > 0 ? std::nearbyint((static_cast<double>(v) - lo) / scale) : 0.0;
      code = static_cast<std::uint32_t>(std::clamp(c, 0.0, top));
    }
    PutCode(f, i, code);
  }
  if (scale > 0) {
    const double largest = std::max(std::abs(static_cast<double>(lo)), std::abs(lo + top * scale));
    f.max_abs_error = 0.5 * static_cast<double>(scale) + HalfFloatUlp(largest);
  }
  return f;
}

Status Dequantize(const QuantizedFrame& frame, std::span<float> out) {
  if (frame.codes.size() != frame.count * BytesPerCode(frame.bits))
    return Status::InvalidArgument("dequantize: payload of " + std::to_string(frame.codes.size()) +
                                   " bytes does not hold " + std::to_string(frame.count) + " codes");
  if (out.size() != frame.count)
    return Status::InvalidArgument("dequantize: output holds " + std::to_string(out.size()) + " values, need " +
                                   std::to_string(frame.count));
  const std::uint32_t nan_code = NanCode(frame.bits);
  const double offset = frame.offset, scale = frame.scale;
  // A frame reaching the float maximum may decode its top code just above it: keep it finite.
  constexpr double kMax = std::numeric_limits<float>::max();
  for (std::size_t i = 0; i < frame.count; ++i) {
    const std::uint32_t code = frame.Code(i);
    out[i] = code == nan_code ? std::numeric_limits<float>::quiet_NaN()
                              : static_cast<float>(std::clamp(offset + static_cast<double>(code) * scale, -kMax, kMax));
  }
  return Status::Ok();
}

Result<std::vector<float>> Dequantize(const QuantizedFrame& frame) {
  std::vector<float> out(frame.count);
  TS_RETURN_IF_ERROR(Dequantize(frame, out));
  return out;
}

}  // namespace ts::core
