// tunnelsight-server's command line: 0 for --help, 1 for a user error, 2 for a refused line (the
// usage after a usage error only).
#include <gtest/gtest.h>

#include "program_run.h"

namespace ts::testing {
namespace {

ProgramRun Server(std::vector<std::string> args) { return RunProgram(TS_SERVER_BIN, std::move(args)); }

TEST(ServerCommandLineTest, HelpListsTheFlagsOnStdoutAndExitsZero) {
  const ProgramRun run = Server({"--help"});
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_NE(run.out.find("usage: tunnelsight-server"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("--max-string-bytes N"), std::string::npos) << run.out;
  EXPECT_EQ(run.err, "");
}

TEST(ServerCommandLineTest, ABadValueIsOneLineNamingTheRangeAndExitsTwo) {
  const ProgramRun run = Server({"--db", "x.db", "--threads", "0"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err, "tunnelsight-server: --threads: '0' is not a number from 1 to 256\n");
  const ProgramRun listen = Server({"--db", "x.db", "--listen=7420"});
  EXPECT_EQ(listen.exit_code, 2);
  EXPECT_EQ(listen.err, "tunnelsight-server: --listen: '7420' is not HOST:PORT\n");
}

TEST(ServerCommandLineTest, AMissingValueIsAUsageErrorFollowedByTheUsage) {
  const ProgramRun run = Server({"--db", "x.db", "--listen"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err.rfind("tunnelsight-server: --listen needs a value\n", 0), 0u) << run.err;
  EXPECT_NE(run.err.find("usage: tunnelsight-server"), std::string::npos) << run.err;
}

TEST(ServerCommandLineTest, AMissingTokenFileIsAUserErrorExitingOne) {
  TempDir dir("server-command-line");
  const ProgramRun run = Server({"--db", (dir.path() / "x.db").string(), "--tokens", (dir.path() / "none").string()});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_TRUE(OneLine(run.err)) << run.err;
  EXPECT_EQ(run.err.rfind("ts=", 0), 0u) << run.err;
  EXPECT_NE(run.err.find(" level=error msg=\"--tokens: "), std::string::npos) << run.err;
}

}  // namespace
}  // namespace ts::testing
