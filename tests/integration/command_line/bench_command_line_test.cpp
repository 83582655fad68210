// The benchmarks' command lines (ts_soak, ts_bench_server, ts_bench_fairness, ts_bench_speed_error):
// 0 for --help, 1 for a user error (a sample or server that is not there), 2 for a refused line,
// the usage after a usage error only.
#include <gtest/gtest.h>

#include "program_run.h"

namespace ts::testing {
namespace {

TEST(BenchCommandLineTest, EveryBenchmarkPrintsItsHelpAndExitsZero) {
  for (const char* bin : {TS_SOAK_BIN, TS_BENCH_SERVER_BIN, TS_BENCH_FAIRNESS_BIN, TS_BENCH_SPEED_ERROR_BIN}) {
    const ProgramRun run = RunProgram(bin, {"--help"});
    EXPECT_EQ(run.exit_code, 0) << bin;
    EXPECT_NE(run.out.find("usage: ts_"), std::string::npos) << run.out;
  }
}

TEST(BenchCommandLineTest, ABadValueIsOneLineNamingTheRangeAndExitsTwo) {
  struct Case {
    const char* bin;
    std::vector<std::string> args;
    std::string err;
  };
  const std::vector<Case> cases = {
      {TS_SOAK_BIN, {"--clients", "0"}, "ts_soak: --clients: '0' is not a number from 1 to 4096\n"},
      {TS_SOAK_BIN, {"--grid", "10x10"}, "ts_soak: --grid: '10x10' is not NXxNYxNZ (each 1 to 1000)\n"},
      {TS_BENCH_SERVER_BIN, {"--repeat", "0"}, "ts_bench_server: --repeat: '0' is not a whole number from 1 to 256\n"},
      {TS_BENCH_SERVER_BIN, {"--measure-s", "0"},
       "ts_bench_server: --measure-s: '0' is not a number of seconds above 0, at most 600\n"},
      {TS_BENCH_FAIRNESS_BIN, {"--sweeps", "17"}, "ts_bench_fairness: --sweeps: '17' is not a whole number from 1 to 16\n"},
      {TS_BENCH_SPEED_ERROR_BIN, {"--only", "everything"},
       "ts_bench_speed_error: --only: 'everything' is not interpolation, visibility, route, encoding, gases or analysis\n"},
  };
  for (const Case& c : cases) {
    const ProgramRun run = RunProgram(c.bin, c.args);
    EXPECT_EQ(run.exit_code, 2) << c.err;
    EXPECT_EQ(run.err, c.err);
  }
}

TEST(BenchCommandLineTest, AUsageErrorIsFollowedByTheUsageAndExitsTwo) {
  const ProgramRun unknown = RunProgram(TS_SOAK_BIN, {"--frobnicate"});
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_EQ(unknown.err.rfind("ts_soak: unknown flag '--frobnicate'\n", 0), 0u) << unknown.err;
  EXPECT_NE(unknown.err.find("usage: ts_soak"), std::string::npos) << unknown.err;
  const ProgramRun missing = RunProgram(TS_BENCH_SPEED_ERROR_BIN, {});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_EQ(missing.err.rfind("ts_bench_speed_error: --out DIR is required\n", 0), 0u) << missing.err;
  EXPECT_NE(missing.err.find("usage: ts_bench_speed_error"), std::string::npos) << missing.err;
}

TEST(BenchCommandLineTest, ASampleOrServerThatIsNotThereIsAUserErrorExitingOne) {
  TempDir dir("bench-command-line");
  const std::string none = (dir.path() / "none").string();
  EXPECT_EQ(RunProgram(TS_SOAK_BIN, {"--server", "127.0.0.1:" + std::to_string(UnusedPort())}).exit_code, 1);
  EXPECT_EQ(RunProgram(TS_BENCH_SERVER_BIN, {"--bundle", none}).exit_code, 1);
  EXPECT_EQ(RunProgram(TS_BENCH_FAIRNESS_BIN, {"--bundle", none}).exit_code, 1);
  EXPECT_EQ(RunProgram(TS_BENCH_SPEED_ERROR_BIN, {"--out", (dir.path() / "out").string(), "--cases",
                                                  (dir.path() / "cases").string(), "--memorial", none, "--fds-input",
                                                  none, "--fds-devc", none})
                .exit_code,
            1);
}

}  // namespace
}  // namespace ts::testing
