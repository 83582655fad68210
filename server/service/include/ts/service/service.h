// The service: one request Envelope in, one reply Envelope out. It answers list_experiments,
// get_metadata, get_frame and the queries (probe, visibility, dose, sweep, sensor_series,
// server_status) from the experiment store through a shared experiment cache and a shared
// field-model cache, and the writes (begin_upload, upload_chunk, import, delete; proto/README.md,
// "Writes"), which change the store and drop the experiment from both caches. Every request is
// first checked against the role of the connection it came on (RequestContext): one its role does
// not allow gets PERMISSION_DENIED saying which role it needs, and changes nothing. Every failure is
// an ErrorReply naming the offending field, never an exception. The handshake (Hello) belongs to
// the connection, not to the service, and is refused here.
//
// Synchronous and blocking (SQLite, interpolation, upload files): call it on a worker thread,
// never on a network thread. Thread-safety: Handle may be called from many threads at once. The
// store must outlive it.
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "ts/core/queries.h"
#include "ts/metrics/registry.h"
#include "ts/metrics/snapshot.h"
#include "ts/service/analysis_requests.h"
#include "ts/service/experiment_cache.h"
#include "ts/service/field_model_cache.h"
#include "ts/service/live_publication.h"
#include "ts/service/request_context.h"
#include "ts/service/upload_limits.h"
#include "ts/service/upload_store.h"
#include "ts/store/experiment_store.h"
#include "tunnelsight.pb.h"

namespace ts::service {

struct ServiceOptions {
  // The most grid points one frame may have (nx*ny*nz).
  std::size_t max_cells = 4'000'000;
  // The most route sub-steps one SweepRequest may walk, all departures together.
  std::size_t max_sweep_steps = core::kMaxSweepSteps;
  // ServerStatusReply.server_version.
  std::string server_version = kDefaultServerVersion;
  // The number of open connections for ServerStatusReply; without it the reply leaves it out.
  // Called on a worker thread: must be thread-safe.
  std::function<std::size_t()> connections;
  // The requests the network layer answered, for ServerStatusReply.requests and the metrics; null:
  // none are reported.
  std::shared_ptr<const metrics::Registry> request_metrics;
  // Where uploads are kept until imported: a private directory (mode 0700) made inside this one on
  // the first upload, removed with the service. Empty: the system's temporary directory.
  std::filesystem::path upload_parent;
  UploadLimits upload_limits;
  // The clock upload idle times are measured on; empty: steady_clock (tests pass their own).
  UploadStore::Clock upload_clock;
  // Told the name of each experiment an import or delete has changed, after the service's own
  // caches have forgotten it: for caches elsewhere (frames). Called on a worker thread.
  std::function<void(const std::string& experiment)> experiment_changed;
  // Live experiments (proto/README.md, "Live experiments"): a grown experiment is published at most
  // this often (0: at every append), and each publication (and the close) is told here, for the
  // scenes. Called on a worker thread or the service's publisher thread, with the experiment's
  // append lock held: it must not block or call the service.
  std::chrono::milliseconds live_publish_interval{100};
  std::function<void(const std::string& experiment, const LivePublication& publication)> live_published;

  static const char* const kDefaultServerVersion;  // "tunnelsight-server/<project version>"
};

class Writes;
class LiveBook;

class Service {
 public:
  explicit Service(store::ExperimentStore& store, ServiceOptions options = {});
  ~Service();
  Service(const Service&) = delete;
  Service& operator=(const Service&) = delete;

  // The reply to `request`, with its request_id. Errors: kNotFound "no experiment named 'x'"
  // (field "experiment"); kInvalidArgument / kResourceExhausted for bad frame parameters (see
  // ToFrameSpec) and bad queries (see convert_queries.h); kNotFound for an unknown sensor (field
  // "sensor_id"); kPermissionDenied (field "token") for a request `context.role` does not allow
  // (auth/access.h); for the writes, the upload store's refusals (upload_store.h), the importer's
  // error naming the bundle file, line and field (field "upload_id"), kAlreadyExists (field
  // "replace") and kNotFound (field "experiment"); kInvalidArgument for a body that is not a
  // request; the store's code when it fails; kInternal when anything throws.
  // The default context is a connection of role read without a token: it may read, not write.
  ::tunnelsight::v1::Envelope Handle(const ::tunnelsight::v1::Envelope& request,
                                     const RequestContext& context = RequestContext{});

  // The shared caches, for the parts of the server that serve frames from them too (scenes).
  const ExperimentCache& cache() const { return cache_; }
  const FieldModelCache& models() const { return models_; }
  ExperimentCache& cache() { return cache_; }
  FieldModelCache& models() { return models_; }
  // Whether the experiment `name` is live (still being recorded); false for an unknown name. Asks
  // no store: the service keeps the live names.
  bool IsLive(std::string_view name) const;
  // The uploads in progress; nullptr when the upload directory cannot be made. Made on first use.
  UploadStore* uploads();
  // What ServerStatusReply reports (the stream's counters left at 0), asking no store: the stored
  // experiments as last counted (at the start, after every write that may change them and at every
  // list or status request). Fast and thread-safe: Server::MetricsText calls it on network threads.
  metrics::Snapshot StatusSnapshot() const;

 private:
  ::tunnelsight::v1::Envelope Dispatch(const ::tunnelsight::v1::Envelope& request, const RequestContext& context);
  // The queries on one experiment: probe, visibility, dose, sweep and sensor_series.
  ::tunnelsight::v1::Envelope Query(const ::tunnelsight::v1::Envelope& request, const ExperimentCache::Entry& entry);
  ::tunnelsight::v1::Envelope StatusReply();
  // Lists the store to count its experiments; on failure the count stays as it was.
  void CountExperiments();
  ::tunnelsight::v1::Envelope MetadataReply(const ExperimentCache::Entry& experiment);
  // The analyses' view of the caches: an experiment's model by name (analysis_requests.h).
  ModelLookup Models();

  store::ExperimentStore& store_;
  ServiceOptions options_;
  ExperimentCache cache_;
  FieldModelCache models_;
  std::unique_ptr<Writes> writes_;
  std::unique_ptr<LiveBook> live_;
  const std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
  std::atomic<std::uint64_t> requests_{0};
  std::atomic<std::uint64_t> experiments_{0};  // stored, as last counted
};

}  // namespace ts::service
