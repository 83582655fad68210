// The CLI's output, byte for byte: every command that prints JSON (import, list, info, series,
// probe, visibility, dose, sweep, delete) with --json, and the read commands' tables without it,
// run with fixed arguments on the shipped sample (and the FDS model tunnel of tests/data) imported
// into a fresh database, against the files in tests/data/golden/cli/ (NAME.json, NAME.txt). A mismatch fails with a unified diff. The one value that changes from
// run to run, "imported_at_unix_s", is set to 0 in both before they are compared.
//
// To write the golden files again (after a deliberate change of the contract in docs/cli.md), run
// with TS_UPDATE_GOLDEN=1; the test then writes instead of comparing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <ostream>
#include <regex>
#include <string>
#include <vector>

#include "cli_process.h"
#include "ts/testing/temp_dir.h"

namespace ts::testing {
namespace {

namespace fs = std::filesystem;

const fs::path kGoldenDir = fs::path(TS_TEST_DATA_DIR) / "golden" / "cli";
const std::string kSample = std::string(TS_SAMPLES_DIR) + "/memorial-615b";
const fs::path kFds = fs::path(TS_TEST_DATA_DIR) / "import" / "fds-model-tunnel";

// ROUTE_CSV and ROUTE_JSON in arguments stand for files the fixture writes.
struct GoldenCase {
  std::string name;               // the golden file is NAME.json with --json, else NAME.txt
  std::vector<std::string> args;  // none: the output of the fixture's import of that name
  std::string File() const {
    const bool json = args.empty() || std::find(args.begin(), args.end(), "--json") != args.end();
    return name + (json ? ".json" : ".txt");
  }
};

// Names a case in a failure's message (GoogleTest would print its bytes).
void PrintTo(const GoldenCase& c, std::ostream* os) { *os << c.name; }

const std::vector<GoldenCase>& Cases() {
  static const std::vector<GoldenCase> kCases = {
      {"import", {}},            // what the fixture's import of the sample printed
      {"import_fds_model", {}},  // and of the FDS case, as a 1:10 model
      {"list", {"list", "--json"}},
      {"info", {"info", "memorial-615b", "--json"}},
      {"info_fds_model", {"info", "model_tunnel", "--json"}},
      {"series", {"series", "memorial-615b", "TC_214_A", "--json"}},
      {"series_missing_samples", {"series", "memorial-gap", "TC_214_A", "--json"}},
      {"probe",
       {"probe", "memorial-615b", "--t", "600", "--at", "620,0,5;700,1,2;800,-2,1.6", "--fields",
        "temperature,temperature_error,visibility,optical_density,extinction,o2,co,co_error,co2", "--json"}},
      {"probe_idw", {"probe", "memorial-615b", "--t", "1200.5", "--at", "640.25,0.5,6.5", "--method", "idw", "--json"}},
      {"visibility", {"visibility", "memorial-615b", "--t", "600", "--from", "700,0,1.6", "--dir", "-1,0,0", "--json"}},
      {"visibility_fixed_step",
       {"visibility", "memorial-615b", "--t", "900", "--from", "500,0,1.6", "--dir", "1,0,0.1", "--step", "0.5",
        "--json"}},
      {"dose_route_band",
       {"dose", "memorial-615b", "--route", "ROUTE_CSV", "--speed", "1.2", "--start", "600", "--json"}},
      {"dose_timed_json_route_no_band", {"dose", "memorial-615b", "--route", "ROUTE_JSON", "--no-band", "--json"}},
      {"dose_at_point_fds",
       {"dose", "memorial-615b", "--at", "660,0,1.6", "--from", "600", "--to", "640", "--mode", "fds", "--activity",
        "heavy", "--json"}},
      {"sweep_band",
       {"sweep", "memorial-615b", "--route", "ROUTE_CSV", "--speed", "1.2", "--from", "300", "--to", "900", "--every",
        "150", "--json"}},
      {"sweep_no_band",
       {"sweep", "memorial-615b", "--route", "ROUTE_CSV", "--speed", "0.8", "--from", "0", "--to", "1200", "--every",
        "300", "--no-band", "--json"}},
      // The tables people read, without --json.
      {"list_text", {"list"}},
      {"info_text", {"info", "memorial-615b"}},
      {"series_text", {"series", "memorial-615b", "TC_214_A"}},
      {"probe_text",
       {"probe", "memorial-615b", "--t", "600", "--at", "620,0,5;700,1,2;800,-2,1.6", "--fields",
        "temperature,temperature_error,visibility,optical_density,extinction,o2,co,co_error,co2"}},
      {"visibility_text", {"visibility", "memorial-615b", "--t", "600", "--from", "700,0,1.6", "--dir", "-1,0,0"}},
      {"dose_route_band_text", {"dose", "memorial-615b", "--route", "ROUTE_CSV", "--speed", "1.2", "--start", "600"}},
      {"dose_at_point_fds_text",
       {"dose", "memorial-615b", "--at", "660,0,1.6", "--from", "600", "--to", "640", "--mode", "fds", "--activity",
        "heavy"}},
      {"sweep_band_text",
       {"sweep", "memorial-615b", "--route", "ROUTE_CSV", "--speed", "1.2", "--from", "300", "--to", "900", "--every",
        "150"}},
      {"delete", {"delete", "memorial-615b", "--json"}},
  };
  return kCases;
}

// The one run-dependent value, the import's clock, as 0.
std::string Normalised(const std::string& json) {
  static const std::regex kImportedAt("\"imported_at_unix_s\":[0-9]+");
  return std::regex_replace(json, kImportedAt, "\"imported_at_unix_s\":0");
}

// `diff -u` of the golden file against `actual`, each with a line break after every comma so
// that the diff names the value that differs (the outputs are one line each).
std::string UnifiedDiff(const fs::path& golden, const std::string& expected, const std::string& actual,
                        const fs::path& scratch) {
  auto split = [](std::string text) { return std::regex_replace(text, std::regex(","), ",\n"); };
  const fs::path expected_file = scratch / "expected.json", actual_file = scratch / "actual.json";
  WriteAll(expected_file, split(expected));
  WriteAll(actual_file, split(actual));
  const std::string command = "diff -u --label '" + golden.string() + " (split at commas)' --label actual '" +
                              expected_file.string() + "' '" + actual_file.string() + "' 2>&1";
  std::string diff;
  if (FILE* pipe = ::popen(command.c_str(), "r")) {
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) diff.append(buffer, n);
    ::pclose(pipe);
  }
  return diff;
}

class CliGoldenTest : public ::testing::TestWithParam<GoldenCase> {
 protected:
  void SetUp() override {
    // The experiment most cases read, an FDS case as a model, and a copy of the first with two
    // samples of TC_214_A missing.
    db_ = (dir_.path() / "golden.db").string();
    const CliOutcome imported = Cli({"import", kSample, "--json"});
    ASSERT_EQ(imported.exit_code, 0) << imported.err;
    imports_["import"] = imported.out;
    const CliOutcome fds =
        Cli({"import", "--fds", (kFds / "model_tunnel.fds").string(), (kFds / "model_tunnel_devc.csv").string(),
             "--scale", "model", "--scale-factor", "10", "--json"});
    ASSERT_EQ(fds.exit_code, 0) << fds.err;
    imports_["import_fds_model"] = fds.out;
    const fs::path gap = dir_.path() / "memorial-gap";
    fs::copy(kSample, gap, fs::copy_options::recursive);
    for (const auto& f : fs::directory_iterator(gap))
      fs::permissions(f.path(), fs::perms::owner_write, fs::perm_options::add);
    std::string toml = ReadAll(gap / "experiment.toml");
    toml.replace(toml.find("memorial-615b"), 13, "memorial-gap");
    WriteAll(gap / "experiment.toml", toml);
    std::string readings = ReadAll(gap / "readings.csv");
    // The rows at t = 18.5 s and 48 s: TC_214_A is the first column after the time.
    for (const char* row : {"\n18.50,", "\n48.00,"}) {
      const std::size_t cell = readings.find(row) + std::string(row).size();
      readings.erase(cell, readings.find(',', cell) - cell);
    }
    WriteAll(gap / "readings.csv", readings);
    const CliOutcome gap_imported = Cli({"import", gap.string()});
    ASSERT_EQ(gap_imported.exit_code, 0) << gap_imported.err;

    WriteAll(dir_.path() / "route.csv", "x_m,y_m,z_m\n700,0,1.6\n690,1,1.6\n685,-1,1.6\n");
    WriteAll(dir_.path() / "route.json",
             "{\"waypoints\": [[500, 0, 1.6, 600], [510, 0, 1.6, 610], [510, 2, 1.6, 615], [520, 0, 1.6, 625]]}\n");
  }

