#include "ts/stream/stream_server.h"

#include "stream_connection.h"
#include "stream_shared.h"

namespace ts::stream {

StreamServer::StreamServer(service::Service& service, service::ExperimentCache& experiments,
                           service::FieldModelCache& models, Lanes lanes, ServerClock now, StreamOptions options)
    : shared_(std::make_shared<Shared>(service, experiments, models, std::move(lanes.requests),
                                       std::move(lanes.streaming), std::move(now), options)) {}

StreamServer::~StreamServer() = default;

std::shared_ptr<net::ConnectionHandler> StreamServer::MakeHandler(const net::ConnectionContext& context,
                                                                  std::shared_ptr<net::PushChannel> channel) {
  return std::make_shared<StreamConnection>(shared_, context, std::move(channel));
}

net::HandlerFactory StreamServer::Factory() {
  return [shared = shared_](const net::ConnectionContext& context, std::shared_ptr<net::PushChannel> channel) {
    return std::shared_ptr<net::ConnectionHandler>(
        std::make_shared<StreamConnection>(shared, context, std::move(channel)));
  };
}

void StreamServer::Shutdown() { shared_->ticker.Stop(); }

void StreamServer::ExperimentChanged(const std::string& experiment) { shared_->frames.Forget(experiment); }

std::size_t StreamServer::scenes() const { return shared_->scenes.load(); }
std::size_t StreamServer::sessions() const { return shared_->hub.size(); }
std::uint64_t StreamServer::keyframes_sent() const { return shared_->keyframes_sent.load(); }
std::uint64_t StreamServer::frames_computed() const { return shared_->frames.computed(); }

}  // namespace ts::stream
