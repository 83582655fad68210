#include "ts/import/fds.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "test_files.h"
#include "ts/import/bundle.h"

namespace ts::import {
namespace {

namespace fs = std::filesystem;
using testing::ErrorMentions;

// Runs ReadFds on the trimmed model tunnel (tests/data/import/fds-model-tunnel) or on hand-made
// cases written into this test's folder.
class FdsTest : public ::testing::Test {
 protected:
  static fs::path Sample() { return fs::path(TS_TEST_DATA_DIR) / "import" / "fds-model-tunnel"; }
  fs::path CopySample() {
    testing::CopyFolder(Sample(), tmp_.path() / "case");
    return tmp_.path() / "case";
  }
  Result<FdsCase> Read(const fs::path& dir, const FdsOptions& options = {}) {
    return ReadFds(dir / "model_tunnel.fds", dir / "model_tunnel_devc.csv", options);
  }
  // The sample with the first device's cell on devc line `line` (from 1) replaced by `cell`.
  fs::path SampleWithCell(std::size_t line, const std::string& cell) {
    fs::path dir = CopySample();
    std::vector<std::string> lines = testing::Lines(dir / "model_tunnel_devc.csv");
    std::string& row = lines[line - 1];
    const std::size_t first = row.find(',') + 1;
    row.replace(first, row.find(',', first) - first, cell);
    testing::WriteLines(dir / "model_tunnel_devc.csv", lines);
    return dir;
  }
  // Writes a small case from its two files' text.
  fs::path WriteCase(const std::string& fds, const std::string& devc) {
    fs::path dir = tmp_.path() / "small";
    fs::create_directories(dir);
    testing::WriteAll(dir / "model_tunnel.fds", fds);
    testing::WriteAll(dir / "model_tunnel_devc.csv", devc);
    return dir;
  }

