// The feeders' pieces without a server: a table line read as the importer reads it (same bits,
// same error words), a followed file handing out only complete lines, batches of consecutive lines,
// the rows a resume skips, and experiment.toml renamed.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "file_follower.h"
#include "live_bundle.h"
#include "live_csv.h"
#include "table_feed.h"
#include "ts/testing/temp_dir.h"

namespace ts::cli {
namespace {

TableReader Reader(std::string_view header = "time_s,TC_1,TC_2") {
  auto reader = TableReader::FromHeader("readings.csv", header);
  EXPECT_TRUE(reader.ok()) << reader.status().ToString();
  return *reader;
}

TEST(TableReaderTest, ReadsNumbersAndMissingCellsAsTheImporterDoes) {
  const TableReader reader = Reader("\xEF\xBB\xBFtime_s,\"TC_1\",TC_2\r");
  EXPECT_EQ(reader.columns(), (std::vector<std::string>{"TC_1", "TC_2"}));
  auto row = reader.Row(" +2.5 , 0.1,\r", 7);
  ASSERT_TRUE(row.ok()) << row.status().ToString();
  EXPECT_EQ(row->line, 7);
  EXPECT_EQ(row->time_s, 2.5);
  EXPECT_EQ(row->values[0], 0.1f);  // rounded once, from the decimal text
  EXPECT_TRUE(std::isnan(row->values[1]));
  auto nan = reader.Row("3,NaN,2.0E+001", 8);
  ASSERT_TRUE(nan.ok());
  EXPECT_TRUE(std::isnan(nan->values[0]));
  EXPECT_EQ(nan->values[1], 20.0f);
}

TEST(TableReaderTest, BadCellsNameTheFileLineAndColumn) {
  const TableReader reader = Reader();
  EXPECT_EQ(reader.Row("1,abc,2", 6).status().message(), "readings.csv:6: column TC_1: 'abc' is not a number");
  EXPECT_EQ(reader.Row("1,2,inf", 6).status().message(), "readings.csv:6: column TC_2: 'inf' is not a number");
  EXPECT_EQ(reader.Row("1,2,1e39", 6).status().message(), "readings.csv:6: column TC_2: '1e39' is not a number");
  EXPECT_EQ(reader.Row("x,1,2", 3).status().message(), "readings.csv:3: column time_s: 'x' is not a number");
  EXPECT_EQ(reader.Row("1,2", 4).status().message(), "readings.csv:4: 2 cells, header has 3");
  EXPECT_EQ(reader.Row("", 5).status().message(), "readings.csv:5: blank line");
}

TEST(TableReaderTest, RefusesAHeaderWithoutTimeFirstOrWithARepeatedColumn) {
  EXPECT_EQ(TableReader::FromHeader("r.csv", "t,TC_1").status().message(),
            "r.csv:1: the first column must be time_s, not 't'");
  EXPECT_EQ(TableReader::FromHeader("r.csv", "time_s,TC_1,TC_1").status().message(),
            "r.csv:1: column TC_1 appears twice");
}

TEST(FileFollowerTest, HandsOutCompleteLinesOnlyAsTheFileGrows) {
  ts::testing::TempDir dir("follower");
  const auto path = dir.path() / "readings.csv";
  std::ofstream out(path, std::ios::binary);
  out << "time_s,TC_1\n0,1\n1,2" << std::flush;
  auto follower = FileFollower::Open(path);
  ASSERT_TRUE(follower.ok()) << follower.status().ToString();
  auto first = follower->Read(100);
  ASSERT_TRUE(first.ok());
  ASSERT_EQ(first->size(), 2u);  // the partial "1,2" waits
  EXPECT_EQ((*first)[1].number, 2);
  EXPECT_EQ((*first)[1].text, "0,1");
  EXPECT_TRUE(follower->Read(100)->empty());
  out << ".5\n2,3\n" << std::flush;
  auto second = follower->Read(1);
  ASSERT_EQ(second->size(), 1u);
  EXPECT_EQ((*second)[0].number, 3);
  EXPECT_EQ((*second)[0].text, "1,2.5");
  auto third = follower->Read(100);
  ASSERT_EQ(third->size(), 1u);
  EXPECT_EQ((*third)[0].text, "2,3");
  out << "3,4" << std::flush;
  EXPECT_TRUE(follower->Read(100)->empty());
  auto last = follower->Finish();
  ASSERT_EQ(last.size(), 1u);
  EXPECT_EQ(last[0].number, 5);
  EXPECT_EQ(last[0].text, "3,4");
}

TEST(FileFollowerTest, AFileThatShrinksIsAnError) {
  ts::testing::TempDir dir("follower-shrink");
  const auto path = dir.path() / "readings.csv";
  std::ofstream(path) << "time_s,TC_1\n0,1\n";
  auto follower = FileFollower::Open(path);
  ASSERT_TRUE(follower->Read(100).ok());
  std::ofstream(path, std::ios::trunc) << "time_s\n";
  auto read = follower->Read(100);
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.status().message().find("shrank"), std::string::npos) << read.status().message();
  EXPECT_EQ(FileFollower::Open(dir.path() / "none.csv").status().code(), StatusCode::kNotFound);
}

TEST(TableFeedTest, BatchesAreConsecutiveLinesAndAResumeSkipsStoredRows) {
  TableFeed feed("exp", client::LiveTable::kReadings, Reader());
  feed.SkipBefore(1.0);
  ASSERT_TRUE(feed.Add("0,1,2", 2).ok());  // stored for certain: skipped
  ASSERT_TRUE(feed.Add("1,3,4", 3).ok());
  ASSERT_TRUE(feed.Add("2,5,6", 4).ok());
  ASSERT_TRUE(feed.Add("3,7,8", 6).ok());  // a line apart: the next batch
  EXPECT_EQ(feed.pending(), 3u);
  const client::AppendRowsRequest batch = feed.NextBatch(10);
  EXPECT_EQ(batch.experiment, "exp");
  EXPECT_EQ(batch.source, "readings.csv");
  EXPECT_EQ(batch.first_line, 3);
  EXPECT_EQ(batch.times_s, (std::vector<double>{1, 2}));
  EXPECT_EQ(batch.values, (std::vector<float>{3, 4, 5, 6}));
  EXPECT_EQ(batch.columns, (std::vector<std::string>{"TC_1", "TC_2"}));
  feed.Acknowledged(2, {1, 1, 2.0, 2});
  EXPECT_EQ(feed.pending(), 1u);
  EXPECT_EQ(feed.NextBatch(10).first_line, 6);
  EXPECT_EQ(
      feed.Progress(),
      "readings.csv: 2 rows sent (1 appended, 1 duplicates), 1 skipped as stored; stored up to t = 2.0 s (2 rows)");
}

TEST(LiveBundleTest, RenamesTheTopLevelNameOnly) {
  EXPECT_EQ(RenamedToml("format = \"x\"\nname = \"old\"\n[tunnel]\nname = \"keep\"\n", "new \"one\""),
            "format = \"x\"\nname = \"new \\\"one\\\"\"\n[tunnel]\nname = \"keep\"\n");
  EXPECT_EQ(RenamedToml("title = \"t\"\n", "n"), "name = \"n\"\ntitle = \"t\"\n");
}

TEST(LiveBundleTest, TakesTheSignalNamesFromSignalsCsv) {
  ts::testing::TempDir dir("live-bundle");
  std::ofstream(dir.path() / "experiment.toml") << "name = \"a\"\n";
  std::ofstream(dir.path() / "sensors.csv") << "id,kind\n";
  std::ofstream(dir.path() / "signals.csv") << "time_s,hrr_kw,fan_m3_s\n0,1,2\n";
  auto request = LiveRequestFromBundle(dir.path(), std::string("b"), 30);
  ASSERT_TRUE(request.ok()) << request.status().ToString();
  EXPECT_EQ(request->experiment_toml, "name = \"b\"\n");
  EXPECT_EQ(request->signals, (std::vector<std::string>{"hrr_kw", "fan_m3_s"}));
  EXPECT_EQ(request->late_window_s, 30);
  EXPECT_EQ(LiveRequestFromBundle(dir.path() / "none", std::nullopt, 0).status().code(), StatusCode::kNotFound);
}

}  // namespace
}  // namespace ts::cli
