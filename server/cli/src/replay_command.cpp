// `replay BUNDLE_DIR --speed N`: a stored bundle played as if it were being recorded, for demos and
// tests. The live experiment is created from the bundle (renamed with --name), then each row of
// readings.csv and signals.csv at time t is sent at wall time (t - t0) / N after the start (t0: the
// first row of either), in batches of the rows due, and the experiment is closed at the end unless
// --keep-open.
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <thread>

#include "live_bundle.h"
#include "live_feeders.h"
#include "text_format.h"

namespace ts::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct LoadedTable {
  TableReader reader;
  std::vector<TableRow> rows;
};

// A whole table file, every row read (the last one may lack its line end).
Result<LoadedTable> Load(const fs::path& path) {
  auto text = ReadText(path);
  if (!text.ok()) return text.status();
  std::string_view rest = *text;
  std::vector<TableRow> rows;
  std::optional<TableReader> reader;
  for (std::int64_t line = 1; !rest.empty(); ++line) {
    const std::size_t end = rest.find('\n');
    const std::string_view cut = rest.substr(0, end);
    rest = end == std::string_view::npos ? std::string_view() : rest.substr(end + 1);
    if (!reader) {
      auto header = TableReader::FromHeader(path.string(), cut);
      if (!header.ok()) return header.status();
      reader.emplace(std::move(header).value());
      continue;
    }
    auto row = reader->Row(cut, line);
    if (!row.ok()) return row.status();
    rows.push_back(std::move(row).value());
  }
  if (!reader) return Status::InvalidArgument(path.string() + ": the file has no header line");
  return LoadedTable{std::move(*reader), std::move(rows)};
}

struct PlayedTable {
  LoadedTable loaded;
  TableFeed feed;
  std::size_t next = 0;  // the first row not yet queued

  bool done() const { return next >= loaded.rows.size(); }
  double next_time() const { return done() ? std::numeric_limits<double>::infinity() : loaded.rows[next].time_s; }
};

}  // namespace

Status RunReplay(const Arguments& args, LiveLink& link, std::ostream& out) {
  const fs::path dir = args.positional.at(0);
  auto speed = NumberOption(args, "speed", 1e-6, 1e12, 1);
  if (!speed.ok()) return speed.status();
  auto late = NumberOption(args, "late-window", 0, 3600, 0);
  if (!late.ok()) return late.status();
  auto options = FeedOptionsFrom(args);
  if (!options.ok()) return options.status();
  std::optional<std::string> name;
  if (auto it = args.options.find("name"); it != args.options.end()) name = it->second;

  auto request = LiveRequestFromBundle(dir, name, *late);
  if (!request.ok()) return request.status();
  std::vector<std::pair<fs::path, client::LiveTable>> files = {{dir / "readings.csv", client::LiveTable::kReadings}};
  std::error_code ec;
  if (fs::exists(dir / "signals.csv", ec)) files.emplace_back(dir / "signals.csv", client::LiveTable::kSignals);
  std::vector<LoadedTable> loaded;
  for (const auto& [path, table] : files) {
    auto t = Load(path);
    if (!t.ok()) return t.status();
    loaded.push_back(std::move(t).value());
  }

  auto created = link.Create(*request);
  if (!created.ok()) return created.status();
  out << "created live experiment " << created->experiment << ": " << created->sensor_count << " sensors, "
      << request->signals.size() << " signals, rows may arrive " << Fixed(created->late_window_s, 1) << " s late, on "
      << link.source().server().text << "\n"
      << "replaying " << dir.string() << " at " << Fixed(*speed, *speed < 10 ? 1 : 0) << "x\n"
      << std::flush;

  std::vector<PlayedTable> tables;
  for (std::size_t i = 0; i < loaded.size(); ++i) {
    TableReader reader = loaded[i].reader;
    tables.push_back({std::move(loaded[i]), TableFeed(created->experiment, files[i].second, std::move(reader)), 0});
  }
  double t0 = std::numeric_limits<double>::infinity();
  for (const auto& t : tables) t0 = std::min(t0, t.next_time());

  ProgressLines progress(out);
  auto feeds = [&] {
    std::vector<TableFeed*> f;
    for (auto& t : tables) f.push_back(&t.feed);
    return f;
  };
  const Clock::time_point start = Clock::now();
  auto wall_of = [&](double t) {
    return start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>((t - t0) / *speed));
  };
  while (true) {
    double next = std::numeric_limits<double>::infinity();
    for (const auto& t : tables) next = std::min(next, t.next_time());
    if (!std::isfinite(next)) break;
    std::this_thread::sleep_until(wall_of(next));
    // Every row due by now, a batch at most per table and round.
    const Clock::time_point now = Clock::now();
    for (auto& t : tables) {
      for (std::size_t queued = 0; !t.done() && wall_of(t.next_time()) <= now && queued < options->batch_rows;
           ++queued) {
        t.feed.Add(t.loaded.rows[t.next++]);
      }
      if (Status s = SendQueued(link, t.feed, options->batch_rows, false); !s.ok()) return s;
    }
    progress.Report(feeds(), false);
  }
  progress.Report(feeds(), true);
  if (args.flags.count("keep-open")) {
    out << "left " << created->experiment << " live (--keep-open): live-close " << created->experiment << " ends it\n";
    return Status::Ok();
  }
  auto closed = link.Close(created->experiment);
  if (!closed.ok()) return closed.status();
  PrintClosed(*closed, "on " + link.source().server().text, out);
  return Status::Ok();
}

}  // namespace ts::cli
