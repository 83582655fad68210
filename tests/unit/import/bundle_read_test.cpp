#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "test_files.h"
#include "ts/import/bundle.h"

namespace ts::import {
namespace {

namespace fs = std::filesystem;
using testing::ErrorMentions;

// Reads copies of the sample bundle that each test breaks in one place.
class BundleReadTest : public ::testing::Test {
 protected:
  // Copies samples/memorial-615b into this test's folder and returns the copy.
  fs::path CopySample() {
    fs::path dir = tmp_.path() / "memorial-615b";
    testing::CopyFolder(fs::path(TS_SAMPLES_DIR) / "memorial-615b", dir);
    return dir;
  }
  fs::path File(const char* name) const { return tmp_.path() / "memorial-615b" / name; }
  Status ReadStatus() { return ReadBundle(tmp_.path() / "memorial-615b").status(); }
  // Asserts the read fails naming `file`:`line` and every one of `parts`.
  ::testing::AssertionResult ExpectErrorMentions(const char* file, std::size_t line, std::vector<std::string> parts) {
    parts.push_back(File(file).string() + ":" + std::to_string(line) + ":");
    return ErrorMentions(ReadStatus(), parts);
  }
  // Sets one cell of readings.csv (1-based line, 0-based cell).
  void EditCell(std::size_t line, std::size_t cell, const std::string& text) {
    testing::EditCell(File("readings.csv"), line, cell, text);
  }

