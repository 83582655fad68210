// Streaming load on a running server: N clients (threads), each with one scene on the benchmark's
// experiment, playing fast and looping, that repeatedly seek to the next window of keyframes and
// read until they hold that whole window (or a timeout passed), counting every byte received.
// Light clients parse Envelopes (or, skimming, only keyframe heads) but do not decode values
// (light_client.h); SceneClients are the real client library, which decodes every keyframe on its
// reader thread.
//
// Thread-safety: a StreamLoad is driven by one thread; Sample() may be called while it runs.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "ts/status.h"
#include "tunnelsight.pb.h"

namespace ts::bench {

namespace v1 = ::tunnelsight::v1;

// The scene every client opens and how it walks the record.
struct StreamScenario {
  std::string experiment;
  int nx = 250, ny = 20, nz = 20;  // float32 temperature on the whole tunnel
  double lookahead_s = 30;
  double speed = 16;                    // looping
  std::size_t window = 64;              // keyframes per window; windows start every `window` keyframes
  std::chrono::milliseconds window_timeout{2'000};
  // Run the clients' threads at nice 19, so that they take only the CPU the server leaves: an
  // approximation of clients on other machines, for experiments.
  bool nice = false;
};

// kSkim: light clients that read only each keyframe's head (as cheap as a raw loopback reader);
// kLight: light clients that parse every Envelope; kSceneClient: the real client library.
enum class ClientKind { kSkim, kLight, kSceneClient };

// A kind's short name ("skim", "light", "SceneClient") and what it does, for the report.
struct ClientKindText {
  const char* name;
  const char* description;
};
ClientKindText Describe(ClientKind kind);

// Sums over the clients since they started.
struct LoadSnapshot {
  std::uint64_t bytes = 0;      // received from the socket
  std::uint64_t keyframes = 0;  // keyframe messages received
  std::uint64_t windows = 0;    // windows completed
  std::uint64_t timeouts = 0;   // windows given up after window_timeout
};

class StreamLoad {
 public:
  // Starts `clients` clients on 127.0.0.1:port and returns once every one plays its scene, client i
  // starting at window i (modulo the record). The first client's error when one cannot start.
  static Result<std::unique_ptr<StreamLoad>> Start(ClientKind kind, std::uint16_t port, const StreamScenario& scenario,
                                                   int clients);
  // Stop().
  ~StreamLoad();
  StreamLoad(const StreamLoad&) = delete;
  StreamLoad& operator=(const StreamLoad&) = delete;

  LoadSnapshot Sample() const;
  // Stops every client and joins them; the first error a client met while streaming (OK if none).
  Status Stop();
  // After Stop: the first window each client gave up on, described, for up to `at_most` clients.
  std::vector<std::string> TimeoutExamples(std::size_t at_most) const;

  struct ClientState;

 private:
  StreamLoad() = default;

  std::atomic<bool> stop_{false};
  std::vector<std::unique_ptr<ClientState>> clients_;
  std::vector<std::thread> threads_;
  bool stopped_ = false;
};

// One light client walking every window once at `scenario` (which should play slowly enough for
// the server to compute the frames it has not yet cached), so that later phases find every frame
// in the server's cache.
struct WarmPass {
  std::size_t keyframes_total = 0;      // keyframes in the record
  std::size_t keyframes_seen = 0;       // distinct keyframes received
  std::size_t max_frame_bytes = 0;      // the largest keyframe frame on the wire, header included
  std::size_t windows_timed_out = 0;
  std::string first_timeout;  // the first window it gave up on, described
  double seconds = 0;
};
Result<WarmPass> WarmFrameCache(std::uint16_t port, const StreamScenario& scenario);

// The server's status counters (ServerStatusReply), asked on a connection of its own.
Result<v1::ServerStatusReply> QueryServerStatus(std::uint16_t port);

}  // namespace ts::bench
