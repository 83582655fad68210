// The pieces `ingest` and `replay` share (live_commands.h has the commands): their options read
// once, sending a table's queued rows in batches, and the progress lines. Internal to the CLI.
#pragma once

#include <chrono>
#include <cstddef>
#include <optional>
#include <ostream>
#include <vector>

#include "arguments.h"
#include "live_link.h"
#include "table_feed.h"
#include "ts/status.h"

namespace ts::cli {

struct FeedOptions {
  std::size_t batch_rows = 500;         // --batch-rows
  std::chrono::milliseconds poll{250};  // --poll-ms (ingest)
};

// --batch-rows and --poll-ms, or a user error naming the option.
Result<FeedOptions> FeedOptionsFrom(const Arguments& args);
// --OPTION as a number from `lo` to `hi`, `fallback` when not given.
Result<double> NumberOption(const Arguments& args, const std::string& option, double lo, double hi, double fallback);

// Sends `feed`'s queued rows in batches of at most `rows` (and of at most a million values): all
// of them, or with `full_only` only while a full batch is queued. The server's refusal as it came.
Status SendQueued(LiveLink& link, TableFeed& feed, std::size_t rows, bool full_only);

// One progress line per table that moved, at most once a second unless `now` is forced.
class ProgressLines {
 public:
  explicit ProgressLines(std::ostream& out) : out_(out) {}
  void Report(std::vector<TableFeed*> feeds, bool force);

 private:
  std::ostream& out_;
  std::chrono::steady_clock::time_point last_{};
};

// "closed NAME: R reading rows, S signal rows, t = A .. B s, on HOST:PORT".
void PrintClosed(const client::CloseLiveResult& closed, const std::string& where, std::ostream& out);

Status RunIngest(const Arguments& args, LiveLink& link, std::ostream& out);
Status RunReplay(const Arguments& args, LiveLink& link, std::ostream& out);

}  // namespace ts::cli
