// ExperimentStore::ImportFrom, the streamed import: what it stores is what Import stores for the
// same experiment (every table, row ids and checksums included), over many batches as over one;
// a source that fails or changes between its two readings, and a taken name, leave the file as it was.
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "store_test_support.h"
#include "ts/store/experiment_source.h"

namespace ts::store {
namespace {

using testing::Dump;
using testing::ExecRaw;
using testing::MakeExperiment;

// A table of series held in memory, handed out in batches. It can be told to fail at a row, or to
// hand out other values, on a given reading (1: the first, 2: the second).
class MemoryTable final : public RowSource {
 public:
  MemoryTable(std::vector<double> times, std::vector<std::vector<float>> series)
      : times_(std::move(times)), series_(std::move(series)) {}

  std::size_t row_count_hint() const override { return times_.size(); }
  Status Rewind() override {
    ++reading_;
    next_ = 0;
    return Status::Ok();
  }
  Status Next(RowBatch& batch) override {
    for (batch.rows = 0; batch.rows < batch.capacity && next_ < times_.size(); ++batch.rows, ++next_) {
      if (fail_ && fail_->first == reading_ && fail_->second == next_)
        return Status::InvalidArgument("memory table: bad row " + std::to_string(next_));
      batch.times_s[batch.rows] = times_[next_];
      for (std::size_t s = 0; s < series_.size(); ++s) {
        float v = series_[s][next_];
        if (alter_on_ == reading_ && next_ == times_.size() - 1 && s == series_.size() - 1)
          v = std::isnan(v) ? 0.0f : v + 1.0f;
        batch.values[s * batch.capacity + batch.rows] = v;
      }
    }
    return Status::Ok();
  }

  void FailAt(int reading, std::size_t row) { fail_ = {reading, row}; }
  void AlterOn(int reading) { alter_on_ = reading; }
  int readings() const { return reading_; }

 private:
  std::vector<double> times_;
  std::vector<std::vector<float>> series_;
  std::size_t next_ = 0;
  int reading_ = 0;
  std::optional<std::pair<int, std::size_t>> fail_;
  int alter_on_ = 0;
};

// `e` as a source. REQUIRES: its sensors share one set of times, and so do its signals.
class MemorySource final : public ExperimentSource {
 public:
  explicit MemorySource(const core::Experiment& e)
      : info_(e.info), readings_(TimesOf(e.sensors), ValuesOf(e.sensors)) {
    for (const core::Sensor& s : e.sensors) {
      sensors_.push_back(s);
      sensors_.back().series = {};
    }
    for (const core::Signal& s : e.signals) names_.push_back(s.name);
    if (!e.signals.empty()) signals_.emplace(TimesOf(e.signals), ValuesOf(e.signals));
  }

  const core::ExperimentInfo& info() const override { return info_; }
  const std::vector<core::Sensor>& sensors() const override { return sensors_; }
  RowSource& readings() override { return readings_; }
  Result<SignalTable> Signals() override {
    SignalTable table;
    if (signals_) {
      table.names = names_;
      table.table = &*signals_;
    }
    return table;
  }

  MemoryTable& readings_table() { return readings_; }
  MemoryTable& signals_table() { return *signals_; }

 private:
  template <typename T>
  static std::vector<double> TimesOf(const std::vector<T>& all) {
    return all.empty() ? std::vector<double>{} : all.front().series.times_s;
  }
  template <typename T>
  static std::vector<std::vector<float>> ValuesOf(const std::vector<T>& all) {
    std::vector<std::vector<float>> out;
    for (const T& one : all) out.push_back(one.series.values);
    return out;
  }

