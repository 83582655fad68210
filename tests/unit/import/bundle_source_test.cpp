// BundleSource, the bundle streamed into the store: it stores what ReadBundle reads, and refuses
// what ReadBundle refuses with the very same message, the same problem first when a bundle has
// several (a bad cell before a column that matches no sensor, a quote left open before a bad cell,
// a bad bundle before a taken name).
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "test_files.h"
#include "ts/import/bundle.h"
#include "ts/import/bundle_source.h"
#include "ts/store/experiment_store.h"
#include "ts/testing/same_experiment.h"

namespace ts::import {
namespace {

namespace fs = std::filesystem;

class BundleSourceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    CopySample();
    auto store = store::ExperimentStore::Open(tmp_.path() / "store.db");
    ASSERT_TRUE(store.ok()) << store.status().ToString();
    store_ = std::move(store).value();
  }
  fs::path dir() const { return tmp_.path() / "memorial-615b"; }
  // Makes dir() a fresh copy of samples/memorial-615b.
  void CopySample() {
    fs::remove_all(dir());
    testing::CopyFolder(fs::path(TS_SAMPLES_DIR) / "memorial-615b", dir());
  }
  fs::path File(const char* name) const { return dir() / name; }

  // The streamed import of dir() into store_; its status, and whether BundleSource said it was the bundle's.
  Status Streamed(bool* from_bundle = nullptr) {
    auto source = BundleSource::Open(dir());
    if (from_bundle != nullptr) *from_bundle = true;
    if (!source.ok()) return source.status();
    auto imported = store_->ImportFrom(**source, store::IfExists::kRefuse);
    if (from_bundle != nullptr) *from_bundle = (*source)->failed();
    return imported.status();
  }
  // Expects the streamed import of dir() to succeed and to store what ReadBundle reads.
  void ExpectStoresWhatReadBundleReads() {
    ASSERT_TRUE(Streamed().ok());
    auto read = ReadBundle(dir());
    ASSERT_TRUE(read.ok()) << read.status().ToString();
    auto loaded = store_->Load("memorial-615b");
    ASSERT_TRUE(loaded.ok()) << loaded.status().ToString();
    ::ts::testing::ExpectSameExperiment(*read, *loaded);
  }
  // Expects the streamed import to fail exactly as ReadBundle does, and to store nothing.
  void ExpectSameRefusal() {
    const Status read = ReadBundle(dir()).status();
    ASSERT_FALSE(read.ok());
    bool from_bundle = false;
    const Status streamed = Streamed(&from_bundle);
    EXPECT_EQ(streamed.code(), read.code()) << streamed.ToString();
    EXPECT_EQ(streamed.message(), read.message());
    EXPECT_TRUE(from_bundle);
    auto list = store_->List();
    ASSERT_TRUE(list.ok());
    EXPECT_TRUE(list->empty());
  }
  // Sets one cell of a series table (1-based line, 0-based cell).
  void EditCell(const char* file, std::size_t line, std::size_t cell, const std::string& text) {
    testing::EditCell(File(file), line, cell, text);
  }

  testing::TempDir tmp_;
  std::unique_ptr<store::ExperimentStore> store_;
};

TEST_F(BundleSourceTest, StoresWhatReadBundleReads) { ExpectStoresWhatReadBundleReads(); }

TEST_F(BundleSourceTest, StoresWhatReadBundleReadsFromCrlfBomQuotedAndMissingCells) {
  EditCell("readings.csv", 3, 1, "");
  EditCell("readings.csv", 4, 2, "NaN");
  for (const char* name : {"sensors.csv", "readings.csv", "signals.csv"}) {
    std::string crlf = "\xEF\xBB\xBF";
    for (const std::string& line : testing::Lines(File(name))) crlf += line + "\r\n";
    testing::WriteAll(File(name), crlf);
  }
  testing::ReplaceInLine(File("readings.csv"), 1, "TC_214_A", "\"TC_214_A\"");
  ExpectStoresWhatReadBundleReads();
}

TEST_F(BundleSourceTest, StoresABundleWithoutSignals) {
  fs::remove(File("signals.csv"));
  ASSERT_TRUE(Streamed().ok());
  auto loaded = store_->Load("memorial-615b");
  ASSERT_TRUE(loaded.ok()) << loaded.status().ToString();
  EXPECT_TRUE(loaded->signals.empty());
  EXPECT_EQ(loaded->sensors.size(), 214u);
}

