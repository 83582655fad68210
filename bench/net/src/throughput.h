// What a throughput phase measured, and how long its phases last. Plain values.
#pragma once

#include <cstdint>

#include "cpu_meter.h"

namespace ts::bench {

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
