// A light streaming client: one blocking TCP connection to tunnelsight-server that frames and
// parses Envelopes with ts::proto (EncodeFrame, FrameDecoder) but never decodes keyframe values,
// so that what it costs is the protocol, not the viewer's work. The benchmark's load generator.
// With Framing::kSkim it does not even parse a keyframe's values into a message: it reads the
// head and skips the rest (skim_decoder.h), costing what a raw loopback reader costs.
//
// Thread-safety: one thread drives a LightClient; bytes_received() may be read from any thread.
// Failure: a broken connection, a framing error or an ErrorReply is a Status; after a transport
// error the client is unusable.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "skim_decoder.h"
#include "throughput.h"
#include "ts/proto/framing.h"
#include "ts/status.h"

namespace ts::bench {

namespace v1 = ::tunnelsight::v1;

class LightClient {
 public:
  using Clock = std::chrono::steady_clock;
  using PushSink = std::function<void(const v1::Envelope& push)>;
  enum class Framing { kParse, kSkim };

  // Connects to 127.0.0.1:port and does the handshake (Hello, HelloReply) within `timeout`.
  static Result<std::unique_ptr<LightClient>> Connect(std::uint16_t port, std::chrono::milliseconds timeout,
                                                     Framing framing = Framing::kParse);
  ~LightClient();
  LightClient(const LightClient&) = delete;
  LightClient& operator=(const LightClient&) = delete;

  // Frames and sends `request` under a fresh request id; that id.
  Result<std::uint64_t> Send(v1::Envelope request);
  // The next message, waiting until `deadline` (or up to kWaitSlice after it); nullopt when none is
  // complete by then.
  Result<std::optional<v1::Envelope>> Next(Clock::time_point deadline);
  // Sends `request` and reads until its reply (within `timeout`), handing pushes read meanwhile to
  // `on_push`. An ErrorReply for it is its Status.
  Result<v1::Envelope> Call(v1::Envelope request, const PushSink& on_push, std::chrono::milliseconds timeout);

  // Every byte read from the socket so far.
  std::uint64_t bytes_received() const { return bytes_received_.load(std::memory_order_relaxed); }

 private:
  static constexpr std::chrono::milliseconds kWaitSlice{20};
  LightClient(int fd, Framing framing) : fd_(fd), framing_(framing), buffer_(kReadBufferBytes) {}
  std::optional<v1::Envelope> Ready();
  bool Failed(Status& why) const;
  void Feed(std::string_view bytes);

  int fd_ = -1;
  std::uint64_t next_id_ = 1;
  Framing framing_;
  proto::FrameDecoder decoder_;  // kParse
  SkimDecoder skimmer_;          // kSkim
  std::vector<char> buffer_;
  std::atomic<std::uint64_t> bytes_received_{0};
};

}  // namespace ts::bench