  core::ExperimentInfo info_;
  std::vector<core::Sensor> sensors_;
  std::vector<std::string> names_;
  MemoryTable readings_;
  std::optional<MemoryTable> signals_;
};

// MakeExperiment with every sensor on one time column, and the signal on the sensors' times
// (`signals_share`) or on its own.
core::Experiment SharedTimes(const std::string& name, std::size_t sensors, std::size_t samples, bool signals_share) {
  core::Experiment e = MakeExperiment(name, sensors, samples);
  for (core::Sensor& s : e.sensors) s.series.times_s = e.sensors.back().series.times_s;
  core::Signal& hrr = e.signals.front();
  if (signals_share) {
    hrr.series.times_s = e.sensors.front().series.times_s;
    hrr.series.values.assign(samples, 12.5f);
    hrr.series.values.front() = std::numeric_limits<float>::quiet_NaN();
  }
  return e;
}

class ImportFromTest : public testing::StoreTest {
 protected:
  // The dump of a fresh database holding `e`, stored by Import, with the times of day zeroed.
  std::string DumpOfImport(const core::Experiment& e) {
    const std::filesystem::path file = dir_.path() / ("import-" + e.info.name + ".db");
    {
      auto store = ExperimentStore::Open(file);
      EXPECT_TRUE(store.ok()) << store.status().ToString();
      if (!store.ok()) return {};
      Status st = (*store)->Import(e);
      EXPECT_TRUE(st.ok()) << st.ToString();
    }
    return TimelessDump(file);
  }
  static std::string TimelessDump(const std::filesystem::path& file) {
    ExecRaw(file, "UPDATE experiments SET imported_at = 0; UPDATE schema_version SET applied_at = 0");
    return Dump(file);
  }
  // Streams `e` into db_file() (a fresh store) and returns its timeless dump.
  std::string DumpOfImportFrom(const core::Experiment& e) {
    {
      auto store = OpenStore();
      if (store == nullptr) return {};
      MemorySource source(e);
      auto imported = store->ImportFrom(source, IfExists::kRefuse);
      EXPECT_TRUE(imported.ok()) << imported.status().ToString();
      auto loaded = store->Load(e.info.name);  // checks every checksum as well
      EXPECT_TRUE(loaded.ok()) << loaded.status().ToString();
      if (loaded.ok()) testing::ExpectSameExperiment(e, *loaded);
    }
    return TimelessDump(db_file());
  }
};

TEST_F(ImportFromTest, StoresWhatImportStoresWhenSignalsShareTheSensorsTimes) {
  const core::Experiment e = SharedTimes("shared", 6, 40, /*signals_share=*/true);
  const std::string streamed = DumpOfImportFrom(e);
  EXPECT_EQ(streamed, DumpOfImport(e));
  EXPECT_EQ(testing::QueryText(db_file(), "SELECT COUNT(*) FROM timebases"), "1");
}

TEST_F(ImportFromTest, StoresWhatImportStoresWhenSignalsHaveTimesOfTheirOwn) {
  const core::Experiment e = SharedTimes("own-times", 6, 40, /*signals_share=*/false);
  const std::string streamed = DumpOfImportFrom(e);
  EXPECT_EQ(streamed, DumpOfImport(e));
  EXPECT_EQ(testing::QueryText(db_file(), "SELECT COUNT(*) FROM timebases"), "2");
}

TEST_F(ImportFromTest, StoresWhatImportStoresOverManyBatches) {
  // 2,000 series of 2,500 rows: about a thousand rows a batch, so three batches per reading.
  const core::Experiment e = SharedTimes("many-batches", 2000, 2500, /*signals_share=*/true);
  const std::string streamed = DumpOfImportFrom(e);
  EXPECT_EQ(streamed, DumpOfImport(e));
}

TEST_F(ImportFromTest, StoresAnExperimentWithoutSamplesOrSignals) {
  core::Experiment e = SharedTimes("empty", 3, 0, /*signals_share=*/false);
  e.signals.clear();
  const std::string streamed = DumpOfImportFrom(e);
  EXPECT_EQ(streamed, DumpOfImport(e));
  e.sensors.clear();
  auto store = OpenStore();
  ASSERT_NE(store, nullptr);
  e.info.name = "no-sensors";
  MemorySource source(e);
  auto imported = store->ImportFrom(source, IfExists::kRefuse);
  ASSERT_TRUE(imported.ok()) << imported.status().ToString();
  EXPECT_EQ(imported->sensor_count, 0u);
  EXPECT_EQ(imported->start_time_s, 0.0);
}

TEST_F(ImportFromTest, ReportsWhatItStored) {
  const core::Experiment e = SharedTimes("figures", 5, 30, /*signals_share=*/false);
  auto store = OpenStore();
  ASSERT_NE(store, nullptr);
  MemorySource source(e);
  auto imported = store->ImportFrom(source, IfExists::kRefuse);
  ASSERT_TRUE(imported.ok()) << imported.status().ToString();
  EXPECT_EQ(imported->name, "figures");
  EXPECT_EQ(imported->sensor_count, 5u);
  EXPECT_EQ(imported->sample_count, 150u);
  EXPECT_EQ(imported->start_time_s, e.sensors.front().series.times_s.front());
  EXPECT_EQ(imported->end_time_s, e.sensors.front().series.times_s.back());
  EXPECT_FALSE(imported->replaced);
  EXPECT_EQ(source.readings_table().readings(), 2);  // once to check, once to write
}

class ImportFromFailureTest : public testing::ExistingExperimentTest {
 protected:
  void ExpectUnchanged() {
    EXPECT_EQ(Dump(db_file()), before_);
    EXPECT_TRUE(store_->Load("existing").ok());
  }
};

TEST_F(ImportFromFailureTest, ASourceErrorInTheFirstReadingIsReturnedAndNothingChanges) {
  MemorySource source(SharedTimes("bad-first", 4, 50, true));
  source.readings_table().FailAt(1, 17);
  auto imported = store_->ImportFrom(source, IfExists::kRefuse);
  EXPECT_EQ(imported.status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(imported.status().message(), "memory table: bad row 17");
  ExpectUnchanged();
}

TEST_F(ImportFromFailureTest, ASourceErrorWhileWritingRollsBackEverything) {
  MemorySource source(SharedTimes("bad-second", 4, 50, true));
  // Readings of the signals: 1 checks them, 2 compares their times with the sensors', 3 writes them.
  source.signals_table().FailAt(3, 49);  // the very last row written
  auto imported = store_->ImportFrom(source, IfExists::kRefuse);
  EXPECT_EQ(imported.status().message(), "memory table: bad row 49");
  ExpectUnchanged();
}

TEST_F(ImportFromFailureTest, RowsThatChangeBetweenTheReadingsAreRefused) {
  MemorySource source(SharedTimes("changing", 4, 50, false));
  source.readings_table().AlterOn(2);
  auto imported = store_->ImportFrom(source, IfExists::kRefuse);
  EXPECT_EQ(imported.status().code(), StatusCode::kIoError);
  EXPECT_NE(imported.status().message().find("differ from those read the first time"), std::string::npos)
      << imported.status().message();
  ExpectUnchanged();
}

TEST_F(ImportFromFailureTest, ATakenNameIsRefusedOnceTheSourceIsChecked) {
  core::Experiment again = SharedTimes("existing", 3, 10, true);
  MemorySource bad(again);
  bad.readings_table().FailAt(1, 4);
  EXPECT_EQ(store_->ImportFrom(bad, IfExists::kRefuse).status().message(), "memory table: bad row 4");
  MemorySource good(again);
  auto imported = store_->ImportFrom(good, IfExists::kRefuse);
  EXPECT_EQ(imported.status().code(), StatusCode::kAlreadyExists);
  EXPECT_EQ(imported.status().message(), "experiment 'existing' already exists");
  ExpectUnchanged();
}

TEST_F(ImportFromFailureTest, ASchemaRuleBrokenMidwayRollsBackEverything) {
  core::Experiment e = SharedTimes("nan-position", 10, 20, true);
  e.sensors[5].position.y = std::numeric_limits<double>::quiet_NaN();
  MemorySource source(e);
  auto imported = store_->ImportFrom(source, IfExists::kRefuse);
  EXPECT_EQ(imported.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(imported.status().message().find("sensor 'S5'"), std::string::npos) << imported.status().message();
  ExpectUnchanged();
}

TEST_F(ImportFromFailureTest, ReplaceStoresTheNewExperimentInPlaceOfTheOld) {
  core::Experiment e = SharedTimes("existing", 3, 10, true);
  e.info.title = "the new one";
  MemorySource source(e);
  auto imported = store_->ImportFrom(source, IfExists::kReplace);
  ASSERT_TRUE(imported.ok()) << imported.status().ToString();
  EXPECT_TRUE(imported->replaced);
  auto loaded = store_->Load("existing");
  ASSERT_TRUE(loaded.ok()) << loaded.status().ToString();
  testing::ExpectSameExperiment(e, *loaded);
  EXPECT_EQ(testing::QueryText(db_file(), "SELECT COUNT(*) FROM sensors"), "3");
}

TEST_F(ImportFromFailureTest, AFailedReplaceKeepsTheOldExperimentWhole) {
  MemorySource source(SharedTimes("existing", 3, 10, true));
  source.readings_table().FailAt(2, 9);
  EXPECT_FALSE(store_->ImportFrom(source, IfExists::kReplace).ok());
  ExpectUnchanged();
}

}  // namespace
}  // namespace ts::store
