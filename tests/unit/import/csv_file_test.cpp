// CsvFile, the CSV reader that reads a file in pieces: record for record what ParseCsv makes of the
// whole text (cells, lines, a last line cut short, the open-quote error), wherever the reads split
// the file: tiny reads put a boundary inside every field, quote and line end.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "csv.h"
#include "csv_file.h"
#include "test_files.h"

namespace ts::import {
namespace {

namespace fs = std::filesystem;

// Every record of `path` through CsvFile with reads of `read_bytes`, or the error.
Result<std::vector<CsvRecord>> ReadInPieces(const fs::path& path, std::size_t read_bytes) {
  auto file = CsvFile::Open(path, read_bytes);
  if (!file.ok()) return file.status();
  std::vector<CsvRecord> records;
  CsvRecordView view;
  for (;;) {
    Result<bool> more = (*file)->Next(view);
    if (!more.ok()) return more.status();
    if (!*more) return records;
    records.push_back({view.line, {view.cells.begin(), view.cells.end()}, view.ends_file_mid_line});
  }
}

std::string Show(const std::vector<CsvRecord>& records) {
  std::string out;
  for (const CsvRecord& r : records) {
    out += std::to_string(r.line) + (r.ends_file_mid_line ? "$" : "") + ":";
    for (const std::string& c : r.cells) out += "[" + c + "]";
    out += "\n";
  }
  return out;
}

class CsvFileTest : public ::testing::Test {
 protected:
  // Expects CsvFile to read `text` as ParseCsv does, with reads of 1 to 9 bytes and the default.
  void ExpectSameAsParseCsv(const std::string& text) {
    const fs::path path = tmp_.path() / "t.csv";
    testing::WriteAll(path, text);
    Result<std::vector<CsvRecord>> whole = ParseCsv(text, path);
    for (std::size_t read : {1, 2, 3, 4, 5, 6, 7, 8, 9, 1 << 20}) {
      Result<std::vector<CsvRecord>> pieces = ReadInPieces(path, read);
      ASSERT_EQ(whole.ok(), pieces.ok()) << "reads of " << read << ": " << pieces.status().ToString();
      if (!whole.ok()) {
        EXPECT_EQ(pieces.status().message(), whole.status().message()) << "reads of " << read;
        continue;
      }
      EXPECT_EQ(Show(*pieces), Show(*whole)) << "reads of " << read << " bytes of " << ::testing::PrintToString(text);
    }
  }

  testing::TempDir tmp_;
};

TEST_F(CsvFileTest, ReadsPlainRowsAsParseCsv) { ExpectSameAsParseCsv("time_s,a,b\n0,1.5,2\n1,,NaN\n2,3,4\n"); }

TEST_F(CsvFileTest, ReadsEveryLineEndAndAByteOrderMarkAsParseCsv) {
  ExpectSameAsParseCsv("\xEF\xBB\xBFtime_s,a\r\n0,1\r\n1,2\r2,3\n3,4\r");
  ExpectSameAsParseCsv("\xEF\xBB");  // half a mark is text
}

TEST_F(CsvFileTest, ReadsQuotedFieldsAsParseCsv) {
  ExpectSameAsParseCsv("\"time_s\",\"a,b\",\"say \"\"hi\"\"\"\n0,\"multi\nline\r\ncell\",\"\"\n\"x\"tail,a\"b,\"\"\"\"\n");
}

TEST_F(CsvFileTest, ReadsBlankLinesAndALastLineCutShortAsParseCsv) {
  ExpectSameAsParseCsv("a,b\n\n,\n1,2");
  ExpectSameAsParseCsv("a,b\n1,");
  ExpectSameAsParseCsv("");
  ExpectSameAsParseCsv("\n\n");
}

TEST_F(CsvFileTest, ReportsAQuoteLeftOpenAsParseCsv) {
  ExpectSameAsParseCsv("a,b\n1,\"open\n2,3\n");
  ExpectSameAsParseCsv("a,\"\"\"");
}

TEST_F(CsvFileTest, ReadsTheSampleReadingsAsParseCsv) {
  ExpectSameAsParseCsv(testing::ReadAll(fs::path(TS_SAMPLES_DIR) / "memorial-615b" / "readings.csv"));
}

TEST_F(CsvFileTest, GoesBackToTheFirstRecord) {
  const fs::path path = tmp_.path() / "t.csv";
  testing::WriteAll(path, "\xEF\xBB\xBFh\n1\n2\n");
  auto file = CsvFile::Open(path, 2);
  ASSERT_TRUE(file.ok()) << file.status().ToString();
  CsvRecordView view;
  for (int pass = 0; pass < 2; ++pass) {
    ASSERT_TRUE(*(*file)->Next(view));
    EXPECT_EQ(view.line, 1u);
    EXPECT_EQ(view.cells.at(0), "h");
    ASSERT_TRUE(*(*file)->Next(view));
    EXPECT_EQ(view.cells.at(0), "1");
    ASSERT_TRUE((*file)->Rewind().ok());
  }
}

TEST_F(CsvFileTest, AMissingFileOrAFolderIsRefusedAsReadTextFileDoes) {
  auto missing = CsvFile::Open(tmp_.path() / "none.csv");
  EXPECT_EQ(missing.status().code(), StatusCode::kNotFound);
  EXPECT_EQ(missing.status().message(), (tmp_.path() / "none.csv").string() + ": file not found");
  EXPECT_EQ(CsvFile::Open(tmp_.path()).status().code(), StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace ts::import
