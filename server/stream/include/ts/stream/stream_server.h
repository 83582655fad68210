// The streaming side of the server: scenes, their playback and keyframe streams, shared sessions
// and clock sync, on top of the service. It makes the handler of every connection
// (net::HandlerFactory): scene, session, playback and clock-sync requests are served here, every
// other request goes to service::Service::Handle with the connection's RequestContext, and the
// ServerStatusReply gets the stream's counters.
//
// Threads: two worker lanes, never the network threads (only clock sync is answered where it
// arrives, for its timestamps): a client's requests (what it waits for: queries, seeks, scene and
// session changes) run on the connection's lane from `lanes.requests`, the streaming work (frame computations, keyframe
// bookkeeping, scene wake-ups) on `lanes.streaming`, so that no answer waits behind keyframes. One ticker
// thread wakes scenes whose lookahead window moves while nothing else happens. Keyframes leave
// through the connection's PushChannel under one replace key per scene, one push per scene in
// flight: the next is pushed when the previous was written, so replacement only ever drops a
// keyframe the scheduler no longer puts first (after a seek or a spec change), never a needed one.
//
// Lifetime: the service and caches must outlive it; each lane must run every task it is given
// (tasks refer to the stream server: join the workers before destroying it). Handlers may
// outlive it only as long as no task of theirs runs.
// Thread-safety: every method may be called from any thread.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "ts/metrics/snapshot.h"
#include "ts/net/connection.h"
#include "ts/service/experiment_cache.h"
#include "ts/service/field_model_cache.h"
#include "ts/service/live_publication.h"
#include "ts/service/service.h"
#include "ts/stream/scene_spec.h"
#include "ts/stream/server_clock.h"
#include "ts/work/lane.h"

namespace ts::stream {

struct StreamOptions {
  SceneLimits limits;
  std::size_t frame_cache_bytes = std::size_t{512} << 20;
  std::size_t max_scenes_per_connection = 8;
  std::size_t max_sessions_per_connection = 8;
  double default_lookahead_s = 2;  // OpenSceneRequest.lookahead_s = 0
  double max_lookahead_s = 30;
};

class StreamServer {
 public:
  using Post = std::function<void(std::function<void()>)>;
  struct Lanes {
    // Each connection's requests and the service's work for them go to a lane of their own
    // (ts/work/lane.h: fair between connections, cancelled once the connection is abandoned).
    work::LaneFactory requests;
    Post streaming;  // frames, keyframe bookkeeping, ticks
  };

  StreamServer(service::Service& service, service::ExperimentCache& experiments, service::FieldModelCache& models,
               Lanes lanes, ServerClock now, StreamOptions options = {});
  ~StreamServer();
  StreamServer(const StreamServer&) = delete;
  StreamServer& operator=(const StreamServer&) = delete;

  // The handler of one connection (what net::HandlerFactory returns).
  std::shared_ptr<net::ConnectionHandler> MakeHandler(const net::ConnectionContext& context,
                                                      std::shared_ptr<net::PushChannel> channel);
  net::HandlerFactory Factory();

  // Stops the ticker (no scene wakes up by itself from now on), so that the workers can be joined
  // without a new task arriving. Call once the connections are closed. Idempotent.
  void Shutdown();

  // Forgets the cached frames of `experiment` after an import replaced it or a delete removed it.
  // Open scenes keep the copy they were opened on.
  void ExperimentChanged(const std::string& experiment);

  // A live experiment grew or closed (service::ServiceOptions::live_published): the frames of its
  // older copies are forgotten, its sessions' clocks extended, and every scene on it moves to the new
  // copy and is told (SceneExtended). Only posts work: safe to call under the service's locks.
  void LivePublished(const std::string& experiment, const service::LivePublication& publication);

  // The counters of ServerStatusReply and the metrics, all at once.
  metrics::StreamFacts facts() const;
  // The same, one at a time.
  std::size_t scenes() const;
  std::size_t sessions() const;
  std::uint64_t keyframes_sent() const;
  std::uint64_t frames_computed() const;

  struct Shared;

 private:
  std::shared_ptr<Shared> shared_;
};

}  // namespace ts::stream
