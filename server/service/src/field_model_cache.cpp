#include "ts/service/field_model_cache.h"

namespace ts::service {
namespace {

Result<FieldModelCache::Entry> Build(const ExperimentCache::Entry& experiment, core::InterpolationMethod method) {
  try {
    core::FieldModelOptions options;
    options.method = method;
    auto model = core::FieldModel::Create(*experiment, options);
    if (!model.ok()) return model.status();
    return FieldModelCache::Entry(
        std::make_shared<const FieldModelCache::Model>(FieldModelCache::Model{experiment, std::move(model).value()}));
  } catch (const std::exception& e) {
    return Status::Internal("building the field model of '" + experiment->info.name + "': " + e.what());
  }
}

}  // namespace

Result<FieldModelCache::Entry> FieldModelCache::Get(const ExperimentCache::Entry& experiment,
                                                    core::InterpolationMethod method) {
  const Key key{experiment->info.name, method};
  std::shared_future<Result<Entry>> pending;
  std::promise<Result<Entry>> promise;
  bool build_here = false;
  {
    ts::MutexLock lock(mu_);
    auto it = slots_.find(key);
    if (it != slots_.end() && it->second.experiment == experiment.get()) {
      pending = it->second.model;
    } else {
      pending = promise.get_future().share();
      slots_.insert_or_assign(key, Slot{experiment.get(), pending});
      ++builds_;
      build_here = true;
    }
  }
  if (build_here) {
    // Built outside the lock: models of other keys build in parallel; callers of this key wait.
    Result<Entry> result = Build(experiment, method);
    if (!result.ok()) {
      ts::MutexLock lock(mu_);
      auto it = slots_.find(key);
      if (it != slots_.end() && it->second.experiment == experiment.get()) slots_.erase(it);
    }
    promise.set_value(std::move(result));
  }
  return pending.get();
}

void FieldModelCache::Erase(const std::string& name) {
  ts::MutexLock lock(mu_);
  for (auto it = slots_.begin(); it != slots_.end();) {
    it = it->first.first == name ? slots_.erase(it) : std::next(it);
  }
}

std::size_t FieldModelCache::size() const {
  ts::MutexLock lock(mu_);
  return slots_.size();
}

std::size_t FieldModelCache::builds() const {
  ts::MutexLock lock(mu_);
  return builds_;
}

}  // namespace ts::service
