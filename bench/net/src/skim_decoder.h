// A framing decoder for benchmark clients that must cost what a raw loopback reader costs: it
// finds frame boundaries like proto::FrameDecoder, parses small messages whole, but of a large
// keyframe it reads only the head (scene, spec version, index, time) from the frame's first
// kSkimPrefixBytes and skips the values without copying them. A large frame that is not a
// keyframe is buffered and parsed whole.
//
// The head is found by walking the protobuf fields in wire order, so it works for any encoder that
// writes Keyframe's scalar fields before its `fields` records (the server does, and so does every
// protobuf serializer, which writes fields in number order). A keyframe whose index is not within
// the prefix is buffered and parsed whole, like any other large message.
//
// Thread-safety: a plain value, used by one thread at a time.
#pragma once

#include <cstddef>
#include <deque>
#include <optional>
#include <string>
#include <string_view>

#include "ts/status.h"
#include "tunnelsight.pb.h"

namespace ts::bench {

namespace v1 = ::tunnelsight::v1;

inline constexpr std::size_t kSkimWholeBytes = 64 * 1024;  // frames up to this are parsed whole
inline constexpr std::size_t kSkimPrefixBytes = 4096;      // of a larger one, what is read

class SkimDecoder {
 public:
  // Consumes `bytes`; the first malformed frame fails the decoder (that error, now and later).
  Status Feed(std::string_view bytes);
  // The oldest complete message (a skimmed keyframe holds no fields); nullopt when none.
  std::optional<v1::Envelope> Next();
  bool failed() const { return !status_.ok(); }
  const Status& status() const { return status_; }

 private:
  enum class Mode { kHeader, kWhole, kPrefix, kSkip };
  Status Fail(Status s);
  Status FinishWhole();
  Status FinishPrefix();  // the prefix is complete: skim it, or fall back to buffering the frame

  Mode mode_ = Mode::kHeader;
  unsigned char header_[4] = {};
  std::size_t header_fill_ = 0;
  std::size_t length_ = 0;     // of the current frame's payload
  std::size_t consumed_ = 0;   // of it, so far
  std::string buffer_;         // the payload (kWhole) or its prefix (kPrefix)
  v1::Envelope skimmed_;       // the head of the keyframe being skipped (kSkip)
  std::deque<v1::Envelope> ready_;
  Status status_;
};

}  // namespace ts::bench
