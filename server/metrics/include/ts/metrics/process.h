// Facts about this process that the metrics report. Linux only (/proc).
#pragma once

#include <cstdint>

namespace ts::metrics {

// The process's resident memory in bytes (/proc/self/statm's resident pages times the page size);
// 0 when it cannot be read. Thread-safe.
std::uint64_t ResidentBytes();

}  // namespace ts::metrics
