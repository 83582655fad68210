#include "ts/service/experiment_cache.h"

namespace ts::service {

ExperimentCache::ExperimentCache(const store::ExperimentStore& store) : store_(store) {}

Result<ExperimentCache::Entry> ExperimentCache::Load(std::string_view name) const {
  try {
    auto loaded = store_.Load(name);
    if (!loaded.ok()) return loaded.status();
    return Entry(std::make_shared<const core::Experiment>(std::move(loaded).value()));
  } catch (const std::exception& e) {
    return Status::Internal(std::string("loading experiment '") + std::string(name) + "': " + e.what());
  }
}

Result<ExperimentCache::Entry> ExperimentCache::Get(std::string_view name) {
  std::shared_future<Result<Entry>> pending;
  std::promise<Result<Entry>> promise;
  bool load_here = false;
  std::size_t load = 0;
  {
    ts::MutexLock lock(mu_);
    if (auto it = entries_.find(name); it != entries_.end()) {
      pending = it->second.entry;
    } else {
      pending = promise.get_future().share();
      load = ++loads_;
      entries_.emplace(std::string(name), Slot{load, pending});
      load_here = true;
    }
  }
  if (load_here) {
    // Loading happens outside the lock: other experiments load in parallel, and callers for this
    // one wait on the future instead of loading it again.
    Result<Entry> result = Load(name);
    if (!result.ok()) {
      // Only this load's own entry: an Erase and a newer load may have replaced it meanwhile.
      ts::MutexLock lock(mu_);
      if (auto it = entries_.find(name); it != entries_.end() && it->second.load == load) entries_.erase(it);
    }
    promise.set_value(std::move(result));
  }
  return pending.get();
}

void ExperimentCache::Erase(std::string_view name) {
  ts::MutexLock lock(mu_);
  if (auto it = entries_.find(name); it != entries_.end()) entries_.erase(it);
}

void ExperimentCache::Put(std::string_view name, Entry entry) {
  std::promise<Result<Entry>> ready;
  ready.set_value(std::move(entry));
  ts::MutexLock lock(mu_);
  // Load number 0 is no load's: a load in flight that fails erases only its own slot (numbered from 1).
  entries_.insert_or_assign(std::string(name), Slot{0, ready.get_future().share()});
}

std::size_t ExperimentCache::size() const {
  ts::MutexLock lock(mu_);
  return entries_.size();
}

std::size_t ExperimentCache::loads() const {
  ts::MutexLock lock(mu_);
  return loads_;
}

}  // namespace ts::service
