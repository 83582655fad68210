// The real tunnelsight-server as a child process: started with posix_spawn, its first stdout line
// ("listening on 127.0.0.1:PORT") read for the port, its memory read from /proc, stopped with
// SIGTERM (SIGKILL after a grace). stdout after the first line is drained by a thread of its own so
// the child never blocks on a full pipe; stderr (the per-request log) goes to a file.
// A ServerProcess owns its child: one still running when the object dies is stopped and reaped.
// Not thread-safe, except Memory(), which only reads /proc.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "ts/status.h"

namespace ts::bench {

struct ProcessMemory {
  std::uint64_t rss_kib = 0;  // VmRSS: resident now
  std::uint64_t hwm_kib = 0;  // VmHWM: the peak resident so far
};

class ServerProcess {
 public:
  // Runs `binary` with `args` (which must make it listen on 127.0.0.1:0) in this process's
  // environment plus `env` ("NAME=value" each, replacing a variable of the same name), stderr into
  // `stderr_file`, and waits at most `timeout` for the "listening on 127.0.0.1:PORT" line.
  // kUnavailable naming what came instead (and the stderr) otherwise; the child is then stopped.
  static Result<std::unique_ptr<ServerProcess>> Start(const std::filesystem::path& binary,
                                                      const std::vector<std::string>& args,
                                                      const std::vector<std::string>& env,
                                                      const std::filesystem::path& stderr_file,
                                                      std::chrono::milliseconds timeout);
  ~ServerProcess();
  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;

  std::uint16_t port() const { return port_; }
  pid_t pid() const { return pid_; }
  // From /proc/PID/status; kIoError when it cannot be read (the child has gone).
  Result<ProcessMemory> Memory() const;
  // SIGTERM, then waits up to `grace` (SIGKILL after it). The exit code, 128 + signal when killed.
  Result<int> Stop(std::chrono::milliseconds grace);

 private:
  ServerProcess(pid_t pid, int out_fd) : pid_(pid), out_fd_(out_fd) {}

  pid_t pid_ = -1;
  int out_fd_ = -1;
  std::uint16_t port_ = 0;
  bool exited_ = false;
  int exit_code_ = 0;
  std::thread drain_;
};

}  // namespace ts::bench
