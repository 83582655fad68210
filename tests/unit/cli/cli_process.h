// Running the real `tunnelsight` binary from a test, its stdout and stderr captured apart. (A
// tunnelsight-server child comes from ts/testing/child_process.h.) Failures are values, never thrown.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace ts::testing {

struct CliOutcome {
  int exit_code = -1;  // -1 when the process did not exit normally
  std::string out, err;
};

// Runs TS_CLI_BIN with `args`, its stdout and stderr captured through files in `scratch`.
CliOutcome RunCli(const std::vector<std::string>& args, const std::filesystem::path& scratch);

}  // namespace ts::testing
