// What the service tells the rest of the server when a live experiment grows or closes
// (ServiceOptions::live_published): the copy the experiment cache now holds, and when its newest
// rows were acknowledged to the feeder. A plain value.
#pragma once

#include <chrono>

#include "ts/service/experiment_cache.h"

namespace ts::service {

struct LivePublication {
  bool live = true;                   // false: the experiment was closed and is an ordinary one from now on
  ExperimentCache::Entry experiment;  // the copy published (when !live: the closed experiment; null if unreadable)
  std::chrono::steady_clock::time_point acknowledged_at;  // when its newest rows were acknowledged
};

}  // namespace ts::service
