#include "live_book.h"

#include <algorithm>

namespace ts::service {
namespace {

// Inserts the rows not held yet into `series` (every series of one table, sharing `times`): a time
// already held is a duplicate the store dropped, with the same values. In order at the end (the
// usual case) each row is a push_back per series; a late row is inserted in place.
void ApplyRows(const store::LiveRows& rows, std::vector<double>& times, const std::vector<core::Series*>& series) {
  const std::size_t width = series.size();
  for (std::size_t r = 0; r < rows.times_s.size(); ++r) {
    const double t = rows.times_s[r];
    const auto at = std::lower_bound(times.begin(), times.end(), t);
    if (at != times.end() && *at == t) continue;
    const auto index = at - times.begin();
    times.insert(at, t);
    for (std::size_t c = 0; c < width; ++c) {
      core::Series& s = *series[c];
      s.times_s.insert(s.times_s.begin() + index, t);
      s.values.insert(s.values.begin() + index, rows.values[r * width + c]);
    }
  }
}

}  // namespace

struct LiveBook::Entry {
  ts::Mutex mu;
  // The newest copy handed out, and the rows stored since: a publication copies the one and applies
  // the other, so the book holds the data once (plus a copy while one is made), not a second master.
  ExperimentCache::Entry published GUARDED_BY(mu);
  std::vector<store::LiveRows> pending GUARDED_BY(mu);
  bool gone GUARDED_BY(mu) = false;   // closed, deleted or replaced: no longer the book's
  Clock::time_point published_at GUARDED_BY(mu){};
  Clock::time_point acknowledged_at GUARDED_BY(mu){};
};

LiveBook::LiveBook(store::ExperimentStore& store, ExperimentCache& cache, FieldModelCache& models,
                   std::chrono::milliseconds publish_interval, Published published)
    : store_(store), cache_(cache), models_(models), interval_(publish_interval), published_(std::move(published)) {
  if (interval_.count() > 0) publisher_ = std::thread([this] { RunPublisher(); });
}

LiveBook::~LiveBook() {
  {
    ts::MutexLock lock(mu_);
    stopping_ = true;
  }
  wake_.notify_all();
  if (publisher_.joinable()) publisher_.join();
}

Result<std::shared_ptr<LiveBook::Entry>> LiveBook::Find(const std::string& name) {
  {
    ts::MutexLock lock(mu_);
    if (auto it = entries_.find(name); it != entries_.end()) return it->second;
  }
  auto live = store_.Live(name);
  if (!live.ok()) return live.status();
  if (!live->live)
    return Status::InvalidArgument("experiment '" + name + "' is not live: it was imported or closed", "experiment");
  auto loaded = store_.Load(name);
  if (!loaded.ok()) return loaded.status();
  auto entry = std::make_shared<Entry>();
  {
    ts::MutexLock hold(entry->mu);
    entry->published = std::make_shared<const core::Experiment>(std::move(loaded).value());
  }
  ts::MutexLock lock(mu_);
  // Another caller may have made it meanwhile: theirs stands (appends go through it, under its lock).
  return entries_.try_emplace(name, std::move(entry)).first->second;
}

Result<store::LiveAppended> LiveBook::Append(const std::string& name, const store::LiveRows& rows) {
  auto found = Find(name);
  if (!found.ok()) return found.status();
  Entry& entry = **found;
  ts::MutexLock lock(entry.mu);
  if (entry.gone) return Status::NotFound("experiment '" + name + "' is no longer live", "experiment");
  auto appended = store_.AppendLive(name, rows);
  if (!appended.ok()) return appended.status();
  // Stored: from here on the rows are the experiment's, whatever happens to this process.
  entry.acknowledged_at = Clock::now();
  if (appended->appended == 0) return appended;
  entry.pending.push_back(rows);
  if (Clock::now() - entry.published_at >= interval_) PublishLocked(name, entry);
  return appended;
}

void LiveBook::PublishLocked(const std::string& name, Entry& entry) {
  entry.mu.AssertHeld();
  auto grown = std::make_shared<core::Experiment>(*entry.published);
  std::vector<double> reading_times, signal_times;
  if (!grown->sensors.empty()) reading_times = grown->sensors[0].series.times_s;
  if (!grown->signals.empty()) signal_times = grown->signals[0].series.times_s;
  for (const store::LiveRows& rows : entry.pending) {
    std::vector<core::Series*> series;
    if (rows.table == store::LiveTable::kReadings) {
      for (core::Sensor& s : grown->sensors) series.push_back(&s.series);
      ApplyRows(rows, reading_times, series);
    } else {
      for (core::Signal& s : grown->signals) series.push_back(&s.series);
      ApplyRows(rows, signal_times, series);
    }
  }
  entry.pending.clear();
  entry.published = grown;
  cache_.Put(name, entry.published);
  models_.Erase(name);
  entry.published_at = Clock::now();
  if (published_) published_(name, LivePublication{true, entry.published, entry.acknowledged_at});
}

Result<LiveClosed> LiveBook::Close(const std::string& name) {
  auto found = Find(name);
  if (!found.ok()) {
    // Not live (or unknown): the store's own refusal says which.
    auto refused = store_.CloseLive(name);
    if (!refused.ok()) return refused.status();
    return found.status();
  }
  Entry& entry = **found;
  ts::MutexLock lock(entry.mu);
  if (entry.gone) return Status::NotFound("experiment '" + name + "' is no longer live", "experiment");
  if (!entry.pending.empty()) PublishLocked(name, entry);
  auto closed = store_.CloseLive(name);
  if (!closed.ok()) return closed.status();
  entry.gone = true;
  {
    ts::MutexLock book(mu_);
    entries_.erase(name);
  }
  cache_.Erase(name);
  models_.Erase(name);
  if (published_) {
    auto last = cache_.Get(name);  // the closed experiment, as the store now holds it
    published_(name, LivePublication{false, last.ok() ? *last : nullptr, entry.acknowledged_at});
  }
  const core::Experiment& last = *entry.published;
  return LiveClosed{std::move(closed).value(),
                    last.sensors.empty() ? 0 : static_cast<std::int64_t>(last.sensors[0].series.times_s.size()),
                    last.signals.empty() ? 0 : static_cast<std::int64_t>(last.signals[0].series.times_s.size())};
}

void LiveBook::Forget(const std::string& name) {
  std::shared_ptr<Entry> entry;
  {
    ts::MutexLock lock(mu_);
    auto it = entries_.find(name);
    if (it == entries_.end()) return;
    entry = it->second;
    entries_.erase(it);
  }
  ts::MutexLock lock(entry->mu);
  entry->gone = true;
}

Result<std::vector<std::string>> LiveBook::Columns(const std::string& name, store::LiveTable table) {
  auto found = Find(name);
  if (!found.ok()) return found.status();
  Entry& entry = **found;
  ts::MutexLock lock(entry.mu);
  std::vector<std::string> out;
  if (table == store::LiveTable::kReadings) {
    for (const core::Sensor& s : entry.published->sensors) out.push_back(s.id);
  } else {
    for (const core::Signal& s : entry.published->signals) out.push_back(s.name);
  }
  return out;
}

void LiveBook::RunPublisher() {
  ts::MutexLock lock(mu_);
  while (!stopping_) {
    wake_.wait_for(lock, interval_);
    if (stopping_) break;
    std::vector<std::pair<std::string, std::shared_ptr<Entry>>> entries(entries_.begin(), entries_.end());
    lock.unlock();
    for (auto& [name, entry] : entries) {
      ts::MutexLock hold(entry->mu);
      if (!entry->gone && !entry->pending.empty() && Clock::now() - entry->published_at >= interval_)
        PublishLocked(name, *entry);
    }
    lock.lock();
  }
}

}  // namespace ts::service
