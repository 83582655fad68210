#include "live_book.h"

#include <malloc.h>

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

// A copy of `e` whose series have room for the `pending` rows: each vector allocated once at its
// final size. A plain copy would be exact and then double at the first row appended, so every copy
// would take twice the data, and the heap would never see the same sizes again to reuse.
std::shared_ptr<core::Experiment> GrownCopy(const core::Experiment& e, const std::vector<store::LiveRows>& pending) {
  std::size_t extra_readings = 0, extra_signals = 0;
  for (const store::LiveRows& rows : pending) {
    (rows.table == store::LiveTable::kReadings ? extra_readings : extra_signals) += rows.times_s.size();
  }
  auto room = [](const core::Series& s, std::size_t extra) {
    core::Series out;
    out.times_s.reserve(s.times_s.size() + extra);
    out.times_s.assign(s.times_s.begin(), s.times_s.end());
    out.values.reserve(s.values.size() + extra);
    out.values.assign(s.values.begin(), s.values.end());
    return out;
  };
  auto grown = std::make_shared<core::Experiment>();
  grown->info = e.info;
  grown->sensors.reserve(e.sensors.size());
  for (const core::Sensor& s : e.sensors) {
    grown->sensors.push_back(core::Sensor{s.id, s.kind, s.quantity, s.position, room(s.series, extra_readings)});
  }
  grown->signals.reserve(e.signals.size());
  for (const core::Signal& s : e.signals) grown->signals.push_back(core::Signal{s.name, room(s.series, extra_signals)});
  return grown;
}

}  // namespace

struct LiveBook::Entry {
  // Held across a whole publication (the copy is made without `mu`): one at a time per experiment.
  ts::Mutex publish_mu;
  ts::Mutex mu;
  // The newest copy handed out, and the rows stored since: a publication copies the one and applies
  // the other, so the book holds the data once (plus a copy while one is made), not a second master.
  ExperimentCache::Entry published GUARDED_BY(mu);
  std::vector<store::LiveRows> pending GUARDED_BY(mu);
  bool gone GUARDED_BY(mu) = false;  // closed, deleted or replaced: no longer the book's
  Clock::time_point published_at GUARDED_BY(mu){};
  Clock::duration publish_cost GUARDED_BY(mu){};  // the last publication's copy
  Clock::time_point acknowledged_at GUARDED_BY(mu){};

  // When the next publication is due: `interval` after the last, or twice the last copy's time if
  // longer, so that copying a long record takes at most a third of a core.
  Clock::time_point DueLocked(std::chrono::milliseconds interval) const REQUIRES(mu) {
    return published_at + std::max<Clock::duration>(interval, 2 * publish_cost);
  }
};

LiveBook::LiveBook(store::ExperimentStore& store, ExperimentCache& cache, FieldModelCache& models,
                   std::chrono::milliseconds publish_interval, Published published)
    : store_(store), cache_(cache), models_(models), interval_(publish_interval), published_(std::move(published)) {
  if (auto list = store_.List(); list.ok()) {
    ts::MutexLock lock(mu_);
    for (const store::ExperimentSummary& e : *list) {
      if (e.live) live_names_.insert(e.name);
    }
  }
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
  {
    ts::MutexLock lock(entry.mu);
    if (entry.gone) return Status::NotFound("experiment '" + name + "' is no longer live", "experiment");
    auto appended = store_.AppendLive(name, rows);
    if (!appended.ok()) return appended.status();
    // Stored: from here on the rows are the experiment's, whatever happens to this process.
    entry.acknowledged_at = Clock::now();
    if (appended->appended == 0) return appended;
    entry.pending.push_back(rows);
    if (interval_.count() > 0) {
      // The publisher copies, outside this append: its acknowledgement waits for the commit only.
      {
        ts::MutexLock book(mu_);
        kicked_ = true;
      }
      wake_.notify_one();
      return appended;
    }
    lock.unlock();
    Publish(name, entry);  // no publisher thread: at every append
    return appended;
  }
}