  testing::TempDir tmp_;
};

const core::Sensor* FindSensor(const core::Experiment& e, std::string_view id) {
  for (const core::Sensor& s : e.sensors)
    if (s.id == id) return &s;
  return nullptr;
}

TEST_F(BundleReadTest, ReadsTheMemorialSample) {
  Result<core::Experiment> e = ReadBundle(CopySample());
  ASSERT_TRUE(e.ok()) << e.status().ToString();
  EXPECT_EQ(e->info.name, "memorial-615b");
  ASSERT_EQ(e->sensors.size(), 214u);
  const core::Series& first = e->sensors.front().series;
  ASSERT_EQ(first.times_s.size(), 86u);
  EXPECT_EQ(first.times_s.front(), 0.0);
  EXPECT_EQ(first.times_s.back(), 2507.0);
  const core::Sensor* tc = FindSensor(*e, "TC_214_B");
  ASSERT_NE(tc, nullptr);
  EXPECT_EQ(tc->series.values.front(), 9.58f);
  EXPECT_EQ(e->sensors.front().series.values.back(), 36.70f);
}

TEST_F(BundleReadTest, ReadsTheSampleMetadata) {
  Result<core::Experiment> e = ReadBundle(CopySample());
  ASSERT_TRUE(e.ok()) << e.status().ToString();
  EXPECT_DOUBLE_EQ(e->info.tunnel.length_m, 853.4);
  EXPECT_DOUBLE_EQ(e->info.fire.base_centre.x, 616.65);
  EXPECT_EQ(e->info.fire.size_m, (core::Vec3{15.3, 3.6, 0.6}));
  EXPECT_EQ(e->info.fire.peak_hrr_kw, 100000.0);
  EXPECT_EQ(e->info.ventilation.kind, "longitudinal");
  EXPECT_EQ(e->info.ventilation.velocity_m_s, 2.2);
  EXPECT_EQ(e->info.ranges.at("temperature_c"), (core::Range{0.0, 1100.0}));
  EXPECT_EQ(e->info.derivation.at("ambient_temperature_c"), 11.1);
  const core::Sensor* tc = FindSensor(*e, "TC_214_A");
  ASSERT_NE(tc, nullptr);
  EXPECT_EQ(tc->position, (core::Vec3{19.2, 0.0, 0.3}));
}

TEST_F(BundleReadTest, ReadsTheSignals) {
  Result<core::Experiment> e = ReadBundle(CopySample());
  ASSERT_TRUE(e.ok()) << e.status().ToString();
  ASSERT_EQ(e->signals.size(), 12u);
  EXPECT_EQ(e->signals.front().name, "hrr_kw");
  ASSERT_EQ(e->signals.front().series.values.size(), 86u);
  EXPECT_EQ(e->signals.front().series.values[1], 3719.54f);
}

TEST_F(BundleReadTest, SignalsAreOptional) {
  fs::remove(CopySample() / "signals.csv");
  Result<core::Experiment> e = ReadBundle(tmp_.path() / "memorial-615b");
  ASSERT_TRUE(e.ok()) << e.status().ToString();
  EXPECT_TRUE(e->signals.empty());
}

TEST_F(BundleReadTest, EmptyAndNaNCellsAreMissingSamples) {
  CopySample();
  EditCell(3, 1, "");
  EditCell(4, 2, "NaN");
  Result<core::Experiment> e = ReadBundle(tmp_.path() / "memorial-615b");
  ASSERT_TRUE(e.ok()) << e.status().ToString();
  EXPECT_TRUE(std::isnan(e->sensors[0].series.values[1]));
  EXPECT_TRUE(std::isnan(e->sensors[1].series.values[2]));
  EXPECT_FALSE(std::isnan(e->sensors[0].series.values[2]));
}

TEST_F(BundleReadTest, AbsentThresholdsTakeTheirDefaults) {
  CopySample();
  std::string toml = testing::ReadAll(File("experiment.toml"));
  toml.replace(toml.find("[thresholds]"), std::string("[thresholds]").size(), "[thresholds_unused]");
  testing::WriteAll(File("experiment.toml"), toml);
  Result<core::Experiment> e = ReadBundle(tmp_.path() / "memorial-615b");
  ASSERT_TRUE(e.ok()) << e.status().ToString();
  EXPECT_EQ(e->info.thresholds.fire_temperature_c, 400.0);
  EXPECT_EQ(e->info.thresholds.visibility_factor, 3.0);
  EXPECT_EQ(e->info.thresholds.max_visibility_m, 30.0);
}

TEST_F(BundleReadTest, AcceptsCrlfBomAndQuotedFields) {
  fs::path dir = CopySample();
  for (const char* name : {"sensors.csv", "readings.csv"}) {
    std::string crlf = "\xEF\xBB\xBF";
    for (const std::string& line : testing::Lines(dir / name)) crlf += line + "\r\n";
    testing::WriteAll(dir / name, crlf);
  }
  testing::ReplaceInLine(dir / "readings.csv", 1, "TC_214_A", "\"TC_214_A\"");
  testing::ReplaceInLine(dir / "sensors.csv", 2, "TC_214_A", "\"TC_214_A\"");
  Result<core::Experiment> e = ReadBundle(dir);
  ASSERT_TRUE(e.ok()) << e.status().ToString();
  ASSERT_EQ(e->sensors.size(), 214u);
  EXPECT_EQ(e->sensors.front().id, "TC_214_A");
  EXPECT_EQ(e->sensors.back().series.times_s.back(), 2507.0);
}

TEST_F(BundleReadTest, TimesMustIncrease) {
  CopySample();
  EditCell(5, 0, "3.00");  // line 4 holds 18.50
  EXPECT_TRUE(ExpectErrorMentions("readings.csv", 5, {"column time_s", "does not increase"}));
}

TEST_F(BundleReadTest, DuplicatedTimeIsAnError) {
  CopySample();
  EditCell(5, 0, "18.5");  // line 4 holds 18.50
  EXPECT_TRUE(ExpectErrorMentions("readings.csv", 5, {"column time_s", "repeats the time of line 4"}));
}

TEST_F(BundleReadTest, ReadingsColumnWithoutSensor) {
  CopySample();
  testing::ReplaceInLine(File("readings.csv"), 1, "TC_214_B,", "TC_999_X,");
  EXPECT_TRUE(ExpectErrorMentions("readings.csv", 1, {"column TC_999_X", "no sensor"}));
}

TEST_F(BundleReadTest, SensorWithoutColumn) {
  CopySample();
  std::vector<std::string> lines = testing::Lines(File("sensors.csv"));
  lines.push_back("NO_SUCH_SENSOR,thermocouple,temperature,C,1.0,0.0,1.0");
  testing::WriteLines(File("sensors.csv"), lines);
  EXPECT_TRUE(ExpectErrorMentions("sensors.csv", 216, {"sensor NO_SUCH_SENSOR has no column in readings.csv"}));
}

TEST_F(BundleReadTest, DuplicateReadingsColumn) {
  CopySample();
  testing::ReplaceInLine(File("readings.csv"), 1, "TC_214_B,", "TC_214_A,");
  EXPECT_TRUE(ExpectErrorMentions("readings.csv", 1, {"column TC_214_A", "duplicate"}));
}

TEST_F(BundleReadTest, UnknownKind) {
  CopySample();
  testing::ReplaceInLine(File("sensors.csv"), 2, "thermocouple", "barometer");
  EXPECT_TRUE(ExpectErrorMentions("sensors.csv", 2, {"field kind", "'barometer'"}));
}

TEST_F(BundleReadTest, UnknownQuantity) {
  CopySample();
  testing::ReplaceInLine(File("sensors.csv"), 3, "temperature", "humidity");
  EXPECT_TRUE(ExpectErrorMentions("sensors.csv", 3, {"field quantity", "'humidity'"}));
}

TEST_F(BundleReadTest, UnknownUnit) {
  CopySample();
  testing::ReplaceInLine(File("sensors.csv"), 2, ",C,", ",furlong,");
  EXPECT_EQ(ReadStatus().message(), File("sensors.csv").string() +
                                        ":2: field unit: unknown unit 'furlong' for quantity temperature (expected C)");
}

TEST_F(BundleReadTest, KindMustMeasureItsQuantity) {
  CopySample();
  testing::ReplaceInLine(File("sensors.csv"), 2, "temperature,C", "co,ppm");
  EXPECT_TRUE(ExpectErrorMentions("sensors.csv", 2, {"field quantity", "thermocouple does not measure co"}));
}

TEST_F(BundleReadTest, SensorOutsideTheTunnelBox) {
  CopySample();
  testing::EditLine(File("sensors.csv"), 4, "TC_214_C,thermocouple,temperature,C,19.2,4.5,2.0");
  EXPECT_TRUE(ExpectErrorMentions("sensors.csv", 4, {"TC_214_C", "outside the tunnel box"}));
}

TEST_F(BundleReadTest, PositionMustBeANumber) {
  CopySample();
  testing::EditLine(File("sensors.csv"), 2, "TC_214_A,thermocouple,temperature,C,19.2m,0.0,0.3");
  EXPECT_TRUE(ExpectErrorMentions("sensors.csv", 2, {"field x_m", "'19.2m' is not a number"}));
}

TEST_F(BundleReadTest, TextInANumberField) {
  CopySample();
  EditCell(6, 2, "abc");
  EXPECT_EQ(ReadStatus().message(), File("readings.csv").string() + ":6: column TC_214_B: 'abc' is not a number");
}

TEST_F(BundleReadTest, NumberMustParseFully) {
  CopySample();
  EditCell(7, 3, "12abc");
  EXPECT_TRUE(ExpectErrorMentions("readings.csv", 7, {"column TC_214_C", "'12abc' is not a number"}));
}

TEST_F(BundleReadTest, InfinityIsNotANumber) {
  CopySample();
  EditCell(8, 1, "inf");
  EXPECT_TRUE(ExpectErrorMentions("readings.csv", 8, {"column TC_214_A", "'inf'"}));
}

TEST_F(BundleReadTest, TruncatedLastLine) {
  CopySample();
  std::vector<std::string> lines = testing::Lines(File("readings.csv"));
  std::string& last = lines.back();
  last = last.substr(0, last.find(',', last.find(',', last.find(',') + 1) + 1));  // three cells
  std::string text;
  for (const std::string& line : lines) text += line + (&line == &lines.back() ? "" : "\n");
  testing::WriteAll(File("readings.csv"), text);
  EXPECT_TRUE(ExpectErrorMentions("readings.csv", 87, {"truncated line: 3 cells, header has 215"}));
}

TEST_F(BundleReadTest, MissingRequiredKey) {
  CopySample();
  testing::EditLine(File("experiment.toml"), 10, "# length_m removed");
  EXPECT_TRUE(ExpectErrorMentions("experiment.toml", 9, {"[tunnel] length_m: required key missing"}));
}

TEST_F(BundleReadTest, BadName) {
  CopySample();
  testing::EditLine(File("experiment.toml"), 2, "name = \"Memorial 615B\"");
  EXPECT_TRUE(ExpectErrorMentions("experiment.toml", 2, {"name: 'Memorial 615B' must be lower case"}));
}

TEST_F(BundleReadTest, WrongTypeNamesTheKey) {
  CopySample();
  testing::EditLine(File("experiment.toml"), 11, "width_m = \"wide\"");
  EXPECT_TRUE(ExpectErrorMentions("experiment.toml", 11, {"[tunnel] width_m: must be a finite number"}));
}

TEST_F(BundleReadTest, TheIgnitionTimeIsReadAndAbsentByDefault) {
  EXPECT_FALSE(ReadBundle(CopySample())->info.fire.ignition_s.has_value());
  testing::EditLine(File("experiment.toml"), 20, "peak_hrr_kw = 100000.0\nignition_s = 42.5");
  Result<core::Experiment> e = ReadBundle(tmp_.path() / "memorial-615b");
  ASSERT_TRUE(e.ok()) << e.status().ToString();
  EXPECT_EQ(e->info.fire.ignition_s, 42.5);
  EXPECT_EQ(core::IgnitionTime(*e), 42.5);
}

TEST_F(BundleReadTest, AnIgnitionTimeThatIsNotANumberNamesItsLine) {
  CopySample();
  testing::EditLine(File("experiment.toml"), 20, "peak_hrr_kw = 100000.0\nignition_s = \"soon\"");
  EXPECT_TRUE(ExpectErrorMentions("experiment.toml", 21, {"[fire] ignition_s: must be a finite number"}));
}

TEST_F(BundleReadTest, FireBoxMustBeInsideTheTunnel) {
  CopySample();
  std::string toml = testing::ReadAll(File("experiment.toml"));
  toml.replace(toml.find("x_m = 616.65"), 12, "x_m = 850.00");
  testing::WriteAll(File("experiment.toml"), toml);
  EXPECT_TRUE(ErrorMentions(ReadStatus(), {"experiment.toml:", "[fire]", "not inside the tunnel"}));
}

TEST_F(BundleReadTest, VelocitySignMustAgreeWithDirection) {
  CopySample();
  std::string toml = testing::ReadAll(File("experiment.toml"));
  toml.replace(toml.find("velocity_m_s = 2.2"), 18, "velocity_m_s = -2.2");
  testing::WriteAll(File("experiment.toml"), toml);
  EXPECT_TRUE(ErrorMentions(ReadStatus(), {"experiment.toml:", "[ventilation] velocity_m_s", "disagrees"}));
}

TEST_F(BundleReadTest, RangeMinMustBeBelowMax) {
  CopySample();
  std::string toml = testing::ReadAll(File("experiment.toml"));
  toml.replace(toml.find("[0.0, 1100.0]"), 13, "[1100.0, 0.0]");
  testing::WriteAll(File("experiment.toml"), toml);
  EXPECT_TRUE(ErrorMentions(ReadStatus(), {"experiment.toml:", "[ranges] temperature_c", "min < max"}));
}

TEST_F(BundleReadTest, TomlSyntaxErrorNamesTheLine) {
  CopySample();
  testing::EditLine(File("experiment.toml"), 3, "title = \"unterminated");
  EXPECT_TRUE(ExpectErrorMentions("experiment.toml", 3, {"TOML syntax"}));
}

TEST_F(BundleReadTest, TomlSyntaxErrorIsOneLineWhenTheParserQuotesANewline) {
  // toml++ says "expected 'true', saw 'tru\n'" with the newline raw (found by the bundle fuzzer).
  CopySample();
  testing::EditLine(File("experiment.toml"), 3, "flag = tru");
  const Status status = ReadStatus();
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.message().find('\n'), std::string::npos) << status.message();
  EXPECT_NE(status.message().find("saw 'tru\\n'"), std::string::npos) << status.message();
  EXPECT_TRUE(ExpectErrorMentions("experiment.toml", 3, {"TOML syntax"}));
}

TEST_F(BundleReadTest, UnknownKeysAreIgnored) {
  CopySample();
  std::string toml = testing::ReadAll(File("experiment.toml"));
  testing::WriteAll(File("experiment.toml"), "operator = \"someone\"\n" + toml + "\n[extra]\nnote = 1\n");
  EXPECT_TRUE(ReadStatus().ok()) << ReadStatus().ToString();
}

TEST_F(BundleReadTest, MissingFileIsNotFound) {
  fs::remove(CopySample() / "readings.csv");
  Status s = ReadStatus();
  EXPECT_EQ(s.code(), StatusCode::kNotFound);
  EXPECT_TRUE(ErrorMentions(s, {File("readings.csv").string()}));
}

}  // namespace
}  // namespace ts::import
