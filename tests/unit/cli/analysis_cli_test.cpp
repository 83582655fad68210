// The analysis commands in local mode on the linear tunnel (tests/data/linear-tunnel: thermocouple
// piles reading T = 20 + 0.5 x + 10 z + 0.1 t, lit 5 s into the record), whose answers are known
// in closed form with the pile method.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "cli_process.h"
#include "ts/testing/temp_dir.h"

namespace ts::testing {
namespace {

namespace fs = std::filesystem;

double Linear(double x, double z, double t) { return 20 + 0.5 * x + 10 * z + 0.1 * t; }

// The CSV's rows after its header, split at commas.
std::vector<std::vector<std::string>> Rows(const std::string& csv) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::istringstream cells_in(line);
    for (std::string cell; std::getline(cells_in, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

class AnalysisCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string bundle = (std::filesystem::path(TS_TEST_DATA_DIR) / "linear-tunnel").string();
    const auto imported = Run({"import", bundle});
    ASSERT_EQ(imported.exit_code, 0) << imported.err;
  }
  CliOutcome Run(std::vector<std::string> args) {
    args.insert(args.begin(), {"--db", (dir_.path() / "t.db").string()});
    return RunCli(args, dir_.path());
  }
  TempDir dir_{"analysis-cli"};
};

TEST_F(AnalysisCliTest, ALineThroughTheLinearFieldIsExact) {
  const CliOutcome r =
      Run({"line", "linear-tunnel", "--from", "10,0,3", "--to", "70,0,3", "--n", "7", "--t", "15", "--method", "pile"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.substr(0, r.out.find('\n')), "distance_m,x_m,y_m,z_m,temperature_C");
  const auto rows = Rows(r.out);
  ASSERT_EQ(rows.size(), 7u);
  for (const auto& row : rows) EXPECT_NEAR(std::stod(row[4]), Linear(std::stod(row[1]), 3, 15), 1e-3) << row[1];
}

TEST_F(AnalysisCliTest, SinceIgnitionCountsFromTheBundlesIgnition) {
  const CliOutcome since = Run({"line", "linear-tunnel", "--from", "40,0,3", "--to", "70,0,3", "--n", "2", "--t", "10",
                                "--since-ignition", "--method", "pile", "--json"});
  ASSERT_EQ(since.exit_code, 0) << since.err;
  EXPECT_NE(since.out.find("\"t_s\":15,\"since_ignition_s\":10"), std::string::npos) << since.out;
}

TEST_F(AnalysisCliTest, AHistoryHasAColumnPerFieldWithItsUnitAndBothClocks) {
  const CliOutcome r = Run({"history", "linear-tunnel", "--at", "40,0,3", "--fields", "temperature,co", "--every", "10",
                            "--method", "pile"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.substr(0, r.out.find('\n')), "time_s,since_ignition_s,temperature_C,co_ppm");
  const auto rows = Rows(r.out);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[2][0], "20");
  EXPECT_EQ(rows[2][1], "15");
  EXPECT_NEAR(std::stod(rows[2][2]), Linear(40, 3, 20), 1e-3);
}

TEST_F(AnalysisCliTest, TheFrontsArrivalsAreTheirClosedFormTimes) {
  // Level 65 at z = 3 is reached from x = 30 - 0.2 t on: x = 26 m at t = 20 s.
  const CliOutcome r = Run({"front", "linear-tunnel", "--level", "65", "--z", "3", "--nx", "101", "--every", "1",
                            "--method", "pile", "--arrivals"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = Rows(r.out);
  ASSERT_EQ(rows.size(), 101u);
  EXPECT_EQ(rows[26][0], "26");
  EXPECT_NEAR(std::stod(rows[26][1]), 20.0, 1e-3);
  EXPECT_NEAR(std::stod(rows[26][2]), 15.0, 1e-3);  // since the ignition at 5 s
  EXPECT_EQ(rows[20][1], "");                       // never reached
}

}  // namespace
}  // namespace ts::testing
