// The field-model cache: one core::FieldModel per (experiment, interpolation method), built on the
// first query that needs it and then shared read-only by every connection. A model keeps its
// experiment alive (it holds the experiment cache's entry), so an entry stays valid for as long as
// anyone holds it. Concurrent first requests for one key wait for a single build.
//
// Thread-safety: every method may be called from any thread; FieldModel's const methods are
// thread-safe, so a shared model needs no lock.
// Failure: a failed build (a bad [derivation] table) is returned to every caller waiting on it and
// is not cached.
#pragma once

#include <cstddef>
#include <future>
#include <map>
#include <memory>
#include <string>
#include <utility>

#include "ts/core/field_model.h"
#include "ts/core/interpolation.h"
#include "ts/mutex.h"
#include "ts/service/experiment_cache.h"
#include "ts/status.h"

namespace ts::service {

class FieldModelCache {
 public:
  struct Model {
    ExperimentCache::Entry experiment;  // keeps the model's experiment alive
    core::FieldModel model;
  };
  using Entry = std::shared_ptr<const Model>;

  FieldModelCache() = default;
  FieldModelCache(const FieldModelCache&) = delete;
  FieldModelCache& operator=(const FieldModelCache&) = delete;

  // The model of `experiment` by `method`. An entry built from another copy of an experiment of
  // the same name (one loaded again) is replaced. REQUIRES: experiment != nullptr.
  Result<Entry> Get(const ExperimentCache::Entry& experiment, core::InterpolationMethod method);

  // Forgets every model of the experiment `name` (built or being built); holders keep theirs.
  // Call after the store has changed the experiment.
  void Erase(const std::string& name);

  // How many models are cached or being built.
  std::size_t size() const;
  // How many models have been built (for tests and logs).
  std::size_t builds() const;

 private:
  using Key = std::pair<std::string, core::InterpolationMethod>;
  struct Slot {
    const core::Experiment* experiment;  // the copy the model was built from
    std::shared_future<Result<Entry>> model;
  };

  mutable ts::Mutex mu_;
  std::map<Key, Slot> slots_ GUARDED_BY(mu_);
  std::size_t builds_ GUARDED_BY(mu_) = 0;
};

}  // namespace ts::service
