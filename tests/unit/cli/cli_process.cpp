#include "cli_process.h"

#include <sys/wait.h>

#include <cstdlib>

#include "ts/testing/temp_dir.h"

namespace ts::testing {
namespace {

namespace fs = std::filesystem;

std::string Quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

CliOutcome RunCli(const std::vector<std::string>& args, const fs::path& scratch) {
  std::string cmd = Quote(TS_CLI_BIN);
  for (const auto& a : args) cmd += " " + Quote(a);
  const fs::path out = scratch / "cli-stdout", err = scratch / "cli-stderr";
  cmd += " >" + Quote(out.string()) + " 2>" + Quote(err.string());
  const int raw = std::system(cmd.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, ReadAll(out), ReadAll(err)};
}

}  // namespace ts::testing
