// The experiment cache: each experiment is loaded from the store once, then shared read-only by
// every connection. Concurrent first requests for one name wait for a single load.
//
// Thread-safety: every method may be called from any thread. The store must outlive the cache.
// Failure: a failed load is returned to every caller waiting on it and is not cached, so the next
// request tries again. Entries stay until Erase: whoever changes an experiment in the store (an
// import that replaces it, a delete) erases it here afterwards.
#pragma once

#include <cstddef>
#include <future>
#include <map>
#include <memory>
#include <string>
#include <string_view>

#include "ts/core/experiment.h"
#include "ts/mutex.h"
#include "ts/status.h"
#include "ts/store/experiment_store.h"

namespace ts::service {

class ExperimentCache {
 public:
  using Entry = std::shared_ptr<const core::Experiment>;

  explicit ExperimentCache(const store::ExperimentStore& store);
  ExperimentCache(const ExperimentCache&) = delete;
  ExperimentCache& operator=(const ExperimentCache&) = delete;

  // The experiment `name`: kNotFound for an unknown name, the store's error when loading fails.
  Result<Entry> Get(std::string_view name);

  // Forgets `name` (loaded or loading), so the next Get loads it from the store again. Callers
  // holding an Entry keep it. Call after the store has changed the experiment.
  void Erase(std::string_view name);

  // Makes `entry` the experiment `name` from now on (a live experiment's newest copy): later Gets
  // return it, and a load in flight for the name no longer lands. Callers holding an older Entry keep it.
  void Put(std::string_view name, Entry entry);

  // How many experiments are loaded or loading.
  std::size_t size() const;
  // How many times the store has been asked to load an experiment (for tests and logs).
  std::size_t loads() const;

 private:
  Result<Entry> Load(std::string_view name) const;

  const store::ExperimentStore& store_;
  struct Slot {
    std::size_t load;  // which load made it (loads_ then), so a finished load finds its own slot
    std::shared_future<Result<Entry>> entry;
  };

  mutable ts::Mutex mu_;
  std::map<std::string, Slot, std::less<>> entries_ GUARDED_BY(mu_);
  std::size_t loads_ GUARDED_BY(mu_) = 0;
};

}  // namespace ts::service
