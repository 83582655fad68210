// Quantizing a frame's float32 values to 16 or 8 bits for the wire: a per-frame offset and scale,
// value = offset + code * scale, with the top code reserved for NaN (unknown), so that a hole in a
// field survives the trip. The encoder states the worst-case error of the frame it encodes.
//
// Promises:
// - Every finite input decodes to within `max_abs_error` of itself: scale / 2 (the rounding to the
//   nearest code) plus half a float ulp of the largest decoded magnitude (decoding yields floats).
// - NaN encodes to the reserved code and decodes to NaN; finite values never decode to NaN.
// - offset and scale are float32, exactly what a wire header carries; Dequantize does the
//   multiply-add in double and rounds once (a decoder working in float adds its own rounding).
// - A constant frame has scale 0 and decodes exactly; an all-NaN frame decodes to all NaN.
// Errors: kInvalidArgument for an infinite value (frames are clamped to the float range before
// encoding, so one is a caller's bug). Pure functions: no shared state, safe from any thread.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "ts/status.h"

namespace ts::core {

enum class QuantizeBits { k8 = 8, k16 = 16 };

// The reserved NaN code and the number of codes left for finite values (0 .. kNanCode - 1).
constexpr std::uint32_t NanCode(QuantizeBits bits) { return bits == QuantizeBits::k8 ? 0xFFu : 0xFFFFu; }

struct QuantizedFrame {
  QuantizeBits bits = QuantizeBits::k16;
  float offset = 0;          // the value of code 0
  float scale = 0;           // the value step between codes (>= 0)
  double max_abs_error = 0;  // the bound above, stated by the encoder
  std::size_t count = 0;     // number of values
  // `count` codes, one byte each (8-bit) or two bytes little-endian (16-bit): the wire payload.
  std::vector<std::uint8_t> codes;

  std::uint32_t Code(std::size_t i) const;
  // Bytes of the payload alone (count or 2 * count).
  std::size_t payload_bytes() const { return codes.size(); }
};

// `values` quantized to `bits`. The range is the finite values' [min, max]; offset is the largest
// float not above min and scale the smallest float step that covers max within the finite codes.
Result<QuantizedFrame> Quantize(std::span<const float> values, QuantizeBits bits);

// The values of `frame`, NaN at the reserved code. `out` must hold frame.count floats
// (kInvalidArgument otherwise, or when the payload's size does not match count and bits).
Status Dequantize(const QuantizedFrame& frame, std::span<float> out);
Result<std::vector<float>> Dequantize(const QuantizedFrame& frame);

}  // namespace ts::core
