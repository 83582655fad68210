// `ingest NAME --follow readings.csv [--signals signals.csv]`: tails the files a data logger keeps
// writing and sends each new line as a row of the live experiment NAME. On start it asks the server
// what it has stored (GetMetadata's LiveState) and skips the rows older than the newest stored row
// less the late window: those are stored for certain (batches go in file order and are all or
// nothing), and the rest are sent again, the server dropping the ones it has. So a feeder killed
// and restarted on the same files leaves no gap and no duplicate.
#include <limits>
#include <optional>
#include <thread>

#include "file_follower.h"
#include "live_feeders.h"
#include "text_format.h"

namespace ts::cli {
namespace {

using Clock = std::chrono::steady_clock;

struct FollowedTable {
  FileFollower file;
  client::LiveTable table;
  double skip_before_s;
  std::optional<TableFeed> feed;  // once the header has been read
};

// One line of a followed file: the header first, then rows.
Status Take(FollowedTable& t, const std::string& experiment, const FileLine& line) {
  if (t.feed) return t.feed->Add(line.text, line.number);
  auto reader = TableReader::FromHeader(t.file.path().string(), line.text);
  if (!reader.ok()) return reader.status();
  t.feed.emplace(experiment, t.table, std::move(reader).value());
  t.feed->SkipBefore(t.skip_before_s);
  return Status::Ok();
}

// What the file gained since the last pull, full batches sent; whether there was anything.
Result<bool> Pull(FollowedTable& t, const std::string& experiment, LiveLink& link, const FeedOptions& options) {
  auto lines = t.file.Read(options.batch_rows);
  if (!lines.ok()) return lines.status();
  for (const FileLine& line : *lines) {
    if (Status s = Take(t, experiment, line); !s.ok()) {
      // The rows before the bad line are good: they go, then the feeder stops on it.
      if (t.feed) {
        if (Status sent = SendQueued(link, *t.feed, options.batch_rows, false); !sent.ok()) return sent;
      }
      return s;
    }
  }
  if (t.feed) {
    if (Status s = SendQueued(link, *t.feed, options.batch_rows, true); !s.ok()) return s;
  }
  return !lines->empty();
}

// The skip threshold for a table the server holds `rows` of, up to `until_s`.
double SkipBefore(std::int64_t rows, double until_s, double late_window_s) {
  return rows > 0 ? until_s - late_window_s : -std::numeric_limits<double>::infinity();
}

Result<FollowedTable> Follow(const std::string& path, client::LiveTable table, double skip_before_s) {
  auto file = FileFollower::Open(path);
  if (!file.ok()) return file.status();
  return FollowedTable{std::move(file).value(), table, skip_before_s, std::nullopt};
}

}  // namespace

Status RunIngest(const Arguments& args, LiveLink& link, std::ostream& out) {
  const std::string& name = args.positional.at(0);
  const auto follow = args.options.find("follow");
  if (follow == args.options.end()) return Status::InvalidArgument("ingest needs --follow readings.csv");
  auto options = FeedOptionsFrom(args);
  if (!options.ok()) return options.status();
  const bool close_at_end = args.flags.count("close-at-end") > 0;
  std::optional<Clock::duration> idle_close;
  if (args.options.count("idle-close")) {
    auto idle = NumberOption(args, "idle-close", 0, 1e9, 0);
    if (!idle.ok()) return idle.status();
    idle_close = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(*idle));
  }

  auto metadata = link.Metadata(name);
  if (!metadata.ok()) return metadata.status();
  if (!metadata->live) {
    return Status::InvalidArgument("experiment '" + name +
                                   "' is not live (closed, or imported as a bundle): nothing to ingest into "
                                   "(live-create makes a live experiment)");
  }
  const client::LiveState& stored = *metadata->live;
  std::vector<FollowedTable> tables;
  auto readings = Follow(follow->second, client::LiveTable::kReadings,
                         SkipBefore(stored.readings_rows, stored.readings_until_s, stored.late_window_s));
  if (!readings.ok()) return readings.status();
  tables.push_back(std::move(readings).value());
  if (auto signals_path = args.options.find("signals"); signals_path != args.options.end()) {
    auto signals = Follow(signals_path->second, client::LiveTable::kSignals,
                          SkipBefore(stored.signals_rows, stored.signals_until_s, stored.late_window_s));
    if (!signals.ok()) return signals.status();
    tables.push_back(std::move(signals).value());
  }
  if (stored.readings_rows > 0 || stored.signals_rows > 0) {
    out << "resuming " << name << ": readings stored up to t = " << Fixed(stored.readings_until_s, 1) << " s ("
        << stored.readings_rows << " rows), signals up to t = " << Fixed(stored.signals_until_s, 1) << " s ("
        << stored.signals_rows << " rows); the rows of the last " << Fixed(stored.late_window_s, 1)
        << " s are sent again (the server drops those it has)\n"
        << std::flush;
  }

  ProgressLines progress(out);
  auto feeds = [&] {
    std::vector<TableFeed*> f;
    for (auto& t : tables) f.push_back(t.feed ? &*t.feed : nullptr);
    return f;
  };
  Clock::time_point last_line = Clock::now();
  while (true) {
    bool got = false;
    for (auto& t : tables) {
      auto pulled = Pull(t, name, link, *options);
      if (!pulled.ok()) return pulled.status();
      got = got || *pulled;
    }
    if (got) {
      last_line = Clock::now();
      progress.Report(feeds(), false);
      continue;
    }
    // Nothing new: what is queued goes now, so a row waits at most one poll.
    for (auto& t : tables) {
      if (!t.feed) continue;
      if (Status s = SendQueued(link, *t.feed, options->batch_rows, false); !s.ok()) return s;
    }
    progress.Report(feeds(), false);
    if (close_at_end || (idle_close && Clock::now() - last_line >= *idle_close)) break;
    std::this_thread::sleep_for(options->poll);
  }

  // The writer is done: a last line without its line end is the last row.
  for (auto& t : tables) {
    for (const FileLine& line : t.file.Finish()) {
      if (Status s = Take(t, name, line); !s.ok()) {
        if (t.feed) {
          if (Status sent = SendQueued(link, *t.feed, options->batch_rows, false); !sent.ok()) return sent;
        }
        return s;
      }
    }
    if (!t.feed) return Status::InvalidArgument(t.file.path().string() + ": the file has no header line");
    if (Status s = SendQueued(link, *t.feed, options->batch_rows, false); !s.ok()) return s;
  }
  progress.Report(feeds(), true);
  auto closed = link.Close(name);
  if (!closed.ok()) return closed.status();
  PrintClosed(*closed, "on " + link.source().server().text, out);
  return Status::Ok();
}

}  // namespace ts::cli
