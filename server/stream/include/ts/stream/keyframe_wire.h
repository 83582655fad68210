// The bytes of a Keyframe on the wire, built so that a field's values are encoded once and then
// shared by every connection that sends them:
//   - EncodeFieldRecord turns one field's float values into a serialized EncodedField (float32 as
//     little-endian IEEE-754; QUANT16 / QUANT8 through core::Quantize, with its offset, scale and
//     stated worst-case error), already wrapped as field 6 of a Keyframe (tag and length);
//   - ComposeKeyframe frames an Envelope{keyframe} from a Keyframe holding everything but its
//     fields plus those records, copying each record's bytes once. Protobuf's wire format makes the
//     concatenation the same message as if the fields had been set one by one;
//   - KeyframeFrameHead gives only the bytes before the records (length header, Envelope tag and
//     length, the Keyframe's own fields), so that a sender can write head + records without
//     copying the records (ts::net::PushChannel::PushParts).
// Pure functions, thread-safe.
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "ts/status.h"
#include "ts/stream/scene_spec.h"
#include "tunnelsight.pb.h"

namespace ts::stream {

// One field's record: "name" with "unit", `values` (one per grid point, NaN unknown) in `encoding`.
// kInternal when the quantizer refuses the values (it never should: infinities are clamped first).
Result<std::string> EncodeFieldRecord(std::string_view name, std::string_view unit, std::span<const float> values,
                                      Encoding encoding);

// The first bytes of ComposeKeyframe's frame, up to (not including) the records: the frame is these
// followed by every record in order. Same errors as ComposeKeyframe.
Result<std::string> KeyframeFrameHead(const v1::Keyframe& head,
                                      std::span<const std::shared_ptr<const std::string>> records,
                                      std::size_t max_message_bytes);

// The frame (length header included) of Envelope{request_id 0, keyframe: `head` + `records`}.
// REQUIRES: head has no fields. kResourceExhausted when it exceeds `max_message_bytes`.
Result<std::string> ComposeKeyframe(const v1::Keyframe& head,
                                    std::span<const std::shared_ptr<const std::string>> records,
                                    std::size_t max_message_bytes);

}  // namespace ts::stream
