// StreamServer::Shared: what every connection of a StreamServer shares: the service and its caches, the two worker
// lanes, the frame cache, the session hub, the ticker and the counters. Internal to ts_stream.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ts/core/interpolation.h"
#include "ts/mutex.h"
#include "ts/service/live_publication.h"
#include "ts/stream/frame_cache.h"
#include "ts/stream/session_hub.h"
#include "ts/stream/stream_server.h"
#include "ts/stream/ticker.h"

namespace ts::stream {

class StreamConnection;

// One publication of a live experiment, as every connection applies it (StreamConnection::OnLive).
struct LiveUpdate {
  std::string experiment;
  std::uint64_t sequence = 0;            // grows with every publication: an older one is ignored
  service::ExperimentCache::Entry copy;  // what the scenes move to
  std::vector<double> keyframe_times_s;
  double start_s = 0, end_s = 0;
  bool live = true;
  double received_server_time_s = 0;  // when its newest rows were acknowledged, on the server clock
};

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
  std::atomic<std::uint64_t> live_sequence{0};
  // The newest publication of each live experiment: the posted work takes the newest when it runs,
  // so a backlog of publications costs one model build, not one each, and holds no older copy.
  ts::Mutex live_mu;
  std::map<std::string, std::shared_ptr<LiveUpdate>, std::less<>> live_newest GUARDED_BY(live_mu);
  // Every connection, for live publications (expired ones are dropped as they are met).
  ts::Mutex connections_mu;
  std::vector<std::weak_ptr<StreamConnection>> connections GUARDED_BY(connections_mu);
  std::atomic<std::uint64_t> keyframes_sent{0};
};

// The counters of ServerStatusReply and the metrics (StreamServer::facts()).
inline metrics::StreamFacts StreamFactsOf(const StreamServer::Shared& s) {
  return {s.scenes.load(),     s.hub.size(),     s.keyframes_sent.load(),
          s.frames.computed(), s.frames.bytes(), s.frames.lookups()};
}

}  // namespace ts::stream
