#include "cpu_meter.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace ts::bench {
namespace {

double Seconds(const timeval& t) { return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_usec) * 1e-6; }

double Ticks() { return static_cast<double>(sysconf(_SC_CLK_TCK)); }

struct ProcessStat {
  double cpu_s = 0;           // utime + stime
  std::uint64_t minflt = 0;   // minor page faults
};

// Fields 10 (minflt), 14 (utime) and 15 (stime) of /proc/PID/stat, counted after the command's
// closing parenthesis since the command may hold spaces; zeros when unreadable.
ProcessStat StatOf(pid_t pid) {
  ProcessStat out;
  if (pid <= 0) return out;
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(in, line)) return out;
  const auto close = line.rfind(')');
  if (close == std::string::npos) return out;
  std::istringstream rest(line.substr(close + 1));
  std::string field;
  double utime = 0, stime = 0;
  for (int i = 3; i <= 15 && rest >> field; ++i) {  // the state, right after ")", is field 3
    if (i == 10) out.minflt = std::stoull(field);
    if (i == 14) utime = std::stod(field);
    if (i == 15) stime = std::stod(field);
  }
  out.cpu_s = (utime + stime) / Ticks();
  return out;
}

// Context switches of every thread of `pid` (/proc/PID/task/*/status); 0 when unreadable.
std::uint64_t ContextSwitches(pid_t pid) {
  if (pid <= 0) return 0;
  std::uint64_t total = 0;
  std::error_code ec;
  for (const auto& task : std::filesystem::directory_iterator("/proc/" + std::to_string(pid) + "/task", ec)) {
    std::ifstream in(task.path() / "status");
    std::string line;
    while (std::getline(in, line)) {
      if (!line.starts_with("voluntary_ctxt_switches:") && !line.starts_with("nonvoluntary_ctxt_switches:")) continue;
      std::istringstream value(line.substr(line.find(':') + 1));
      std::uint64_t n = 0;
      if (value >> n) total += n;
    }
  }
  return total;
}

// Busy time of all cores together from /proc/stat's "cpu" line (all but idle and iowait).
double MachineBusySeconds() {
  std::ifstream in("/proc/stat");
  std::string cpu;
  double v[8] = {};
  if (!(in >> cpu) || cpu != "cpu") return 0;
  for (double& x : v) in >> x;
  const double user = v[0], nice = v[1], system = v[2], irq = v[5], softirq = v[6], steal = v[7];
  return (user + nice + system + irq + softirq + steal) / Ticks();
}

}  // namespace

CpuMeter::Sample CpuMeter::Take() const {
  Sample s;
  rusage self{};
  getrusage(RUSAGE_SELF, &self);
  s.self_s = Seconds(self.ru_utime) + Seconds(self.ru_stime);
  const ProcessStat server = StatOf(server_);
  s.server_s = server.cpu_s;
  s.server_faults = server.minflt;
  s.server_switches = ContextSwitches(server_);
  s.busy_s = MachineBusySeconds();
  s.at = std::chrono::steady_clock::now();
  return s;
}

void CpuMeter::Begin() { begin_ = Take(); }

CpuUse CpuMeter::End() const {
  const Sample end = Take();
  const double wall = std::chrono::duration<double>(end.at - begin_.at).count();
  if (!(wall > 0)) return {};
  CpuUse use;
  use.bench_cores = (end.self_s - begin_.self_s) / wall;
  use.server_cores = (end.server_s - begin_.server_s) / wall;
  use.other_cores = std::max(0.0, (end.busy_s - begin_.busy_s) / wall - use.bench_cores - use.server_cores);
  use.server_minor_faults = end.server_faults - begin_.server_faults;
  // Threads that ended meanwhile take their count with them: never below zero.
  use.server_context_switches = end.server_switches > begin_.server_switches ? end.server_switches - begin_.server_switches : 0;
  return use;
}

}  // namespace ts::bench
