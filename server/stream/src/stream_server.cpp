#include "ts/stream/stream_server.h"

#include <algorithm>
#include <chrono>

#include "stream_connection.h"
#include "stream_shared.h"
#include "ts/service/metadata.h"

namespace ts::stream {

StreamServer::StreamServer(service::Service& service, service::ExperimentCache& experiments,
                           service::FieldModelCache& models, Lanes lanes, ServerClock now, StreamOptions options)
    : shared_(std::make_shared<Shared>(service, experiments, models, std::move(lanes.requests),
                                       std::move(lanes.streaming), std::move(now), options)) {}

StreamServer::~StreamServer() = default;

namespace {

std::shared_ptr<StreamConnection> MakeConnection(const std::shared_ptr<StreamServer::Shared>& shared,
                                                 const net::ConnectionContext& context,
                                                 std::shared_ptr<net::PushChannel> channel) {
  auto connection = std::make_shared<StreamConnection>(shared, context, std::move(channel));
  ts::MutexLock lock(shared->connections_mu);
  std::erase_if(shared->connections, [](const std::weak_ptr<StreamConnection>& c) { return c.expired(); });
  shared->connections.push_back(connection);
  return connection;
}

}  // namespace

std::shared_ptr<net::ConnectionHandler> StreamServer::MakeHandler(const net::ConnectionContext& context,
                                                                  std::shared_ptr<net::PushChannel> channel) {
  return MakeConnection(shared_, context, std::move(channel));
}

net::HandlerFactory StreamServer::Factory() {
  return [shared = shared_](const net::ConnectionContext& context, std::shared_ptr<net::PushChannel> channel) {
    return std::shared_ptr<net::ConnectionHandler>(MakeConnection(shared, context, std::move(channel)));
  };
}

void StreamServer::LivePublished(const std::string& experiment, const service::LivePublication& publication) {
  shared_->frames.Forget(experiment);
  if (!publication.experiment) return;
  auto update = std::make_shared<LiveUpdate>();
  update->experiment = experiment;
  update->sequence = ++shared_->live_sequence;
  update->copy = publication.experiment;
  update->live = publication.live;
  const double age_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - publication.acknowledged_at).count();
  update->received_server_time_s = shared_->now() - std::max(0.0, age_s);
  {
    ts::MutexLock lock(shared_->live_mu);
    shared_->live_newest[experiment] = update;
  }
  // The rest on the streaming lane, not under the service's append lock, on the newest publication
  // then (those it overtook are skipped: their copies are not held, their models not built).
  shared_->post([shared = shared_, experiment] {
    std::shared_ptr<LiveUpdate> newest;
    {
      ts::MutexLock lock(shared->live_mu);
      auto it = shared->live_newest.find(experiment);
      if (it == shared->live_newest.end()) return;  // taken by an earlier task
      newest = std::move(it->second);
      shared->live_newest.erase(it);
    }
    newest->keyframe_times_s = service::KeyframeTimes(*newest->copy);
    const core::Range span = core::RecordSpan(*newest->copy);
    newest->start_s = span.min;
    newest->end_s = span.max;
    shared->hub.Extend(newest->experiment, SessionRecord{span.min, span.max, newest->keyframe_times_s, newest->live});
    std::vector<std::shared_ptr<StreamConnection>> alive;
    {
      ts::MutexLock lock(shared->connections_mu);
      for (const auto& weak : shared->connections) {
        if (auto c = weak.lock()) alive.push_back(std::move(c));
      }
    }
    for (const auto& c : alive) c->OnLive(*newest);
  });
}

void StreamServer::Shutdown() { shared_->ticker.Stop(); }

void StreamServer::ExperimentChanged(const std::string& experiment) { shared_->frames.Forget(experiment); }

metrics::StreamFacts StreamServer::facts() const { return StreamFactsOf(*shared_); }
std::size_t StreamServer::scenes() const { return shared_->scenes.load(); }
std::size_t StreamServer::sessions() const { return shared_->hub.size(); }
std::uint64_t StreamServer::keyframes_sent() const { return shared_->keyframes_sent.load(); }
std::uint64_t StreamServer::frames_computed() const { return shared_->frames.computed(); }

}  // namespace ts::stream
