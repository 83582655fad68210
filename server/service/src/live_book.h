// The live experiments a service is recording (docs/cli.md, "Live experiments"): for each, the
// newest read-only copy handed to the rest of the server (loaded from the store on first use) and
// the rows stored since. An append is stored first (durably, all or nothing) and only then queued
// here; a publication copies the newest copy, applies the queued rows, hands the grown copy to the
// experiment cache (the field models of the name are forgotten) and tells `published`, on the
// book's publisher thread (so an append's acknowledgement waits for its commit only), at most once
// per `publish_interval` or twice the last copy's time if longer (0: at every append, on the
// appending thread, without a publisher), so that a fast feeder costs one copy per interval rather
// than one per batch, a long record's copies take at most a third of a core, and
// the data is held once (twice only while a copy is being made, or while a scene still reads an
// older copy).
//
// Internal to ts_service. Thread-safety: every method may be called from any thread; appends and the
// close of one experiment run one at a time, different experiments in parallel. The store and
// caches must outlive the book; the destructor joins the publisher thread.
#pragma once

#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <string_view>
#include <thread>

#include "ts/mutex.h"
#include "ts/service/experiment_cache.h"
#include "ts/service/field_model_cache.h"
#include "ts/service/live_publication.h"
#include "ts/status.h"
#include "ts/store/experiment_store.h"

namespace ts::service {

// What LiveBook::Close stored.
struct LiveClosed {
  store::ImportedExperiment stored;
  std::int64_t reading_rows = 0, signal_rows = 0;
};

class LiveBook {
 public:
  using Published = std::function<void(const std::string& name, const LivePublication& publication)>;

  LiveBook(store::ExperimentStore& store, ExperimentCache& cache, FieldModelCache& models,
           std::chrono::milliseconds publish_interval, Published published);
  ~LiveBook();
  LiveBook(const LiveBook&) = delete;
  LiveBook& operator=(const LiveBook&) = delete;

  // Stores `rows` in the live experiment `name` (ExperimentStore::AppendLive), then applies them.
  Result<store::LiveAppended> Append(const std::string& name, const store::LiveRows& rows);
  // Closes it (ExperimentStore::CloseLive); its copies are forgotten and `published` told (live false).
  Result<LiveClosed> Close(const std::string& name);
  // Forgets `name` after it was deleted or replaced by an import.
  void Forget(const std::string& name);
  // Whether `name` is live, without asking the store (known from the store's list at construction,
  // then from Created, Close and Forget): queries ask it on every answer.
  bool IsLive(std::string_view name) const;
  // How many experiments are live now (as IsLive knows them).
  std::size_t LiveCount() const;
  // `name` was just stored live (CreateLive).
  void Created(const std::string& name);

  // The column names of a table of live experiment `name`, in stored order (sensor ids, signal names).
  Result<std::vector<std::string>> Columns(const std::string& name, store::LiveTable table);

 private:
  struct Entry;
  using Clock = std::chrono::steady_clock;

  // The entry of `name`, its rows loaded from the store when it is new.
  Result<std::shared_ptr<Entry>> Find(const std::string& name);
  // Copies the entry's newest copy with its pending rows applied (without holding entry.mu), hands
  // it out and tells `published_`; one publication of an entry at a time.
  void Publish(const std::string& name, Entry& entry);
  void RunPublisher();

  store::ExperimentStore& store_;
  ExperimentCache& cache_;
  FieldModelCache& models_;
  const std::chrono::milliseconds interval_;
  const Published published_;

  mutable ts::Mutex mu_;
  std::map<std::string, std::shared_ptr<Entry>> entries_ GUARDED_BY(mu_);
  std::set<std::string, std::less<>> live_names_ GUARDED_BY(mu_);
  bool stopping_ GUARDED_BY(mu_) = false;
  bool kicked_ GUARDED_BY(mu_) = false;  // an append queued rows since the publisher last looked
  ts::CondVar wake_;
  std::thread publisher_;
};

}  // namespace ts::service
