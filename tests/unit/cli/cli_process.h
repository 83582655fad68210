// Running the real binaries from a test: `tunnelsight` with its output captured, and a
// tunnelsight-server child on 127.0.0.1:0 whose port is read from its "listening on" line.
// Each object is used from one test thread; failures are reported as values, never thrown.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ts::testing {

struct CliOutcome {
  int exit_code = -1;  // -1 when the process did not exit normally
  std::string out, err;
};

// Runs TS_CLI_BIN with `args`, its stdout and stderr captured through files in `scratch`.
CliOutcome RunCli(const std::vector<std::string>& args, const std::filesystem::path& scratch);

// tunnelsight-server --db `db` --listen 127.0.0.1:0, stopped (SIGTERM, then SIGKILL) on destruction.
class ServerProcess {
 public:
  ServerProcess(const std::filesystem::path& db, const std::filesystem::path& stderr_file);
  ~ServerProcess();
  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;

  // The port it listens on, once its first line arrived (within 10 s); 0 when it did not start.
  std::uint16_t port() const { return port_; }

 private:
  std::optional<std::string> ReadLine(std::chrono::milliseconds timeout);

  pid_t pid_ = -1;
  int stdout_fd_ = -1;
  std::uint16_t port_ = 0;
};

// A port on 127.0.0.1 that nothing listens on (bound once, then released).
std::uint16_t UnusedPort();

}  // namespace ts::testing
