#include "live_feeders.h"

#include <fmt/format.h>

#include <algorithm>

#include "text_format.h"
#include "ts/cmdline/values.h"

namespace ts::cli {
namespace {

// A batch holds at most this many values (4 MB of floats), however wide the table.
constexpr std::size_t kMaxBatchValues = 1'000'000;

}  // namespace

Result<double> NumberOption(const Arguments& args, const std::string& option, double lo, double hi, double fallback) {
  const auto it = args.options.find(option);
  if (it == args.options.end()) return fallback;
  auto v = NumberArgument(option, it->second);
  if (!v.ok()) return v.status();
  if (*v < lo || *v > hi)
    return Status::InvalidArgument(fmt::format("--{}: {} is out of range ({:g} .. {:g})", option, it->second, lo, hi));
  return *v;
}

Result<FeedOptions> FeedOptionsFrom(const Arguments& args) {
  FeedOptions o;
  if (auto it = args.options.find("batch-rows"); it != args.options.end()) {
    auto v = cmdline::Whole<std::size_t>("a whole number from 1 to 100000", 1, 100'000)(it->second);
    if (!v.ok()) return Status::InvalidArgument("--batch-rows: " + v.status().message());
    o.batch_rows = *v;
  }
  if (auto it = args.options.find("poll-ms"); it != args.options.end()) {
    auto v = cmdline::Whole<int>("a whole number from 10 to 60000", 10, 60'000)(it->second);
    if (!v.ok()) return Status::InvalidArgument("--poll-ms: " + v.status().message());
    o.poll = std::chrono::milliseconds(*v);
  }
  return o;
}

Status SendQueued(LiveLink& link, TableFeed& feed, std::size_t rows, bool full_only) {
  const std::size_t columns = std::max<std::size_t>(1, feed.reader().columns().size());
  rows = std::max<std::size_t>(1, std::min(rows, kMaxBatchValues / columns));
  while (feed.pending() > 0 && (!full_only || feed.pending() >= rows)) {
    const client::AppendRowsRequest batch = feed.NextBatch(rows);
    auto taken = link.Append(batch);
    if (!taken.ok()) return taken.status();
    feed.Acknowledged(batch.times_s.size(), *taken);
  }
  return Status::Ok();
}

void ProgressLines::Report(std::vector<TableFeed*> feeds, bool force) {
  const auto now = std::chrono::steady_clock::now();
  if (!force && now - last_ < std::chrono::seconds(1)) return;
  bool wrote = false;
  for (TableFeed* f : feeds) {
    if (f == nullptr || !f->changed()) continue;
    out_ << f->Progress() << "\n";
    f->MarkReported();
    wrote = true;
  }
  if (wrote) {
    out_ << std::flush;
    last_ = now;
  }
}

void PrintClosed(const client::CloseLiveResult& c, const std::string& where, std::ostream& out) {
  out << "closed " << c.experiment << ": " << c.reading_rows << " reading rows, " << c.signal_rows
      << " signal rows, t = " << Fixed(c.start_time_s, 1) << " .. " << Fixed(c.end_time_s, 1) << " s, " << where
      << "\n";
}

}  // namespace ts::cli
