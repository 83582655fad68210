// The framing codec of the tunnelsight protocol (byte layout in proto/README.md): each message is a
// 4-byte big-endian payload length, then that many bytes of a serialized tunnelsight.v1.Envelope.
// A length of zero or above the limit is an error, detected from the 4 length bytes alone, before
// any payload is buffered.
//
// No I/O: sessions and the client feed it the bytes they read. A FrameDecoder is a plain value used
// by one thread at a time; EncodeFrame is thread-safe.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <string_view>

#include "ts/status.h"
#include "tunnelsight.pb.h"

namespace ts::proto {

namespace v1 = ::tunnelsight::v1;

inline constexpr std::size_t kFrameHeaderBytes = 4;
// The largest payload either side accepts or sends: 64 MiB.
inline constexpr std::size_t kMaxMessageBytes = std::size_t{64} << 20;

// The 4-byte big-endian length header of a payload of `payload_bytes`.
// REQUIRES: payload_bytes <= 0xffffffff.
std::string EncodeLength(std::size_t payload_bytes);

// `envelope` serialized and framed. kResourceExhausted when the payload would exceed
// `max_message_bytes`, kInternal when serialization fails.
Result<std::string> EncodeFrame(const v1::Envelope& envelope, std::size_t max_message_bytes = kMaxMessageBytes);

// Incremental decoder: feed it bytes in chunks of any size, take out the messages they complete.
class FrameDecoder {
 public:
  explicit FrameDecoder(std::size_t max_message_bytes = kMaxMessageBytes);

  // Consumes all of `bytes`; every message they complete joins the ready queue, in order. The first
  // malformed frame (zero length, length over the limit, payload that is not an Envelope) fails the
  // decoder: that error is returned now and by every later call, and later bytes are ignored,
  // since a byte stream cannot be resynchronised. Messages completed before the error stay ready.
  Status Feed(std::string_view bytes);

  // The oldest complete message, removed from the queue; nullopt when none is ready.
  std::optional<v1::Envelope> Next();

  bool has_message() const { return !ready_.empty(); }
  bool failed() const { return !status_.ok(); }
  // OK, or the error that failed the decoder.
  const Status& status() const { return status_; }
  // Bytes of an incomplete frame held so far (header and payload); never above 4 + the limit.
  std::size_t buffered_bytes() const { return header_fill_ + payload_.size(); }

 private:
  Status Fail(Status status);

  std::size_t max_message_bytes_;
  unsigned char header_[kFrameHeaderBytes] = {};
  std::size_t header_fill_ = 0;
  std::optional<std::size_t> payload_length_;  // set once the header is complete
  std::string payload_;
  std::deque<v1::Envelope> ready_;
  Status status_;
};

}  // namespace ts::proto
