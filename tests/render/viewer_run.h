// The viewer tests' way of running the real tunnelsight-viewer: a child process with the given
// arguments (the binary first), the environment without `env_drop`, waited for up to two minutes,
// its exit code and output kept. Header-only test helper.
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include "ts/testing/child_process.h"

namespace ts::viewer::testing {

struct ViewerRun {
  int exit_code = -1;  // -1: it did not start or did not end in time
  std::string output;
};

inline ViewerRun RunViewerBinary(std::vector<std::string> args, const std::vector<std::string>& env_drop = {}) {
  using ts::testing::ChildProcess;
  ViewerRun run;
  auto viewer = ChildProcess::Start(args, {.env = ChildProcess::Environment(env_drop), .stderr_file = {}});
  if (!viewer.ok()) {
    run.output = viewer.status().ToString();
    return run;
  }
  auto code = (*viewer)->Wait(std::chrono::seconds(120));
  run.exit_code = code.ok() ? *code : -1;
  run.output = (*viewer)->output();
  return run;
}

}  // namespace ts::viewer::testing
