// Helpers around tunnelsight.v1.Envelope shared by the server and the client: the protocol version,
// Status <-> ErrorReply conversion and the short names of message kinds used in logs.
// Pure functions, thread-safe.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "ts/status.h"
#include "tunnelsight.pb.h"

namespace ts::proto {

namespace v1 = ::tunnelsight::v1;

// The protocol version this code speaks (Hello.protocol_version, HelloReply.protocol_version).
inline constexpr std::uint32_t kProtocolVersion = 1;

v1::ErrorCode ToErrorCode(StatusCode code);
// ERROR_CODE_UNSPECIFIED and unknown numbers read as kInternal; never returns kOk.
StatusCode FromErrorCode(v1::ErrorCode code);
// "invalid_argument", "not_found", ... (snake case, for logs).
std::string_view ErrorCodeName(v1::ErrorCode code);

// An Envelope carrying ErrorReply{code, message, field} for request `request_id`; the field is
// `field`, or the status's own field() when `field` is empty.
// REQUIRES: !status.ok().
v1::Envelope MakeErrorReply(std::uint64_t request_id, const Status& status, std::string field = {});
// The Status an ErrorReply stands for: its code, message and field.
Status StatusFromError(const v1::ErrorReply& error);

// The body's kind: its field name in tunnelsight.proto without "_request" ("hello", "probe",
// "open_scene", ...; replies keep "_reply": "probe_reply"; pushes are "keyframe" and
// "session_state"), "error", or "empty".
std::string_view KindName(const v1::Envelope& envelope);
// The experiment a request names ("" for requests that name none).
const std::string& ExperimentOf(const v1::Envelope& envelope);

}  // namespace ts::proto
