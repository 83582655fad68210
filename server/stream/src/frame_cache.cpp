#include "ts/stream/frame_cache.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ts/stream/keyframe_wire.h"

namespace ts::stream {

// One Get: the entries it needs, filled as they become ready; the last one in finishes it.
struct FrameCache::Gather {
  Encoding encoding = Encoding::kFloat32;
  Ready ready;
  ts::Mutex mu;
  std::vector<std::shared_ptr<Entry>> entries GUARDED_BY(mu);
  std::size_t missing GUARDED_BY(mu) = 0;

  // Whether this was the last missing entry.
  bool Set(std::size_t i, const std::shared_ptr<Entry>& e) {
    ts::MutexLock lock(mu);
    entries[i] = e;
    return --missing == 0;
  }
};

namespace {

std::size_t ValueBytes(const std::vector<float>& v) { return v.size() * sizeof(float); }

}  // namespace

FrameCache::FrameCache(Post post, std::size_t max_bytes) : post_(std::move(post)), max_bytes_(max_bytes) {}

std::vector<int> FrameCache::FieldsOf(const Request& request) {
  std::vector<int> fields;
  for (core::Field f : request.fields) fields.push_back(static_cast<int>(f));
  if (request.nearest_sensor) fields.push_back(kNearestSensor);
  return fields;
}

FrameCache::Key FrameCache::KeyOf(const Request& request, int field) {
  const core::GridSpec& g = request.grid;
  return Key{request.model.get(), field,       g.origin.x, g.origin.y, g.origin.z, g.spacing.x,
             g.spacing.y,         g.spacing.z, g.nx,       g.ny,       g.nz,       request.time_s};
}

void FrameCache::BookLocked(const Request& request, std::vector<std::pair<int, Key>> claimed, bool urgent) {
  const std::uint64_t id = next_job_++;
  if (!urgent) {
    for (const auto& [field, key] : claimed) slots_[key].speculative_job = id;
  }
  (urgent ? urgent_ : speculative_)
      .push_back(Job{id, request, std::move(claimed), EpochLocked(request.model->experiment->info.name)});
}

std::uint64_t FrameCache::EpochLocked(std::string_view name) const {
  auto it = epochs_.find(name);
  return it == epochs_.end() ? 0 : it->second;
}

void FrameCache::PromoteLocked(std::uint64_t id) {
  auto it = std::find_if(speculative_.begin(), speculative_.end(), [id](const Job& j) { return j.id == id; });
  if (it == speculative_.end()) return;  // running already
  for (const auto& [field, key] : it->claimed) {
    if (auto s = slots_.find(key); s != slots_.end() && s->second.speculative_job == id) s->second.speculative_job = 0;
  }
  urgent_.push_back(std::move(*it));
  speculative_.erase(it);
}

void FrameCache::RunNextJob() {
  Job job;
  {
    ts::MutexLock lock(mu_);
    std::deque<Job>& from = !urgent_.empty() ? urgent_ : speculative_;
    if (from.empty()) return;  // cannot happen: one RunNextJob is posted per job
    const bool guess = &from == &speculative_;
    job = std::move(from.front());
    from.pop_front();
    for (const auto& [field, key] : job.claimed) {
      if (auto s = slots_.find(key); s != slots_.end() && s->second.speculative_job == job.id) {
        s->second.speculative_job = 0;
      }
    }
    if (guess && job.epoch != EpochLocked(job.request.model->experiment->info.name)) {
      // A guess at a copy forgotten since: nobody waits for it (a Get would have promoted it).
      for (const auto& [field, key] : job.claimed) {
        if (auto s = slots_.find(key); s != slots_.end() && !s->second.entry && s->second.waiters.empty())
          slots_.erase(s);
      }
      return;
    }
  }
  Compute(std::move(job.request), std::move(job.claimed), job.epoch);
}

void FrameCache::Prefetch(const Request& request) {
  bool booked = false;
  const std::vector<int> fields = FieldsOf(request);
  lookups_ += fields.size();
  {
    ts::MutexLock lock(mu_);
    std::vector<std::pair<int, Key>> claimed;
    for (int field : fields) {
      const Key key = KeyOf(request, field);
      if (slots_.try_emplace(key).second) claimed.emplace_back(field, key);
    }
    if (!claimed.empty()) {
      BookLocked(request, std::move(claimed), false);
      booked = true;
    }
  }
  if (booked) post_([this] { RunNextJob(); });
}

std::optional<FrameCache::Records> FrameCache::TryGet(const Request& request) {
  const std::vector<int> fields = FieldsOf(request);
  if (fields.empty()) return std::nullopt;
  const auto encoding = static_cast<std::size_t>(request.encoding);
  Records records;
  records.reserve(fields.size());
  ts::MutexLock lock(mu_);
  std::vector<std::list<Key>::iterator> used;
  for (int field : fields) {
    auto it = slots_.find(KeyOf(request, field));
    if (it == slots_.end() || !it->second.entry) return std::nullopt;
    Entry& e = *it->second.entry;
    ts::MutexLock entry_lock(e.mu);  // the cache's lock, then an entry's: never the other way
    if (!e.records[encoding]) return std::nullopt;
    records.push_back(e.records[encoding]);
    used.push_back(it->second.lru);
  }
  for (auto u : used) lru_.splice(lru_.begin(), lru_, u);
  lookups_ += fields.size();
  return records;
}

void FrameCache::Get(const Request& request, Ready ready) {
  const std::vector<int> fields = FieldsOf(request);
  lookups_ += fields.size();

  auto gather = std::make_shared<Gather>();
  gather->encoding = request.encoding;
  gather->ready = std::move(ready);
  {
    ts::MutexLock gather_lock(gather->mu);  // not shared yet: uncontended
    gather->entries.resize(fields.size());
    gather->missing = fields.size();
  }

  std::vector<std::pair<std::size_t, std::shared_ptr<Entry>>> present;
  bool booked = false;
  {
    ts::MutexLock lock(mu_);
    std::vector<std::pair<int, Key>> claimed;
    for (std::size_t i = 0; i < fields.size(); ++i) {
      const Key key = KeyOf(request, fields[i]);
      auto [it, fresh] = slots_.try_emplace(key);
      Slot& slot = it->second;
      if (slot.entry) {
        lru_.splice(lru_.begin(), lru_, slot.lru);
        present.emplace_back(i, slot.entry);
        continue;
      }
      slot.waiters.push_back([this, gather, i](const std::shared_ptr<Entry>& e) {
        if (gather->Set(i, e)) Finish(gather);
      });
      if (fresh) {
        claimed.emplace_back(fields[i], key);
      } else if (slot.speculative_job != 0) {
        PromoteLocked(slot.speculative_job);  // a guess now waited for
      }
    }
    if (!claimed.empty()) {
      BookLocked(request, std::move(claimed), true);
      booked = true;
    }
  }
  if (fields.empty()) {
    post_([gather] { gather->ready(Records{}); });
    return;
  }
  for (const auto& [i, e] : present) {
    if (gather->Set(i, e)) Finish(gather);
  }
  if (booked) post_([this] { RunNextJob(); });
}

void FrameCache::Compute(Request request, std::vector<std::pair<int, Key>> claimed, std::uint64_t epoch) {
  std::vector<core::Field> fields;
  bool nearest = false;
  for (const auto& [field, key] : claimed) {
    if (field == kNearestSensor) {
      nearest = true;
    } else {
      fields.push_back(static_cast<core::Field>(field));
    }
  }
  core::GridValues out;
  bool computed = false;
  try {
    computed = request.model->model.OnGridInto(request.time_s, fields, request.grid, nearest, out).ok();
  } catch (const std::exception&) {
    computed = false;  // out of memory, most likely: the frame is unknown rather than the server down
  }
  computed_ += claimed.size();
  std::size_t next_field = 0;
  for (const auto& [field, key] : claimed) {
    auto e = std::make_shared<Entry>();
    e->model = request.model;
    if (field == kNearestSensor) {
      e->name = "nearest_sensor_m";
      e->unit = "m";
      if (computed) e->values = std::move(out.nearest_sensor_m.values);
    } else {
      const auto f = static_cast<core::Field>(field);
      e->name = std::string(core::FieldName(f));
      e->unit = std::string(core::FieldUnit(f));
      if (computed) e->values = std::move(out.fields[next_field].values);
      ++next_field;
    }
    if (!computed) e->values.assign(request.grid.size(), std::numeric_limits<float>::quiet_NaN());
    Insert(key, e, epoch);
  }
}

void FrameCache::Insert(const Key& key, const std::shared_ptr<Entry>& entry, std::uint64_t epoch) {
  std::vector<std::function<void(const std::shared_ptr<Entry>&)>> waiters;
  {
    ts::MutexLock lock(mu_);
    Slot& slot = slots_[key];
    waiters.swap(slot.waiters);
    if (epoch != EpochLocked(entry->model->experiment->info.name)) {
      // Forgotten while it was computed: its waiters get it, the cache does not keep it.
      slots_.erase(key);
      lock.unlock();
      for (auto& w : waiters) w(entry);
      return;
    }
    slot.entry = entry;
    lru_.push_front(key);
    slot.lru = lru_.begin();
    entry->bytes = ValueBytes(entry->values);
    entry->cached = true;
    bytes_ += entry->bytes;
    EvictLocked();
  }
  for (auto& w : waiters) w(entry);
}

void FrameCache::Finish(const std::shared_ptr<Gather>& gather) {
  post_([this, gather] {
    std::vector<std::shared_ptr<Entry>> filled;
    {
      ts::MutexLock lock(gather->mu);  // every Set is done (the last one finished it): uncontended
      filled = gather->entries;
    }
    Records records;
    records.reserve(filled.size());
    const auto slot = static_cast<std::size_t>(gather->encoding);
    for (const auto& e : filled) {
      std::shared_ptr<const std::string> record;
      std::size_t added = 0;
      {
        ts::MutexLock lock(e->mu);
        if (!e->records[slot]) {
          auto encoded = EncodeFieldRecord(e->name, e->unit, e->values, gather->encoding);
          if (!encoded.ok()) {
            gather->ready(encoded.status());
            return;
          }
          e->records[slot] = std::make_shared<const std::string>(std::move(encoded).value());
          added = e->records[slot]->size();
        }
        record = e->records[slot];
      }
      if (added > 0) {
        ts::MutexLock lock(mu_);
        // The record counts only while its entry is cached: an evicted one was already subtracted.
        if (e->cached) {
          e->bytes += added;
          bytes_ += added;
          EvictLocked();
        }
      }
      records.push_back(std::move(record));
    }
    gather->ready(std::move(records));
  });
}

void FrameCache::EvictLocked() {
  while (bytes_ > max_bytes_ && !lru_.empty()) {
    auto it = slots_.find(lru_.back());
    lru_.pop_back();
    if (it == slots_.end()) continue;
    bytes_ -= it->second.entry->bytes;
    it->second.entry->cached = false;
    slots_.erase(it);
  }
}

void FrameCache::Forget(std::string_view name) {
  ts::MutexLock lock(mu_);
  ++epochs_[std::string(name)];
  for (auto it = slots_.begin(); it != slots_.end();) {
    Slot& slot = it->second;
    if (slot.entry && slot.entry->model->experiment->info.name == name) {
      bytes_ -= slot.entry->bytes;
      slot.entry->cached = false;
      lru_.erase(slot.lru);
      it = slots_.erase(it);
    } else {
      ++it;
    }
  }
}

std::size_t FrameCache::bytes() const {
  ts::MutexLock lock(mu_);
  return bytes_;
}

std::size_t FrameCache::entries() const {
  ts::MutexLock lock(mu_);
  return lru_.size();
}

}  // namespace ts::stream
