// Where the machine's CPU time went during a measured interval: this process (the benchmark's
// clients, readers and senders), the server child, and everything else on the machine (other
// users' work), each in cores (CPU seconds per wall second). Reads /proc and getrusage.
// A CpuMeter is used by one thread.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <cstdint>

namespace ts::bench {

struct CpuUse {
  double bench_cores = 0;   // this process, all threads
  double server_cores = 0;  // the server child, all threads
  double other_cores = 0;   // the rest of the machine's busy time
  std::uint64_t server_minor_faults = 0;      // page faults the server took (fresh pages mapped in)
  std::uint64_t server_context_switches = 0;  // of all its threads, voluntary and not
};

class CpuMeter {
 public:
  // `server` is the server's pid; -1 for none (its share is then 0).
  explicit CpuMeter(pid_t server) : server_(server) {}
  void Begin();
  // The use since Begin().
  CpuUse End() const;

 private:
  struct Sample {
    double self_s = 0, server_s = 0, busy_s = 0;
    std::uint64_t server_faults = 0, server_switches = 0;
    std::chrono::steady_clock::time_point at;
  };
  Sample Take() const;

  pid_t server_;
  Sample begin_;
};

}  // namespace ts::bench
