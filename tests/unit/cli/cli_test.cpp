#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "ts/store/experiment_store.h"

namespace fs = std::filesystem;

namespace {

struct Outcome {
  int exit_code = -1;
  std::string out, err;
};

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string Quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("ts-cli-" + std::to_string(std::random_device{}()));
    fs::create_directories(dir_);
    db_ = (dir_ / "t.db").string();
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Runs `tunnelsight --db <db> args...`.
  Outcome Cli(const std::vector<std::string>& args, bool with_db = true) {
    std::string cmd = Quote(TS_CLI_BIN);
    if (with_db) cmd += " --db " + Quote(db_);
    for (const auto& a : args) cmd += " " + Quote(a);
    const fs::path out = dir_ / "stdout", err = dir_ / "stderr";
    cmd += " >" + Quote(out.string()) + " 2>" + Quote(err.string());
    const int raw = std::system(cmd.c_str());
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, Slurp(out), Slurp(err)};
  }

  // A copy of the sample bundle under a new name, for editing.
  fs::path CopySample(const std::string& name) {
    const fs::path b = dir_ / name;
    fs::copy(fs::path(TS_SAMPLES_DIR) / "memorial-615b", b, fs::copy_options::recursive);
    for (const auto& f : fs::directory_iterator(b)) fs::permissions(f.path(), fs::perms::owner_write, fs::perm_options::add);
    ReplaceLine(b / "experiment.toml", 1, "name = \"" + name + "\"");
    return b;
  }

  // Replaces line `index` (0-based) of a text file.
  static void ReplaceLine(const fs::path& file, std::size_t index, const std::string& text) {
    std::vector<std::string> lines;
    std::ifstream in(file);
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    in.close();
    ASSERT_LT(index, lines.size());
    lines[index] = text;
    std::ofstream out(file, std::ios::trunc);
    for (const auto& l : lines) out << l << "\n";
  }

  std::string StoreFingerprint() { return Cli({"list", "--json"}).out; }

  fs::path dir_;
  std::string db_;
};

TEST_F(CliTest, ImportsTheSampleAndListsItAsJson) {
  auto imported = Cli({"import", std::string(TS_SAMPLES_DIR) + "/memorial-615b"});
  ASSERT_EQ(imported.exit_code, 0) << imported.err;
  EXPECT_NE(imported.out.find("214 sensors"), std::string::npos) << imported.out;
  auto list = Cli({"list", "--json"});
  ASSERT_EQ(list.exit_code, 0);
  EXPECT_NE(list.out.find("\"name\":\"memorial-615b\""), std::string::npos) << list.out;
  EXPECT_NE(list.out.find("\"sensor_count\":214"), std::string::npos) << list.out;
}

TEST_F(CliTest, InfoJsonReportsEverySensor) {
  ASSERT_EQ(Cli({"import", std::string(TS_SAMPLES_DIR) + "/memorial-615b"}).exit_code, 0);
  auto info = Cli({"info", "memorial-615b", "--json"});
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("\"sensor_count\":214"), std::string::npos);
  std::size_t ids = 0;
  for (std::size_t p = 0; (p = info.out.find("\"id\":", p)) != std::string::npos; ++p) ++ids;
  EXPECT_EQ(ids, 214u);
  auto text = Cli({"info", "memorial-615b"});
  EXPECT_NE(text.out.find("853.40 x 8.80 x 7.90 m"), std::string::npos) << text.out;
}

