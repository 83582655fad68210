// A child process for the end-to-end tests: started with posix_spawn, its stdout and stderr read
// through one pipe, stopped with SIGTERM (then SIGKILL) when the object dies.
// Not thread-safe: one thread drives a ChildProcess.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "ts/status.h"

namespace ts::testing {

class ChildProcess {
 public:
  // Runs argv[0] with `argv` and the environment `env` ("NAME=value" each).
  static Result<std::unique_ptr<ChildProcess>> Start(const std::vector<std::string>& argv,
                                                     const std::vector<std::string>& env);
  // The current environment, less the variables named in `drop`.
  static std::vector<std::string> Environment(const std::vector<std::string>& drop = {});

  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // Reads output until a line starting with `prefix` arrives; the rest of that line.
  Result<std::string> WaitForLine(std::string_view prefix, std::chrono::milliseconds timeout);
  // Waits for the process to exit; its exit code (128 + signal when killed by one). Kills it and
  // returns kUnavailable on timeout.
  Result<int> Wait(std::chrono::milliseconds timeout);
  // SIGTERM, then Wait.
  Result<int> Stop(std::chrono::milliseconds timeout);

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
  std::size_t scanned_ = 0;  // output_ before this offset holds no wanted line
};

}  // namespace ts::testing
