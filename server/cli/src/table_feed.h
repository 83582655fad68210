// One table of a live experiment (readings or signals) on its way to the server: rows read from its
// file queue up, leave in batches of consecutive lines (so that the server's errors name the right
// line: row r of a batch is line first_line + r), and the server's acknowledgements are counted for
// the progress lines. On a resume the rows the server has surely stored (older than its newest row
// less the late window) are skipped; the rest are sent again and come back as duplicates. Not
// thread-safe.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <limits>
#include <string>

#include "live_csv.h"
#include "ts/client/client.h"

namespace ts::cli {

class TableFeed {
 public:
  TableFeed(std::string experiment, client::LiveTable table, TableReader reader)
      : experiment_(std::move(experiment)), table_(table), reader_(std::move(reader)) {}

  // Rows with a time before `t_s` are not sent (they are stored already).
  void SkipBefore(double t_s) { skip_before_s_ = t_s; }
  // Reads line `line` and queues its row (or skips it). The reader's error for a bad line.
  Status Add(std::string_view text, std::int64_t line);
  void Add(TableRow row);

  std::size_t pending() const { return pending_.size(); }
  // Up to `max_rows` of the queued rows, oldest first, consecutive lines only. REQUIRES: pending().
  client::AppendRowsRequest NextBatch(std::size_t max_rows) const;
  // The server took the batch NextBatch gave (`rows` rows): it leaves the queue.
  void Acknowledged(std::size_t rows, const client::AppendRowsResult& result);

  // "readings.csv: 120 rows sent (118 appended, 2 duplicates); stored up to t = 119.0 s (120 rows)",
  // with "N skipped as stored" after a resume.
  std::string Progress() const;
  // Whether anything happened since the last Progress() was taken with MarkReported().
  bool changed() const { return sent_ != reported_sent_; }
  void MarkReported() { reported_sent_ = sent_; }

  const TableReader& reader() const { return reader_; }
  std::int64_t sent() const { return sent_; }
  std::int64_t duplicates() const { return duplicates_; }

 private:
  std::string experiment_;
  client::LiveTable table_;
  TableReader reader_;
  double skip_before_s_ = -std::numeric_limits<double>::infinity();
  std::deque<TableRow> pending_;
  std::int64_t sent_ = 0, appended_ = 0, duplicates_ = 0, skipped_ = 0, reported_sent_ = 0;
  bool acknowledged_ = false;
  double until_s_ = 0;
  std::int64_t stored_rows_ = 0;
};

}  // namespace ts::cli
