// What a throughput phase measured, and how long its phases last. Plain values.
#pragma once

#include <cstddef>
#include <cstdint>

#include "cpu_meter.h"

namespace ts::bench {

// The read buffer of the raw loopback readers and of the light clients: the same, so that both
// make the same number of recv calls per byte.
inline constexpr std::size_t kReadBufferBytes = 256 * 1024;

struct PhaseTiming {
  double warmup_s = 0.5;   // running, not counted
  double measure_s = 3.0;  // counted
};

struct Throughput {
  int clients = 0;
  std::uint64_t bytes = 0;  // received by all clients within the measured interval
  double seconds = 0;       // the measured interval, as timed
  CpuUse cpu;               // over the measured interval
  double BytesPerSecond() const { return seconds > 0 ? static_cast<double>(bytes) / seconds : 0; }
};

}  // namespace ts::bench
