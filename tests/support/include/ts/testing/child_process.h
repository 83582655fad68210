// Running the project's real binaries from a test: a child started with posix_spawn whose stdout
// (and, unless sent to a file, stderr) is read through a pipe, line by line or whole; waited for
// with a deadline; stopped with SIGTERM, then SIGKILL. Plus a tunnelsight-server child on
// 127.0.0.1:0 and the port it printed, a port that nothing listens on, and a program run to its end.
// A ChildProcess owns its process: one still running when the object dies is stopped and reaped.
// Not thread-safe: one thread drives a ChildProcess. Failures are values; nothing throws.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ts/status.h"

namespace ts::testing {

struct SpawnOptions {
  // The child's environment ("NAME=value" each); unset, it inherits this process's.
  std::optional<std::vector<std::string>> env;
  // The file (truncated) that receives the child's stderr; empty, stderr shares the stdout pipe.
  std::filesystem::path stderr_file;
};

class ChildProcess {
 public:
  // Runs argv[0] with `argv`, stdin from /dev/null.
  static Result<std::unique_ptr<ChildProcess>> Start(const std::vector<std::string>& argv,
                                                     const SpawnOptions& options = {});
  // The current environment, less the variables named in `drop`.
  static std::vector<std::string> Environment(const std::vector<std::string>& drop = {});

  // Terminate(5 s) when the child still runs.
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // The next whole line of output, without its '\n'; kUnavailable when none arrives in `timeout`
  // or the output ends first.
  Result<std::string> ReadLine(std::chrono::milliseconds timeout);
  // Skips lines until one starts with `prefix`; the rest of that line. kUnavailable as ReadLine.
  Result<std::string> WaitForLine(std::string_view prefix, std::chrono::milliseconds timeout);
  // Waits for the child to exit; its exit code (128 + signal when a signal ended it). On timeout
  // kills it (SIGKILL) and returns kUnavailable.
  Result<int> Wait(std::chrono::milliseconds timeout);
  // SIGTERM, then Wait(timeout): SIGKILL and kUnavailable when it has not exited by then.
  Result<int> Terminate(std::chrono::milliseconds timeout);

  // The child's process id (for signals and /proc); the child is reaped only through Wait.
  pid_t pid() const { return pid_; }

  // Everything read from the child so far.
  const std::string& output() const { return output_; }

 private:
  ChildProcess(pid_t pid, int out_fd) : pid_(pid), out_fd_(out_fd) {}
  // Reads whatever arrives within `timeout`; false at end of output.
  bool Read(std::chrono::milliseconds timeout);

  pid_t pid_ = -1;
  int out_fd_ = -1;
  bool exited_ = false;
  int exit_code_ = 0;
  std::string output_;
  std::size_t consumed_ = 0;  // output_ before this offset was handed out (or skipped) as lines
};

// A tunnelsight-server child listening on 127.0.0.1 and the port it announced.
struct ServerChild {
  std::unique_ptr<ChildProcess> process;
  std::uint16_t port = 0;

  std::string Address() const { return "127.0.0.1:" + std::to_string(port); }
};

// Runs `server_binary` with `args` and then "--listen 127.0.0.1:0", stderr into `stderr_file`, and
// reads its first stdout line within `timeout`. That line must be "listening on 127.0.0.1:PORT"
// (PORT digits only, 1..65535); anything else is kUnavailable naming the line and the stderr, and
// the child is stopped.
Result<ServerChild> StartServer(const std::filesystem::path& server_binary, std::vector<std::string> args,
                                const std::filesystem::path& stderr_file,
                                std::chrono::milliseconds timeout = std::chrono::seconds(10));

// A port on 127.0.0.1 that nothing listens on (bound once, then released); 0 when none was bound.
std::uint16_t UnusedPort();

// A program run to its end: its exit code (-1 when it did not start or end in time), its stdout and
// its stderr.
struct ProgramRun {
  int exit_code = -1;
  std::string out, err;
};

// Runs `argv` to its end, at most `timeout`, its stderr through `stderr_file`.
ProgramRun RunToEnd(const std::vector<std::string>& argv, const std::filesystem::path& stderr_file,
                    std::chrono::milliseconds timeout = std::chrono::seconds(60));

}  // namespace ts::testing
