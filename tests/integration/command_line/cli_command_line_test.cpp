// tunnelsight's command line: 0 for --help (the tool's or a command's), 1 for a user error (a bad
// value of a command's option), 2 for a refused line (the usage after a usage error only).
#include <gtest/gtest.h>

#include "program_run.h"

namespace ts::testing {
namespace {

ProgramRun Cli(std::vector<std::string> args) { return RunProgram(TS_CLI_BIN, std::move(args)); }

TEST(CliCommandLineTest, HelpListsTheCommandsAndExitsZero) {
  const ProgramRun run = Cli({"--help"});
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_NE(run.out.find("usage: tunnelsight"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("sweep"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("--server HOST:PORT"), std::string::npos) << run.out;
}

TEST(CliCommandLineTest, ACommandsHelpListsItsOptions) {
  const ProgramRun run = Cli({"probe", "--help"});
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_NE(run.out.find("usage: tunnelsight probe"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("--at x,y,z[;x,y,z...]"), std::string::npos) << run.out;
}

TEST(CliCommandLineTest, AnUnknownOptionIsAUsageErrorFollowedByTheUsage) {
  const ProgramRun run = Cli({"--frobnicate", "list"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err.rfind("tunnelsight: usage error: unknown option '--frobnicate'\n", 0), 0u) << run.err;
  EXPECT_NE(run.err.find("usage: tunnelsight"), std::string::npos) << run.err;
}

TEST(CliCommandLineTest, ABadServerAddressIsOneLineAndExitsTwo) {
  const ProgramRun run = Cli({"--server", "no-port", "list"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err, "tunnelsight: usage error: --server: 'no-port' is not HOST:PORT (e.g. 127.0.0.1:7420)\n");
}

TEST(CliCommandLineTest, ABadNumberOfACommandIsAUserErrorExitingOne) {
  TempDir dir("cli-command-line");
  const ProgramRun run =
      Cli({"--db", (dir.path() / "t.db").string(), "probe", "memorial-615b", "--t", "soon", "--at", "1,0,1.7"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, "tunnelsight: error: --t: 'soon' is not a number\n");
}

}  // namespace
}  // namespace ts::testing