  CliOutcome Cli(std::vector<std::string> args) {
    for (std::string& a : args) {
      if (a == "ROUTE_CSV") a = (dir_.path() / "route.csv").string();
      if (a == "ROUTE_JSON") a = (dir_.path() / "route.json").string();
    }
    args.insert(args.begin(), {"--db", db_});
    return RunCli(args, dir_.path());
  }

  TempDir dir_{"cli-golden"};
  std::string db_;
  std::map<std::string, std::string> imports_;  // what the fixture's imports printed, by case name
};

TEST_P(CliGoldenTest, PrintsTheGoldenOutput) {
  const GoldenCase& c = GetParam();
  std::string out = imports_[c.name];
  if (!c.args.empty()) {
    const CliOutcome run = Cli(c.args);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(run.err, "");
    out = run.out;
  }
  out = Normalised(out);
  const fs::path golden = kGoldenDir / c.File();
  if (std::getenv("TS_UPDATE_GOLDEN") != nullptr) {
    fs::create_directories(kGoldenDir);
    WriteAll(golden, out);
    GTEST_SKIP() << "wrote " << golden;
  }
  ASSERT_TRUE(fs::exists(golden)) << golden << " is missing (TS_UPDATE_GOLDEN=1 writes it)";
  const std::string expected = ReadAll(golden);
  if (out != expected)
    ADD_FAILURE() << "the output differs from " << golden << ":\n"
                  << UnifiedDiff(golden, expected, out, dir_.path());
}

INSTANTIATE_TEST_SUITE_P(EveryCommand, CliGoldenTest, ::testing::ValuesIn(Cases()),
                         [](const ::testing::TestParamInfo<GoldenCase>& c) { return c.param.name; });

}  // namespace
}  // namespace ts::testing
