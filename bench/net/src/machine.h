// What the report says about where it ran: the CPU, cores, memory, OS and kernel, the load
// average and the date. Reads /proc and /etc/os-release; thread-safe (no state).
#pragma once

#include <string>

namespace ts::bench {

struct MachineInfo {
  std::string cpu;     // /proc/cpuinfo "model name"
  int cores = 0;       // online
  std::string memory;  // MemTotal, e.g. "7.8 GiB"
  std::string os;      // PRETTY_NAME
  std::string kernel;  // uname -r
};

MachineInfo DescribeMachine();
// "1.23 0.98 0.75" (1, 5 and 15 minutes), "?" when unreadable.
std::string LoadAverage();
// "2024-05-01 12:34 UTC".
std::string UtcNow();

}  // namespace ts::bench