  testing::TempDir tmp_;
};

const core::Sensor* FindSensor(const core::Experiment& e, std::string_view id) {
  for (const core::Sensor& s : e.sensors)
    if (s.id == id) return &s;
  return nullptr;
}

int CountKind(const core::Experiment& e, core::SensorKind kind) {
  return static_cast<int>(
      std::count_if(e.sensors.begin(), e.sensors.end(), [&](const core::Sensor& s) { return s.kind == kind; }));
}

bool AnyNoteMentions(const FdsCase& c, std::string_view text) {
  return std::any_of(c.notes.begin(), c.notes.end(), [&](const std::string& n) { return n.find(text) != n.npos; });
}

TEST_F(FdsTest, ImportsTheThermocouplesOfTheModelTunnel) {
  Result<FdsCase> c = Read(Sample());
  ASSERT_TRUE(c.ok()) << c.status().ToString();
  const core::Experiment& e = c->experiment;
  EXPECT_EQ(CountKind(e, core::SensorKind::kThermocouple), 58);
  const core::Sensor* tc = FindSensor(e, "TC_x3.5000_y0.2000_z0.2550");
  ASSERT_NE(tc, nullptr);
  ASSERT_EQ(tc->series.times_s.size(), 121u);
  EXPECT_EQ(tc->series.times_s.front(), 0.0);
  EXPECT_EQ(tc->series.times_s.back(), 120.0);  // " 1.2000000E+002", the csv's last row
  EXPECT_EQ(tc->series.times_s[60], 60.002697);
  EXPECT_EQ(tc->series.values[60], 266.49851f);  // " 2.6649851E+002" in the csv
}

TEST_F(FdsTest, ConvertsGasFractionsAndKeepsSmoke) {
  Result<FdsCase> c = Read(Sample());
  ASSERT_TRUE(c.ok()) << c.status().ToString();
  const core::Experiment& e = c->experiment;
  EXPECT_EQ(CountKind(e, core::SensorKind::kGasAnalyser), 6);
  EXPECT_EQ(CountKind(e, core::SensorKind::kSmokeMeter), 2);
  EXPECT_EQ(e.sensors.size(), 66u);
  const core::Sensor* o2 = FindSensor(e, "XO2_x3.1000_y0.2000_z0.2850");
  ASSERT_NE(o2, nullptr);
  EXPECT_EQ(o2->quantity, core::Quantity::kO2);
  EXPECT_FLOAT_EQ(o2->series.values.back(), 19.408424f);  // 1.9408424E-001 mol/mol
  const core::Sensor* co = FindSensor(e, "XCO_x3.1000_y0.2000_z0.2850");
  ASSERT_NE(co, nullptr);
  EXPECT_EQ(co->quantity, core::Quantity::kCo);
  EXPECT_FLOAT_EQ(co->series.values[60], 417.25050f);  // 4.1725050E-004 mol/mol
  EXPECT_TRUE(AnyNoteMentions(*c, "skipped 2 VISIBILITY devices"));
}

TEST_F(FdsTest, TakesTheTunnelFromTheMeshAndCentresY) {
  Result<FdsCase> c = Read(Sample());
  ASSERT_TRUE(c.ok()) << c.status().ToString();
  const core::ExperimentInfo& info = c->experiment.info;
  EXPECT_EQ(info.name, "model_tunnel");
  EXPECT_EQ(info.title, "FDS case model_tunnel");
  EXPECT_EQ(info.source, "FDS input model_tunnel.fds");
  EXPECT_NE(info.description.find("Model tunnel 10x0.4x0.3 m"), std::string::npos);
  EXPECT_DOUBLE_EQ(info.tunnel.length_m, 10.0);
  EXPECT_DOUBLE_EQ(info.tunnel.width_m, 0.4);
  EXPECT_DOUBLE_EQ(info.tunnel.height_m, 0.3);
  const core::Sensor* tc = FindSensor(c->experiment, "TC_x5.5000_y0.0667_z0.2550");
  ASSERT_NE(tc, nullptr);
  EXPECT_NEAR(tc->position.x, 5.5, 1e-12);
  EXPECT_NEAR(tc->position.y, 0.066667 - 0.2, 1e-12);
  EXPECT_NEAR(tc->position.z, 0.255, 1e-12);
  EXPECT_EQ(info.derivation.at("ambient_temperature_c"), 20.0);
}

TEST_F(FdsTest, FindsTheBurnerAndTheInlet) {
  Result<FdsCase> c = Read(Sample());
  ASSERT_TRUE(c.ok()) << c.status().ToString();
  const core::ExperimentInfo& info = c->experiment.info;
  EXPECT_NEAR(info.fire.base_centre.x, 3.0, 1e-6);
  EXPECT_NEAR(info.fire.base_centre.y, 0.0, 1e-6);
  EXPECT_NEAR(info.fire.base_centre.z, 0.0, 1e-12);
  EXPECT_NEAR(info.fire.size_m.x, 0.171428, 1e-6);
  EXPECT_NEAR(info.fire.size_m.y, 0.133334, 1e-6);
  EXPECT_NEAR(info.fire.size_m.z, 0.03, 1e-12);  // a floor vent, one cell thick
  ASSERT_TRUE(info.fire.peak_hrr_kw.has_value());
  EXPECT_NEAR(*info.fire.peak_hrr_kw, 15.0, 0.01);
  EXPECT_EQ(info.ventilation.kind, "longitudinal");
  EXPECT_EQ(info.ventilation.velocity_m_s, 0.5);
  EXPECT_EQ(info.ventilation.direction, "+x");
}

TEST_F(FdsTest, OptionsOverrideTunnelAndName) {
  FdsOptions options;
  options.tunnel = core::Tunnel{8.0, 0.4, 0.3, "rectangular"};
  options.name = "sp-model";
  Result<FdsCase> c = Read(Sample(), options);
  ASSERT_TRUE(c.ok()) << c.status().ToString();
  EXPECT_EQ(c->experiment.info.name, "sp-model");
  EXPECT_EQ(c->experiment.info.tunnel.length_m, 8.0);
  EXPECT_EQ(FindSensor(c->experiment, "TC_x9.5000_y0.2000_z0.0450"), nullptr);
  EXPECT_TRUE(AnyNoteMentions(*c, "outside the tunnel box"));
}

FdsOptions Scaled(std::optional<std::string> scale, std::optional<double> factor) {
  FdsOptions options;
  options.scale = std::move(scale);
  options.scale_factor = factor;
  return options;
}

TEST_F(FdsTest, WithoutAScaleTheCaseIsFullScaleWithANote) {
  auto c = Read(Sample());
  ASSERT_TRUE(c.ok()) << c.status().ToString();
  EXPECT_EQ(c->experiment.info.scale, "full");
  EXPECT_EQ(c->experiment.info.scale_factor, 1.0);
  EXPECT_TRUE(std::any_of(c->notes.begin(), c->notes.end(),
                          [](const std::string& n) { return n.find("--scale model --scale-factor N") != std::string::npos; }));
}

TEST_F(FdsTest, AModelScaleAndItsFactorAreTaken) {
  auto c = Read(Sample(), Scaled("model", 10.0));
  ASSERT_TRUE(c.ok()) << c.status().ToString();
  EXPECT_EQ(c->experiment.info.scale, "model");
  EXPECT_EQ(c->experiment.info.scale_factor, 10.0);
  auto implied = Read(Sample(), Scaled(std::nullopt, 25.0));  // a factor alone means a model
  ASSERT_TRUE(implied.ok()) << implied.status().ToString();
  EXPECT_EQ(implied->experiment.info.scale, "model");
}

TEST_F(FdsTest, AScaleOutOfItsRangeIsRefusedNamingTheOption) {
  const std::vector<std::pair<FdsOptions, std::string>> cases = {
      {Scaled("half", std::nullopt), "--scale: must be 'full' or 'model'"},
      {Scaled("model", std::nullopt), "--scale-factor: a model at 1:N needs N > 1"},
      {Scaled("model", 0.5), "--scale-factor: a model at 1:N needs N > 1"},
      {Scaled("full", 4.0), "--scale-factor: must be 1 for --scale full"},
  };
  for (const auto& [options, message] : cases) {
    const Status s = Read(Sample(), options).status();
    EXPECT_EQ(s.code(), StatusCode::kInvalidArgument) << message;
    EXPECT_NE(s.message().find(message), std::string::npos) << s.message();
    EXPECT_EQ(s.message().find('\n'), std::string::npos) << s.message();
  }
}

TEST_F(FdsTest, TheBurnersHeatReleaseIsReadFromTheInput) {
  // HRRPUA 656.25 kW/m2 over the 0.171 x 0.133 m burner: 15 kW.
  auto c = Read(Sample());
  ASSERT_TRUE(c.ok()) << c.status().ToString();
  ASSERT_TRUE(c->experiment.info.fire.peak_hrr_kw.has_value());
  EXPECT_NEAR(*c->experiment.info.fire.peak_hrr_kw, 15.0, 0.05);
}

TEST_F(FdsTest, BadNumberNamesFileLineAndColumn) {
  fs::path dir = SampleWithCell(10, " 2.0000000E+0x1");
  Status s = Read(dir).status();
  EXPECT_TRUE(ErrorMentions(s, {(dir / "model_tunnel_devc.csv").string() + ":10:", "column TC_x0.5000_y0.2000_z0.0450",
                                "' 2.0000000E+0x1' is not a number"}));
}

// Found by fuzzing (tests/fuzz, target fds): a finite number beyond float32 was stored as infinity,
// so the import succeeded and its export could not be read back.
TEST_F(FdsTest, ValueBeyondFloat32NamesFileLineAndColumn) {
  fs::path dir = SampleWithCell(3, " 2.0000000E+081");
  Status s = Read(dir).status();
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_TRUE(ErrorMentions(s, {(dir / "model_tunnel_devc.csv").string() + ":3:", "column TC_x0.5000_y0.2000_z0.0450",
                                "out of the float32 range"}));
}

// Found by fuzzing (tests/fuzz, target fds): a CHID that is not UTF-8 became the title, which no
// bundle (TOML) can hold and no client can parse; so could a devc ID, quoted in a note.
TEST_F(FdsTest, TextThatIsNotUtf8NamesFileLineAndField) {
  const std::string rest = "&MESH XB=0,100,0,10,0,6 /\n&DEVC ID='T1', QUANTITY='THERMOCOUPLE', XYZ=1,5,1 /\n";
  fs::path dir = WriteCase("&HEAD CHID='model_t\xc1nnel' /\n" + rest, "s,C\nTime,T1\n0.0,20.0\n");
  EXPECT_TRUE(ErrorMentions(Read(dir).status(), {"model_tunnel.fds:1:", "&HEAD CHID", "not valid UTF-8"}));
  dir = WriteCase("&HEAD CHID='c' /\n" + rest, "s,C,C\nTime,T1,T\xfd\n0.0,20.0,21.0\n");
  EXPECT_TRUE(ErrorMentions(Read(dir).status(), {"model_tunnel_devc.csv:2:", "column 3", "not valid UTF-8"}));
}

TEST_F(FdsTest, DeviceWithoutColumnIsANote) {
  fs::path dir = CopySample();
  std::string fds = testing::ReadAll(dir / "model_tunnel.fds");
  fds.insert(fds.find("&TAIL"), "&DEVC ID='TC_DROPPED', QUANTITY='THERMOCOUPLE', XYZ=1,0.2,0.1 /\n");
  testing::WriteAll(dir / "model_tunnel.fds", fds);
  Result<FdsCase> c = Read(dir);
  ASSERT_TRUE(c.ok()) << c.status().ToString();
  EXPECT_EQ(c->experiment.sensors.size(), 66u);
  EXPECT_TRUE(AnyNoteMentions(*c, "TC_DROPPED"));
}

TEST_F(FdsTest, ColumnWithoutDeviceIsANote) {
  fs::path dir = CopySample();
  std::string fds = testing::ReadAll(dir / "model_tunnel.fds");
  std::size_t at = fds.find("&DEVC ID='K_x4.1000");
  fds.erase(at, fds.find('\n', at) + 1 - at);
  testing::WriteAll(dir / "model_tunnel.fds", fds);
  Result<FdsCase> c = Read(dir);
  ASSERT_TRUE(c.ok()) << c.status().ToString();
  EXPECT_EQ(c->experiment.sensors.size(), 65u);
  EXPECT_TRUE(AnyNoteMentions(*c, "K_x4.1000_y0.2000_z0.2850"));
}

TEST_F(FdsTest, ReadsMultiLineRecordsAnObstacleBurnerAndNaturalFlow) {
  fs::path dir = WriteCase(
      "Comment text outside records is ignored, even with 'quotes' and a / slash.\n"
      "&HEAD CHID=\"Small Case\" /\n"
      "&MESH XB=-5,15,  -1,1, 0,2 /\n"
      "&SURF ID='FIRE', HRRPUA=500. /\n"
      "&OBST XB=4,6,-0.5,0.5,0,0.5, SURF_IDS='FIRE','INERT','INERT' /\n"
      "&VENT MB='XMIN', SURF_ID='OPEN' /\n"
      "&DEVC ID=\"T 1\",\n"
      "      QUANTITY='TEMPERATURE'   ! a comment inside the record\n"
      "      XYZ=0.0, 0.5, 1.5 /\n"
      "&DEVC ID='O2', QUANTITY='VOLUME FRACTION', SPEC_ID='OXYGEN', XYZ=10,-0.5,1 /\n",
      "s,C,mol/mol\r\nTime,\"T 1\",\"O2\"\r\n 0.0E+000, 2.0E+001, 2.09E-001\r\n 1.0E+000, 2.5E+001,\r\n");
  Result<FdsCase> c = ReadFds(dir / "model_tunnel.fds", dir / "model_tunnel_devc.csv", {});
  ASSERT_TRUE(c.ok()) << c.status().ToString();
  const core::Experiment& e = c->experiment;
  EXPECT_EQ(e.info.name, "small-case");
  EXPECT_EQ(e.info.tunnel.length_m, 20.0);
  ASSERT_EQ(e.sensors.size(), 2u);
  EXPECT_EQ(e.sensors[0].id, "T_1");
  EXPECT_EQ(e.sensors[0].position, (core::Vec3{5.0, 0.5, 1.5}));
  EXPECT_EQ(e.sensors[0].series.values[1], 25.0f);
  EXPECT_FLOAT_EQ(e.sensors[1].series.values[0], 20.9f);
  EXPECT_TRUE(std::isnan(e.sensors[1].series.values[1]));
  EXPECT_EQ(e.info.fire.base_centre, (core::Vec3{10.0, 0.0, 0.0}));
  EXPECT_EQ(e.info.fire.peak_hrr_kw, 500.0 * 2.0);
  EXPECT_EQ(e.info.ventilation.kind, "natural");
}

TEST_F(FdsTest, NoBurnerPutsTheFireAtTheCentre) {
  fs::path dir = WriteCase(
      "&HEAD CHID='c' /\n&MESH XB=0,100,0,10,0,6 /\n"
      "&DEVC ID='T1', QUANTITY='THERMOCOUPLE', XYZ=1,5,1 /\n",
      "s,C\nTime,T1\n0.0,20.0\n");
  Result<FdsCase> c = ReadFds(dir / "model_tunnel.fds", dir / "model_tunnel_devc.csv", {});
  ASSERT_TRUE(c.ok()) << c.status().ToString();
  EXPECT_EQ(c->experiment.info.fire.base_centre, (core::Vec3{50.0, 0.0, 0.0}));
  EXPECT_EQ(c->experiment.info.fire.size_m, (core::Vec3{1.0, 1.0, 1.0}));
  EXPECT_TRUE(AnyNoteMentions(*c, "tunnel centre"));
}

TEST_F(FdsTest, UnterminatedRecordNamesItsLine) {
  fs::path dir = WriteCase("&HEAD CHID='c' /\n&MESH XB=0,100,0,10,0,6\n&DEVC ID='T1' /\n", "s\nTime\n");
  Status s = ReadFds(dir / "model_tunnel.fds", dir / "model_tunnel_devc.csv", {}).status();
  EXPECT_TRUE(ErrorMentions(s, {"model_tunnel.fds:2:", "&MESH"}));
}

TEST_F(FdsTest, ImportedCaseExportsAsABundle) {
  Result<FdsCase> c = Read(Sample());
  ASSERT_TRUE(c.ok()) << c.status().ToString();
  ASSERT_TRUE(WriteBundle(c->experiment, tmp_.path() / "bundle").ok());
  Result<core::Experiment> back = ReadBundle(tmp_.path() / "bundle");
  ASSERT_TRUE(back.ok()) << back.status().ToString();
  ASSERT_EQ(back->sensors.size(), c->experiment.sensors.size());
  EXPECT_EQ(back->sensors[20].series.values, c->experiment.sensors[20].series.values);
  EXPECT_EQ(back->info.fire.size_m, c->experiment.info.fire.size_m);
}

}  // namespace
}  // namespace ts::import