TEST_F(CliTest, BadBundleExitsOneNamingFileLineAndFieldAndLeavesTheStoreAsItWas) {
  ASSERT_EQ(Cli({"import", std::string(TS_SAMPLES_DIR) + "/memorial-615b"}).exit_code, 0);
  const std::string before = StoreFingerprint();
  fs::path bad = CopySample("bad-number");
  std::ifstream in(bad / "readings.csv");
  std::string line;
  for (int i = 0; i < 6; ++i) std::getline(in, line);
  in.close();
  line.replace(line.find(',') + 1, line.find(',', line.find(',') + 1) - line.find(',') - 1, "abc");
  ReplaceLine(bad / "readings.csv", 5, line);
  auto r = Cli({"import", bad.string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("readings.csv"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("6"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("TC_214_A"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(StoreFingerprint(), before);
}

TEST_F(CliTest, ANameAlreadyInTheStoreIsRefused) {
  const std::string sample = std::string(TS_SAMPLES_DIR) + "/memorial-615b";
  ASSERT_EQ(Cli({"import", sample}).exit_code, 0);
  const std::string before = StoreFingerprint();
  auto again = Cli({"import", sample});
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_NE(again.err.find("memorial-615b"), std::string::npos) << again.err;
  EXPECT_EQ(StoreFingerprint(), before);
}

TEST_F(CliTest, UnknownExperimentIsAUserError) {
  for (auto args : std::vector<std::vector<std::string>>{
           {"info", "nope"}, {"delete", "nope"}, {"export", "nope", (dir_ / "x").string()}}) {
    auto r = Cli(args);
    EXPECT_EQ(r.exit_code, 1) << args[0];
    EXPECT_NE(r.err.find("nope"), std::string::npos) << r.err;
  }
}

TEST_F(CliTest, UsageErrorsExitTwo) {
  EXPECT_EQ(Cli({}).exit_code, 2);
  EXPECT_EQ(Cli({"frobnicate"}).exit_code, 2);
  EXPECT_EQ(Cli({"list", "--colour"}).exit_code, 2);
  EXPECT_EQ(Cli({"info"}).exit_code, 2);
  EXPECT_EQ(Cli({"list"}, /*with_db=*/false).exit_code, 2);
  EXPECT_EQ(Cli({"import", "--fds", "only-one.fds"}).exit_code, 1);
}

TEST_F(CliTest, DeleteRemovesTheExperiment) {
  ASSERT_EQ(Cli({"import", std::string(TS_SAMPLES_DIR) + "/memorial-615b"}).exit_code, 0);
  ASSERT_EQ(Cli({"delete", "memorial-615b"}).exit_code, 0);
  EXPECT_EQ(Cli({"list", "--json"}).out.find("memorial-615b"), std::string::npos);
}

TEST_F(CliTest, ExportImportsBackToIdenticalSeries) {
  ASSERT_EQ(Cli({"import", std::string(TS_SAMPLES_DIR) + "/memorial-615b"}).exit_code, 0);
  const fs::path out = dir_ / "exported";
  auto exported = Cli({"export", "memorial-615b", out.string()});
  ASSERT_EQ(exported.exit_code, 0) << exported.err;
  ReplaceLine(out / "experiment.toml", 1, "name = \"memorial-615b-again\"");
  auto again = Cli({"import", out.string()});
  ASSERT_EQ(again.exit_code, 0) << again.err;

  auto store = ts::store::ExperimentStore::Open(db_);
  ASSERT_TRUE(store.ok()) << store.status().ToString();
  auto a = (*store)->Load("memorial-615b");
  auto b = (*store)->Load("memorial-615b-again");
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(a->sensors.size(), b->sensors.size());
  for (std::size_t i = 0; i < a->sensors.size(); ++i) {
    const auto& sa = a->sensors[i].series;
    const auto& sb = b->sensors[i].series;
    EXPECT_EQ(a->sensors[i].id, b->sensors[i].id);
    EXPECT_EQ(a->sensors[i].position, b->sensors[i].position);
    ASSERT_EQ(sa.times_s, sb.times_s);
    ASSERT_EQ(sa.values.size(), sb.values.size());
    EXPECT_EQ(std::memcmp(sa.values.data(), sb.values.data(), sa.values.size() * sizeof(float)), 0) << a->sensors[i].id;
  }
  EXPECT_EQ(a->info.title, b->info.title);
  EXPECT_EQ(a->info.ranges, b->info.ranges);
  EXPECT_EQ(a->signals.size(), b->signals.size());
}

TEST_F(CliTest, ImportsAnFdsCase) {
  const fs::path fds = fs::path(TS_TEST_DATA_DIR) / "import" / "fds-model-tunnel";
  auto r = Cli({"import", "--fds", (fds / "model_tunnel.fds").string(), (fds / "model_tunnel_devc.csv").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto info = Cli({"info", "model_tunnel", "--json"});
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("\"length_m\":10"), std::string::npos) << info.out.substr(0, 400);
}

TEST_F(CliTest, AnFdsCaseImportedAsAModelSaysItsScaleAndItsFireInKilowatts) {
  const fs::path fds = fs::path(TS_TEST_DATA_DIR) / "import" / "fds-model-tunnel";
  auto r = Cli({"import", "--fds", (fds / "model_tunnel.fds").string(), (fds / "model_tunnel_devc.csv").string(),
                "--scale", "model", "--scale-factor", "10"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto info = Cli({"info", "model_tunnel"});
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("model 1:10"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("peak 15.0 kW"), std::string::npos) << info.out;
}

TEST_F(CliTest, AnFdsScaleFactorThatIsNotANumberIsOneLineNamingTheOption) {
  const fs::path fds = fs::path(TS_TEST_DATA_DIR) / "import" / "fds-model-tunnel";
  auto r = Cli({"import", "--fds", (fds / "model_tunnel.fds").string(), (fds / "model_tunnel_devc.csv").string(),
                "--scale", "model", "--scale-factor", "ten"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--scale-factor: 'ten' is not a number"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST_F(CliTest, FdsTunnelOptionMustBeThreeNumbers) {
  const fs::path fds = fs::path(TS_TEST_DATA_DIR) / "import" / "fds-model-tunnel";
  auto r = Cli({"import", "--fds", (fds / "model_tunnel.fds").string(), (fds / "model_tunnel_devc.csv").string(),
                "--tunnel", "10,0.4"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--tunnel"), std::string::npos) << r.err;
}

class CliScienceTest : public CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    ASSERT_EQ(Cli({"import", std::string(TS_SAMPLES_DIR) + "/memorial-615b"}).exit_code, 0);
  }
  std::string Route(const std::string& text) {
    const fs::path p = dir_ / "route.csv";
    std::ofstream(p) << text;
    return p.string();
  }
};

TEST_F(CliScienceTest, ProbeJsonHasOneKeyPerField) {
  auto r = Cli({"probe", "memorial-615b", "--t", "1200", "--at", "620,0,6;100,0,1.6", "--fields",
                "temperature,co,visibility", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"points\":[{\"x_m\":620,"), std::string::npos) << r.out;
  for (const char* key : {"\"temperature\":", "\"co\":", "\"visibility\":"})
    EXPECT_NE(r.out.find(key), std::string::npos) << key;
}

TEST_F(CliScienceTest, ProbeMethodsDifferButAllAnswer) {
  std::string last;
  for (const char* m : {"pile", "idw", "rbf", "delaunay"}) {
    auto r = Cli({"probe", "memorial-615b", "--t", "1200", "--at", "660,0,5", "--method", m, "--json"});
    ASSERT_EQ(r.exit_code, 0) << m << ": " << r.err;
    EXPECT_NE(r.out, last);
    last = r.out;
  }
}

TEST_F(CliScienceTest, ProbeRefusesUnknownFieldsMethodsAndOutsidePoints) {
  auto field = Cli({"probe", "memorial-615b", "--t", "10", "--at", "1,0,1", "--fields", "humidity"});
  EXPECT_EQ(field.exit_code, 1);
  EXPECT_NE(field.err.find("humidity"), std::string::npos);
  EXPECT_EQ(Cli({"probe", "memorial-615b", "--t", "10", "--at", "1,0,1", "--method", "kriging"}).exit_code, 1);
  auto outside = Cli({"probe", "memorial-615b", "--t", "10", "--at", "1,0,1;1,0,99"});
  EXPECT_EQ(outside.exit_code, 1);
  EXPECT_NE(outside.err.find("point 2"), std::string::npos) << outside.err;
}

TEST_F(CliScienceTest, VisibilityJsonFollowsTheContract) {
  auto r = Cli({"visibility", "memorial-615b", "--t", "1200", "--from", "700,0,1.6", "--dir", "-1,0,0", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* key : {"\"distance_m\":", "\"reason\":", "\"end\":[", "\"optical_depth\":"})
    EXPECT_NE(r.out.find(key), std::string::npos) << key << " in " << r.out;
  auto clean = Cli({"visibility", "memorial-615b", "--t", "0", "--from", "100,0,1.6", "--dir", "0,1,0", "--json"});
  EXPECT_NE(clean.out.find("\"reason\":\"wall\""), std::string::npos) << clean.out;
  EXPECT_NE(clean.out.find("\"distance_m\":4.4"), std::string::npos) << clean.out;
}

TEST_F(CliScienceTest, VisibilityWithAZeroDirectionIsAUserError) {
  auto r = Cli({"visibility", "memorial-615b", "--t", "10", "--from", "100,0,1.6", "--dir", "0,0,0"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("dir"), std::string::npos) << r.err;
}

TEST_F(CliScienceTest, DoseJsonCarriesTotalsAndEveryStep) {
  const std::string route = Route("x_m,y_m,z_m\n700,0,1.6\n800,0,1.6\n");
  auto r = Cli({"dose", "memorial-615b", "--route", route, "--speed", "1.2", "--start", "900", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* key : {"\"fed\":", "\"fed_gas\":", "\"fed_co2\":", "\"fed_heat\":", "\"governing\":",
                          "\"t_fed_0_3_s\":", "\"t_fed_1_s\":", "\"mode\":\"seed\"", "\"full_scale_time\":true",
                          "\"steps\":[{\"t_s\":900,", "\"optical_density_per_m\":", "\"visibility_m\":"})
    EXPECT_NE(r.out.find(key), std::string::npos) << key;
}

TEST_F(CliScienceTest, DoseDownstreamOfTheFireExceedsDoseUpstream) {
  auto fed = [&](const std::string& route) {
    auto r = Cli({"dose", "memorial-615b", "--route", Route(route), "--speed", "1", "--start", "600", "--json"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return std::stod(r.out.substr(r.out.find("\"fed\":") + 6));
  };
  EXPECT_GT(fed("x_m,y_m,z_m\n640,0,1.6\n760,0,1.6\n"), 10 * fed("x_m,y_m,z_m\n50,0,1.6\n170,0,1.6\n"));
}

TEST_F(CliScienceTest, DoseRefusesARouteOutsideTheTunnel) {
  auto r = Cli({"dose", "memorial-615b", "--route", Route("x_m,y_m,z_m\n700,0,1.6\n900,0,1.6\n"), "--speed", "1"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("waypoint 2"), std::string::npos) << r.err;
}

TEST_F(CliScienceTest, SweepGivesADepartureForEveryStart) {
  auto r = Cli({"sweep", "memorial-615b", "--route", Route("x_m,y_m,z_m\n640,0,1.6\n700,0,1.6\n"), "--speed", "1",
                "--from", "0", "--to", "600", "--every", "300", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::size_t n = 0;
  for (std::size_t p = 0; (p = r.out.find("\"start_s\":", p)) != std::string::npos; ++p) ++n;
  EXPECT_EQ(n, 3u);
  EXPECT_NE(r.out.find("\"latest_safe_start_s\":"), std::string::npos);
}

TEST_F(CliScienceTest, DoseAtAPointOverATimeRange) {
  auto r = Cli({"dose", "memorial-615b", "--at", "660,0,1.6", "--from", "600", "--to", "660", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"steps\":[{\"t_s\":600,\"x_m\":660,"), std::string::npos) << r.out.substr(0, 300);
  EXPECT_EQ(Cli({"dose", "memorial-615b", "--at", "660,0,1.6", "--from", "600", "--to", "500"}).exit_code, 1);
}

TEST_F(CliScienceTest, InfoReportsTheCalibratedCorrelations) {
  auto text = Cli({"info", "memorial-615b"});
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("    co: calibrated, slope "), std::string::npos) << text.out.substr(0, 1500);
  EXPECT_NE(text.out.find("    o2: default"), std::string::npos);
  auto json = Cli({"info", "memorial-615b", "--json"});
  for (const char* key : {"\"calibration\":[{\"quantity\":\"o2\"", "\"status\":\"calibrated\"", "\"windows\":[{",
                          "\"residual_radius_m\":", "\"rms_residual\":"})
    EXPECT_NE(json.out.find(key), std::string::npos) << key;
}

TEST_F(CliScienceTest, ProbeSaysWhereEachFieldComesFromAndGivesErrors) {
  auto r = Cli({"probe", "memorial-615b", "--t", "1200", "--at", "650,0,1.6", "--fields", "co,co_error,o2", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"sources\":{\"co\":\"measured\",\"co_error\":\"measured\",\"o2\":\"derived-default\"}"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("\"co_error\":"), std::string::npos);
}

TEST_F(CliScienceTest, DoseHasABandUnlessAskedNot) {
  const std::vector<std::string> at = {"dose", "memorial-615b", "--at", "660,0,1.6", "--from", "600", "--to", "700"};
  auto text = Cli(at);
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("band (inputs moved by 1.0 error estimate): FED low "), std::string::npos) << text.out;
  auto args = at;
  args.insert(args.end(), {"--band", "2", "--json"});
  auto two = Cli(args);
  EXPECT_NE(two.out.find("\"band\":{\"sigmas\":2,\"fed_low\":"), std::string::npos) << two.out.substr(0, 400);
  args = at;
  args.insert(args.end(), {"--no-band", "--json"});
  EXPECT_NE(Cli(args).out.find("\"band\":null"), std::string::npos);
  args = at;
  args.insert(args.end(), {"--band", "-1"});
  auto bad = Cli(args);
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("--band"), std::string::npos) << bad.err;
}

}  // namespace
