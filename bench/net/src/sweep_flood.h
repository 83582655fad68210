// The attack of issue 15, finding 2, shared by the fairness benchmark (fairness_main.cpp) and the
// hostile suite (tests/hostile): sweeps at the server's limits, pipelined on raw connections that
// never read their replies, and the server's CPU time from /proc.
// A SweepFlood is used by one thread.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "ts/core/experiment.h"
#include "ts/status.h"
#include "tunnelsight.pb.h"

namespace ts::bench {

namespace v1 = ::tunnelsight::v1;

struct SweepAtLimits {
  v1::Envelope request;        // a SweepRequest (request id 0: the flood numbers them)
  std::size_t departures = 0;
  std::size_t steps_per_walk = 0;  // sub-steps of one departure's walk, as the server cuts it
};

// A sweep of `experiment` whose departures walk 95 % of core::kMaxSweepSteps sub-steps in all: the
// tunnel's length at 1 m/s along its axis at 1.6 m, starts spread over the record.
Result<SweepAtLimits> SweepAtTheLimits(const core::Experiment& experiment);

class SweepFlood {
 public:
  // Opens `connections` to 127.0.0.1:`port`, says Hello on each (reading only its reply), then
  // sends `per_connection` copies of `sweep` on each, never reading the answers.
  static Result<std::unique_ptr<SweepFlood>> Start(std::uint16_t port, int connections, int per_connection,
                                                   const v1::Envelope& sweep);
  ~SweepFlood();
  SweepFlood(const SweepFlood&) = delete;
  SweepFlood& operator=(const SweepFlood&) = delete;

  // Closes every connection (the server sees them go). Idempotent.
  void Close();
  std::size_t bytes_sent() const { return bytes_sent_; }

 private:
  SweepFlood() = default;
  std::vector<int> fds_;
  std::size_t bytes_sent_ = 0;
};

// The CPU seconds (user + system) process `pid` has used, from /proc/PID/stat.
Result<double> ProcessCpuSeconds(pid_t pid);

// Waits until `pid` uses under 0.1 cores over a 250 ms window, at most `at_most`; how long that
// took (kUnavailable when it stayed busy).
Result<std::chrono::steady_clock::duration> WaitUntilQuiet(pid_t pid, std::chrono::steady_clock::duration at_most);

}  // namespace ts::bench