void LiveBook::Publish(const std::string& name, Entry& entry) {
  ts::MutexLock one_at_a_time(entry.publish_mu);
  ExperimentCache::Entry base;
  std::vector<store::LiveRows> rows;
  {
    ts::MutexLock lock(entry.mu);
    if (entry.gone || entry.pending.empty()) return;
    base = entry.published;
    rows.swap(entry.pending);
  }
  // The copy, without the entry's lock: appends go on meanwhile (their rows wait for the next).
  const auto started = Clock::now();
  auto grown = GrownCopy(*base, rows);
  std::vector<double> reading_times, signal_times;
  if (!grown->sensors.empty()) reading_times = grown->sensors[0].series.times_s;
  if (!grown->signals.empty()) signal_times = grown->signals[0].series.times_s;
  for (const store::LiveRows& batch : rows) {
    std::vector<core::Series*> series;
    if (batch.table == store::LiveTable::kReadings) {
      for (core::Sensor& s : grown->sensors) series.push_back(&s.series);
      ApplyRows(batch, reading_times, series);
    } else {
      for (core::Signal& s : grown->signals) series.push_back(&s.series);
      ApplyRows(batch, signal_times, series);
    }
  }
  base.reset();
  ts::MutexLock lock(entry.mu);
  if (entry.gone) return;  // closed meanwhile: the close told everyone of the stored experiment
  entry.published = std::move(grown);
  cache_.Put(name, entry.published);
  models_.Erase(name);
  entry.published_at = Clock::now();
  entry.publish_cost = entry.published_at - started;
  if (published_) published_(name, LivePublication{true, entry.published, entry.acknowledged_at});
}

Result<LiveClosed> LiveBook::Close(const std::string& name) {
  auto found = Find(name);
  if (!found.ok()) return found.status();  // unknown, or not live
  Entry& entry = **found;
  ts::MutexLock lock(entry.mu);
  if (entry.gone) return Status::NotFound("experiment '" + name + "' is no longer live", "experiment");
  auto closed = store_.CloseLive(name);
  if (!closed.ok()) return closed.status();
  // Rows not yet published need no publication: what the scenes get now is the stored experiment.
  entry.gone = true;
  entry.pending.clear();
  {
    ts::MutexLock book(mu_);
    entries_.erase(name);
    live_names_.erase(name);
  }
  cache_.Erase(name);
  models_.Erase(name);
  auto last = cache_.Get(name);  // the closed experiment, as the store now holds it
  if (published_) published_(name, LivePublication{false, last.ok() ? *last : nullptr, entry.acknowledged_at});
  const core::Experiment* rows = last.ok() ? last->get() : entry.published.get();
  return LiveClosed{std::move(closed).value(),
                    rows->sensors.empty() ? 0 : static_cast<std::int64_t>(rows->sensors[0].series.times_s.size()),
                    rows->signals.empty() ? 0 : static_cast<std::int64_t>(rows->signals[0].series.times_s.size())};
}

bool LiveBook::IsLive(std::string_view name) const {
  ts::MutexLock lock(mu_);
  return live_names_.find(name) != live_names_.end();
}

std::size_t LiveBook::LiveCount() const {
  ts::MutexLock lock(mu_);
  return live_names_.size();
}

void LiveBook::Created(const std::string& name) {
  ts::MutexLock lock(mu_);
  live_names_.insert(name);
}

void LiveBook::Forget(const std::string& name) {
  std::shared_ptr<Entry> entry;
  {
    ts::MutexLock lock(mu_);
    live_names_.erase(name);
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
  Clock::time_point trimmed_at{};
  ts::MutexLock lock(mu_);
  while (!stopping_) {
    kicked_ = false;
    std::vector<std::pair<std::string, std::shared_ptr<Entry>>> entries(entries_.begin(), entries_.end());
    lock.unlock();
    auto due = Clock::time_point::max();  // the next publication owed, if any
    bool published = false;
    for (auto& [name, entry] : entries) {
      bool publish = false;
      {
        ts::MutexLock hold(entry->mu);
        if (!entry->gone && !entry->pending.empty()) {
          if (Clock::now() >= entry->DueLocked(interval_)) {
            publish = true;
          } else {
            due = std::min(due, entry->DueLocked(interval_));
          }
        }
      }
      if (publish) Publish(name, *entry);
      ts::MutexLock hold(entry->mu);
      published = published || entry->published_at > trimmed_at;
    }
    // Each publication frees the copy before it once the scenes have moved on; glibc keeps such
    // memory for reuse, so a live record's passing copies would stay resident: given back at most
    // once a second while copies come and go.
    if (published && Clock::now() - trimmed_at >= std::chrono::seconds(1)) {
      (void)::malloc_trim(0);
      trimmed_at = Clock::now();
    }
    lock.lock();
    auto woken = [this] {
      mu_.AssertHeld();  // the condition variable calls it with the lock held
      return stopping_ || kicked_;
    };
    if (due == Clock::time_point::max()) {
      wake_.wait(lock, woken);
    } else {
      wake_.wait_until(lock, due, woken);
    }
  }
}

}  // namespace ts::service
