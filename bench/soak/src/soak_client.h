// One soak client: a SceneClient streaming a looping scene (every keyframe counted and checked
// against the scene's grid) and a Client asking a probe, a visibility and a dose query in turn,
// reconnecting after a broken connection. Every failure goes to the shared ErrorLog with the time,
// the client and the operation; stalls (no keyframe for 10 s while playing) count as errors.
//
// Thread-safety: Run is the client's own thread; the counters, the ErrorLog and the LatencyLog may
// be read from any thread while it runs.
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "soak_flags.h"

namespace ts::soak {

using Clock = std::chrono::steady_clock;

struct ErrorRecord {
  double at_s = 0;  // since the soak started
  int client = 0;
  std::string operation;  // "connect", "stream", "probe", "visibility", "dose"
  std::string message;
};

class ErrorLog {
 public:
  explicit ErrorLog(Clock::time_point start) : start_(start) {}
  void Add(int client, std::string operation, std::string message);
  std::vector<ErrorRecord> Snapshot() const;
  std::size_t size() const;

 private:
  Clock::time_point start_;
  mutable std::mutex mu_;
  std::vector<ErrorRecord> errors_;  // guarded by mu_
};

enum QueryKind { kProbe, kVisibility, kDose, kQueryKinds };
const char* QueryName(int kind);

// Query latencies in ms, per interval (Take) and since the start (All).
class LatencyLog {
 public:
  void Add(double ms);
  std::vector<double> Take();  // the ones added since the last Take
  std::vector<double> All() const;

 private:
  mutable std::mutex mu_;
  std::vector<double> interval_, all_;  // guarded by mu_
};

// Where and what: the server's address and the experiment's extent, for the queries.
struct Target {
  std::string host;
  std::uint16_t port = 0;
  std::string experiment;
  std::array<double, 3> tunnel_m{};
  double start_s = 0, end_s = 0;
};

struct Counters {
  std::atomic<std::uint64_t> keyframes{0}, keyframe_bytes{0}, reconnects{0};
  // Stalls (10 s without a keyframe), and those after which keyframes came again.
  std::atomic<std::uint64_t> stalls{0}, recoveries{0};
  std::atomic<std::int64_t> longest_gap_ns{0};  // the longest time between two keyframes
  std::array<std::atomic<std::uint64_t>, kQueryKinds> queries{};
};

class SoakClient {
 public:
  SoakClient(int index, Target target, const SoakFlags& flags, ErrorLog& errors, LatencyLog& latencies)
      : index_(index), target_(std::move(target)), flags_(flags), errors_(errors), latencies_(latencies) {}

  // Streams and asks until `stop`.
  void Run(const std::atomic<bool>& stop);
  const Counters& counters() const { return counters_; }
  // Seconds since its latest keyframe (or since its scene was opened).
  double since_keyframe_s() const;

 private:
  int index_;
  Target target_;
  const SoakFlags& flags_;
  ErrorLog& errors_;
  LatencyLog& latencies_;
  Counters counters_;
  std::atomic<std::int64_t> last_keyframe_ns_{0};  // Clock time of the latest keyframe
  std::atomic<bool> stalled_{false};               // a stall was recorded and no keyframe came since
};

}  // namespace ts::soak