TEST_F(BundleSourceTest, RefusesWhatReadBundleRefuses) {
  // Each case breaks a fresh copy of the sample in one place.
  const std::vector<std::pair<const char*, std::function<void()>>> cases = {
      {"a bad cell", [&] { EditCell("readings.csv", 6, 2, "abc"); }},
      {"times that do not increase", [&] { EditCell("readings.csv", 5, 0, "3.00"); }},
      {"a truncated last line",
       [&] {
         std::string text = testing::ReadAll(File("readings.csv"));
         text.resize(text.size() - 40);
         testing::WriteAll(File("readings.csv"), text);
       }},
      {"a column without a sensor", [&] { testing::ReplaceInLine(File("readings.csv"), 1, "TC_214_B,", "TC_999_X,"); }},
      {"a sensor without a column",
       [&] {
         std::vector<std::string> lines = testing::Lines(File("sensors.csv"));
         lines.push_back("NO_SUCH_SENSOR,thermocouple,temperature,C,1.0,0.0,1.0");
         testing::WriteLines(File("sensors.csv"), lines);
       }},
      {"a duplicate column", [&] { testing::ReplaceInLine(File("readings.csv"), 1, "TC_214_B,", "TC_214_A,"); }},
  };
  for (const auto& [what, edit] : cases) {
    SCOPED_TRACE(what);
    CopySample();
    edit();
    ExpectSameRefusal();
  }
}

TEST_F(BundleSourceTest, RefusesBadSensorsAndTomlAndAMissingFileAsReadBundle) {
  testing::ReplaceInLine(File("sensors.csv"), 2, "thermocouple", "barometer");
  ExpectSameRefusal();
  testing::ReplaceInLine(File("sensors.csv"), 2, "barometer", "thermocouple");
  testing::EditLine(File("experiment.toml"), 10, "# length_m removed");
  ExpectSameRefusal();
  CopySample();
  fs::remove(File("readings.csv"));
  ExpectSameRefusal();
}

TEST_F(BundleSourceTest, RefusesABadCellBeforeAColumnWithoutASensorAsReadBundle) {
  EditCell("readings.csv", 40, 7, "12abc");
  testing::ReplaceInLine(File("readings.csv"), 1, "TC_214_B,", "TC_999_X,");
  ExpectSameRefusal();
  EXPECT_NE(ReadBundle(dir()).status().message().find("12abc"), std::string::npos);
}

TEST_F(BundleSourceTest, RefusesAQuoteLeftOpenBeforeABadCellAsReadBundle) {
  EditCell("readings.csv", 6, 2, "abc");
  EditCell("readings.csv", 80, 3, "\"open");
  ExpectSameRefusal();
  EXPECT_NE(ReadBundle(dir()).status().message().find("never closed"), std::string::npos);
}

TEST_F(BundleSourceTest, RefusesBadSignalsAsReadBundle) {
  EditCell("signals.csv", 9, 1, "1.5x");
  ExpectSameRefusal();
  EditCell("signals.csv", 9, 1, "7");
  testing::ReplaceInLine(File("signals.csv"), 1, "hrr_kw", "HRR kW");
  EditCell("signals.csv", 30, 2, "x");  // a bad cell comes before a bad name, as ReadBundle reads them
  ExpectSameRefusal();
  EXPECT_NE(ReadBundle(dir()).status().message().find("'x' is not a number"), std::string::npos);
  EditCell("signals.csv", 30, 2, "8");
  ExpectSameRefusal();
  EXPECT_NE(ReadBundle(dir()).status().message().find("signal names"), std::string::npos);
}

TEST_F(BundleSourceTest, ABadBundleIsReportedBeforeATakenName) {
  ASSERT_TRUE(Streamed().ok());
  EditCell("readings.csv", 6, 2, "abc");
  bool from_bundle = false;
  EXPECT_EQ(Streamed(&from_bundle).message(), ReadBundle(dir()).status().message());
  EXPECT_TRUE(from_bundle);
  EditCell("readings.csv", 6, 2, "1");
  const Status taken = Streamed(&from_bundle);
  EXPECT_EQ(taken.code(), StatusCode::kAlreadyExists) << taken.ToString();
  EXPECT_FALSE(from_bundle);
}

}  // namespace
}  // namespace ts::import
