// The service: one request Envelope in, one reply Envelope out. It answers list_experiments,
// get_metadata and get_frame from the experiment store through a shared experiment cache; every
// failure is an ErrorReply naming the offending field, never an exception. The handshake (Hello)
// belongs to the connection, not to the service, and is refused here.
//
// Synchronous and blocking (SQLite, interpolation): call it on a worker thread, never on a network
// thread. Thread-safety: Handle may be called from many threads at once. The store must outlive it.
#pragma once

#include <cstddef>

#include "ts/service/experiment_cache.h"
#include "ts/store/experiment_store.h"
#include "tunnelsight.pb.h"

namespace ts::service {

struct ServiceOptions {
  // The most grid points one frame may have (nx*ny*nz).
  std::size_t max_cells = 4'000'000;
};

class Service {
 public:
  explicit Service(const store::ExperimentStore& store, ServiceOptions options = {});
  Service(const Service&) = delete;
  Service& operator=(const Service&) = delete;

  // The reply to `request`, with its request_id. Errors: kNotFound "no experiment named 'x'"
  // (field "experiment"); kInvalidArgument / kResourceExhausted for bad frame parameters (see
  // ToFrameSpec); kInvalidArgument for a body that is not a request; the store's code when it fails;
  // kInternal when anything throws.
  ::tunnelsight::v1::Envelope Handle(const ::tunnelsight::v1::Envelope& request);

  const ExperimentCache& cache() const { return cache_; }

 private:
  ::tunnelsight::v1::Envelope Dispatch(const ::tunnelsight::v1::Envelope& request);

  const store::ExperimentStore& store_;
  ServiceOptions options_;
  ExperimentCache cache_;
};

}  // namespace ts::service
