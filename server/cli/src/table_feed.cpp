#include "table_feed.h"

#include "text_format.h"

namespace ts::cli {

Status TableFeed::Add(std::string_view text, std::int64_t line) {
  auto row = reader_.Row(text, line);
  if (!row.ok()) return row.status();
  Add(std::move(row).value());
  return Status::Ok();
}

void TableFeed::Add(TableRow row) {
  if (row.time_s < skip_before_s_) {
    ++skipped_;
    return;
  }
  pending_.push_back(std::move(row));
}

client::AppendRowsRequest TableFeed::NextBatch(std::size_t max_rows) const {
  client::AppendRowsRequest batch;
  batch.experiment = experiment_;
  batch.table = table_;
  batch.columns = reader_.columns();
  batch.source = reader_.source();
  batch.first_line = pending_.front().line;
  for (std::size_t r = 0; r < pending_.size() && r < max_rows; ++r) {
    const TableRow& row = pending_[r];
    if (row.line != batch.first_line + static_cast<std::int64_t>(r)) break;
    batch.times_s.push_back(row.time_s);
    batch.values.insert(batch.values.end(), row.values.begin(), row.values.end());
  }
  return batch;
}

void TableFeed::Acknowledged(std::size_t rows, const client::AppendRowsResult& result) {
  for (std::size_t r = 0; r < rows && !pending_.empty(); ++r) pending_.pop_front();
  sent_ += static_cast<std::int64_t>(rows);
  appended_ += result.appended;
  duplicates_ += result.duplicates;
  acknowledged_ = true;
  until_s_ = result.until_s;
  stored_rows_ = result.rows;
}

namespace {

std::string Rows(std::int64_t n) { return std::to_string(n) + (n == 1 ? " row" : " rows"); }

}  // namespace

std::string TableFeed::Progress() const {
  std::string text = reader_.source() + ": " + Rows(sent_) + " sent (" + std::to_string(appended_) + " appended, " +
                     std::to_string(duplicates_) + " duplicates)";
  if (skipped_ > 0) text += ", " + std::to_string(skipped_) + " skipped as stored";
  if (acknowledged_) text += "; stored up to t = " + Fixed(until_s_, 1) + " s (" + Rows(stored_rows_) + ")";
  return text;
}

}  // namespace ts::cli
