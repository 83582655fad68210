#include "ts/stream/keyframe_wire.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "ts/core/quantize.h"
#include "ts/proto/framing.h"

namespace ts::stream {
namespace {

// Field numbers of the messages the records are embedded in (tunnelsight.proto).
constexpr std::uint32_t kKeyframeFieldsNumber = v1::Keyframe::kFieldsFieldNumber;
constexpr std::uint32_t kEnvelopeKeyframeNumber = v1::Envelope::kKeyframeFieldNumber;
constexpr std::uint32_t kLengthDelimited = 2;

void AppendVarint(std::string& out, std::uint64_t v) {
  while (v >= 0x80) {
    out.push_back(static_cast<char>((v & 0x7f) | 0x80));
    v >>= 7;
  }
  out.push_back(static_cast<char>(v));
}

// The tag and length of a length-delimited field `number` of `length` bytes.
std::string Prefix(std::uint32_t number, std::size_t length) {
  std::string out;
  AppendVarint(out, (std::uint64_t{number} << 3) | kLengthDelimited);
  AppendVarint(out, length);
  return out;
}

std::string Float32Bytes(std::span<const float> values) {
  std::string out(values.size() * sizeof(float), '\0');
  if constexpr (std::endian::native == std::endian::little) {
    if (!values.empty()) std::memcpy(out.data(), values.data(), out.size());
  } else {
    for (std::size_t i = 0; i < values.size(); ++i) {
      const auto bits = std::bit_cast<std::uint32_t>(values[i]);
      for (std::size_t b = 0; b < 4; ++b) out[i * 4 + b] = static_cast<char>((bits >> (8 * b)) & 0xffu);
    }
  }
  return out;
}

}  // namespace

Result<std::string> EncodeFieldRecord(std::string_view name, std::string_view unit, std::span<const float> values,
                                      Encoding encoding) {
  v1::EncodedField field;
  field.set_name(std::string(name));
  field.set_unit(std::string(unit));
  field.set_encoding(ToProto(encoding));
  if (encoding == Encoding::kFloat32) {
    field.set_values(Float32Bytes(values));
  } else {
    // The quantizer refuses infinities; a field never holds one, but a frame must not fail for it.
    std::vector<float> finite(values.begin(), values.end());
    for (float& v : finite) {
      if (std::isinf(v)) v = std::copysign(std::numeric_limits<float>::max(), v);
    }
    auto q = core::Quantize(finite, encoding == Encoding::kQuant16 ? core::QuantizeBits::k16 : core::QuantizeBits::k8);
    if (!q.ok()) return Status::Internal("encoding field '" + std::string(name) + "': " + q.status().message());
    field.set_values(std::string(q->codes.begin(), q->codes.end()));
    field.set_offset(q->offset);
    field.set_scale(q->scale);
    field.set_max_abs_error(q->max_abs_error);
  }
  std::string body;
  if (!field.SerializeToString(&body)) return Status::Internal("serializing field '" + std::string(name) + "' failed");
  return Prefix(kKeyframeFieldsNumber, body.size()) + body;
}

Result<std::string> KeyframeFrameHead(const v1::Keyframe& head,
                                      std::span<const std::shared_ptr<const std::string>> records,
                                      std::size_t max_message_bytes) {
  std::string head_bytes;
  if (!head.SerializeToString(&head_bytes)) return Status::Internal("serializing a keyframe failed");
  std::size_t keyframe_bytes = head_bytes.size();
  for (const auto& r : records) keyframe_bytes += r->size();
  const std::string envelope_prefix = Prefix(kEnvelopeKeyframeNumber, keyframe_bytes);
  const std::size_t envelope_bytes = envelope_prefix.size() + keyframe_bytes;
  if (envelope_bytes > max_message_bytes || envelope_bytes > std::numeric_limits<std::uint32_t>::max()) {
    return Status::ResourceExhausted("a keyframe of " + std::to_string(envelope_bytes) +
                                     " bytes exceeds the limit of " + std::to_string(max_message_bytes) + " bytes");
  }
  std::string out;
  out.reserve(proto::kFrameHeaderBytes + envelope_prefix.size() + head_bytes.size());
  out += proto::EncodeLength(envelope_bytes);
  out += envelope_prefix;
  out += head_bytes;
  return out;
}

Result<std::string> ComposeKeyframe(const v1::Keyframe& head,
                                    std::span<const std::shared_ptr<const std::string>> records,
                                    std::size_t max_message_bytes) {
  auto out = KeyframeFrameHead(head, records, max_message_bytes);
  if (!out.ok()) return out;
  std::size_t total = out->size();
  for (const auto& r : records) total += r->size();
  out->reserve(total);
  for (const auto& r : records) *out += *r;
  return out;
}

}  // namespace ts::stream
