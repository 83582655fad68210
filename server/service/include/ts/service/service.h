// The service: one request Envelope in, one reply Envelope out. It answers list_experiments,
// get_metadata, get_frame and the queries (probe, visibility, dose, sweep, sensor_series,
// server_status) from the experiment store through a shared experiment cache and a shared
// field-model cache; every failure is an ErrorReply naming the offending field, never an
// exception. The handshake (Hello) belongs to the connection, not to the service, and is refused here.
//
// Synchronous and blocking (SQLite, interpolation): call it on a worker thread, never on a network
// thread. Thread-safety: Handle may be called from many threads at once. The store must outlive it.
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

#include "ts/service/experiment_cache.h"
#include "ts/service/field_model_cache.h"
#include "ts/store/experiment_store.h"
#include "tunnelsight.pb.h"

namespace ts::service {

struct ServiceOptions {
  // The most grid points one frame may have (nx*ny*nz).
  std::size_t max_cells = 4'000'000;
  // ServerStatusReply.server_version.
  std::string server_version = kDefaultServerVersion;
  // The number of open connections for ServerStatusReply; without it the reply leaves it out.
  // Called on a worker thread: must be thread-safe.
  std::function<std::size_t()> connections;

  static const char* const kDefaultServerVersion;  // "tunnelsight-server/<project version>"
};

class Service {
 public:
  explicit Service(const store::ExperimentStore& store, ServiceOptions options = {});
  Service(const Service&) = delete;
  Service& operator=(const Service&) = delete;

  // The reply to `request`, with its request_id. Errors: kNotFound "no experiment named 'x'"
  // (field "experiment"); kInvalidArgument / kResourceExhausted for bad frame parameters (see
  // ToFrameSpec) and bad queries (see convert_queries.h); kNotFound for an unknown sensor (field
  // "sensor_id"); kInvalidArgument for a body that is not a request; the store's code when it
  // fails; kInternal when anything throws.
  ::tunnelsight::v1::Envelope Handle(const ::tunnelsight::v1::Envelope& request);

  const ExperimentCache& cache() const { return cache_; }
  const FieldModelCache& models() const { return models_; }

 private:
  ::tunnelsight::v1::Envelope Dispatch(const ::tunnelsight::v1::Envelope& request);
  // The queries on one experiment: probe, visibility, dose, sweep and sensor_series.
  ::tunnelsight::v1::Envelope Query(const ::tunnelsight::v1::Envelope& request, const ExperimentCache::Entry& entry);
  ::tunnelsight::v1::Envelope StatusReply();

  const store::ExperimentStore& store_;
  ServiceOptions options_;
  ExperimentCache cache_;
  FieldModelCache models_;
  const std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
  std::atomic<std::uint64_t> requests_{0};
};

}  // namespace ts::service
