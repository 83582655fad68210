// The command-line tests' way of running a program: the binary with `args`, its exit status, stdout
// and stderr apart (RunToEnd), and whether a message is one line. Header-only test helper.
#pragma once

#include <string>
#include <vector>

#include "ts/testing/child_process.h"
#include "ts/testing/temp_dir.h"

namespace ts::testing {

inline ProgramRun RunProgram(const std::string& binary, std::vector<std::string> args) {
  TempDir dir("command-line");
  args.insert(args.begin(), binary);
  return RunToEnd(args, dir.path() / "stderr");
}

// `text` is exactly one line.
inline bool OneLine(const std::string& text) { return !text.empty() && text.find('\n') == text.size() - 1; }

}  // namespace ts::testing
