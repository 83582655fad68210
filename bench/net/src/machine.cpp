#include "machine.h"

#include <fmt/format.h>
#include <sys/utsname.h>
#include <unistd.h>

#include <ctime>
#include <fstream>
#include <sstream>

namespace ts::bench {
namespace {

// The value after "key" and a colon (or '=') on the first matching line of `file`, trimmed.
std::string FieldOf(const std::string& file, const std::string& key, char separator) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.starts_with(key)) continue;
    const auto sep = line.find(separator);
    if (sep == std::string::npos) continue;
    std::string value = line.substr(sep + 1);
    const auto first = value.find_first_not_of(" \t\"");
    const auto last = value.find_last_not_of(" \t\"");
    return first == std::string::npos ? std::string() : value.substr(first, last - first + 1);
  }
  return "?";
}

}  // namespace

MachineInfo DescribeMachine() {
  MachineInfo m;
  m.cpu = FieldOf("/proc/cpuinfo", "model name", ':');
  m.cores = static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN));
  std::istringstream kib(FieldOf("/proc/meminfo", "MemTotal", ':'));
  double total = 0;
  if (kib >> total) {
    m.memory = fmt::format("{:.1f} GiB", total / (1024.0 * 1024.0));
  } else {
    m.memory = "?";
  }
  m.os = FieldOf("/etc/os-release", "PRETTY_NAME", '=');
  utsname u{};
  m.kernel = uname(&u) == 0 ? u.release : "?";
  return m;
}

std::string LoadAverage() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  if (!(in >> a >> b >> c)) return "?";
  return a + " " + b + " " + c;
}

std::string UtcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M UTC", &utc);
  return text;
}

}  // namespace ts::bench
