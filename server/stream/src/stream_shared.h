// StreamServer::Shared: what every connection of a StreamServer shares: the service and its caches, the two worker
// lanes, the frame cache, the session hub, the ticker and the counters. Internal to ts_stream.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>

#include "ts/stream/frame_cache.h"
#include "ts/stream/session_hub.h"
#include "ts/stream/stream_server.h"
#include "ts/stream/ticker.h"

namespace ts::stream {

struct StreamServer::Shared {
  Shared(service::Service& s, service::ExperimentCache& e, service::FieldModelCache& m, work::LaneFactory r,
         StreamServer::Post p, ServerClock n, StreamOptions o)
      : service(s),
        experiments(e),
        models(m),
        open_request_lane(std::move(r)),
        post(std::move(p)),
        now(std::move(n)),
        options(o),
        frames(post, options.frame_cache_bytes),
        hub(now) {}

  service::Service& service;
  service::ExperimentCache& experiments;
  service::FieldModelCache& models;
  work::LaneFactory open_request_lane;  // each connection's requests
  StreamServer::Post post;              // the streaming lane
  ServerClock now;
  StreamOptions options;
  FrameCache frames;
  SessionHub hub;
  Ticker ticker;
  std::atomic<std::size_t> scenes{0};
  std::atomic<std::uint64_t> keyframes_sent{0};
};

}  // namespace ts::stream
