#include "ts/net/session.h"

#include "ts/net/connection_registry.h"

namespace ts::net {
namespace {

namespace asio = boost::asio;
using Clock = std::chrono::steady_clock;

std::string PeerOf(const asio::ip::tcp::socket& socket) {
  boost::system::error_code ec;
  const auto ep = socket.remote_endpoint(ec);
  if (ec) return "unknown";
  return ep.address().to_string() + ":" + std::to_string(ep.port());
}

std::string Outcome(const v1::Envelope& reply) {
  return reply.has_error() ? std::string(proto::ErrorCodeName(reply.error().code())) : "ok";
}

std::string Seconds(std::chrono::milliseconds d) {
  const auto ms = d.count();
  return ms % 1000 == 0 ? std::to_string(ms / 1000) + " s" : std::to_string(ms) + " ms";
}

}  // namespace

Session::Session(asio::ip::tcp::socket socket, RequestHandler handler, std::shared_ptr<const SessionOptions> options,
                 std::shared_ptr<ConnectionRegistry> registry)
    : socket_(std::move(socket)),
      timer_(socket_.get_executor()),
      handler_(std::move(handler)),
      options_(std::move(options)),
      registry_(std::move(registry)),
      peer_(PeerOf(socket_)),
      decoder_(options_->max_message_bytes) {}

Session::~Session() { registry_->Remove(this); }

void Session::Start() {
  if (!registry_->Add(shared_from_this())) {
    // The server is shutting down: refuse, with a reason the client can show.
    asio::post(socket_.get_executor(), [self = shared_from_this()] {
      self->SendLocal(proto::MakeErrorReply(0, Status::Unavailable("the server is shutting down")), "connect", "");
      self->BeginClose("the server is shutting down");
    });
    return;
  }
  asio::post(socket_.get_executor(), [self = shared_from_this()] {
    self->ArmTimer(self->options_->handshake_timeout);
    self->Pump();
  });
}

void Session::Drain() {
  asio::post(socket_.get_executor(), [self = shared_from_this()] { self->BeginClose("the server is shutting down"); });
}

void Session::Stop() {
  asio::post(socket_.get_executor(), [self = shared_from_this()] { self->CloseNow(); });
}

// Moves the session forward after any event: dispatches decoded messages while there is room, then
// reads more only when nothing decoded is waiting and the send queue has room (backpressure).
void Session::Pump() {
  if (phase_ == Phase::kClosed) return;
  while (phase_ != Phase::kClosing && decoder_.has_message() && HasRoom()) Handle(*decoder_.Next());
  if (phase_ == Phase::kClosing) {
    // Requests that arrived after the close began still get an answer.
    while (auto late = decoder_.Next()) {
      SendLocal(
          proto::MakeErrorReply(late->request_id(), Status::Unavailable("the connection is closing: " + close_reason_)),
          std::string(proto::KindName(*late)), proto::ExperimentOf(*late));
    }
    MaybeFinishClose();
    return;
  }
  if (decoder_.failed() && !decoder_.has_message()) {
    SendLocal(proto::MakeErrorReply(0, decoder_.status()), "stream", "");
    BeginClose(decoder_.status().message());
    return;
  }
  if (peer_finished_ && !decoder_.has_message()) {
    BeginClose("the client closed its side");  // answers what is in flight, then closes
    return;
  }
  if (!reading_ && !peer_finished_ && !decoder_.has_message() && HasRoom()) DoRead();
}

void Session::Handle(v1::Envelope message) {
  if (phase_ == Phase::kAwaitingHello) {
    Greet(message);
    return;
  }
  if (message.has_hello()) {
    SendLocal(
        proto::MakeErrorReply(message.request_id(), Status::InvalidArgument("hello was already received"), "hello"),
        "hello", "");
    return;
  }
  Dispatch(std::move(message));
}

void Session::Greet(const v1::Envelope& message) {
  const std::uint64_t id = message.request_id();
  if (!message.has_hello()) {
    SendLocal(proto::MakeErrorReply(id,
                                    Status::InvalidArgument("the first message must be hello, not " +
                                                            std::string(proto::KindName(message))),
                                    "body"),
              std::string(proto::KindName(message)), proto::ExperimentOf(message));
    BeginClose("no hello");
    return;
  }
  const std::uint32_t version = message.hello().protocol_version();
  if (version != proto::kProtocolVersion) {
    SendLocal(proto::MakeErrorReply(id,
                                    Status::InvalidArgument("protocol version " + std::to_string(version) +
                                                            " is not supported: this server speaks version " +
                                                            std::to_string(proto::kProtocolVersion)),
                                    "protocol_version"),
              "hello", "");
    BeginClose("protocol version mismatch");
    return;
  }
  v1::Envelope reply;
  reply.set_request_id(id);
  reply.mutable_hello_reply()->set_protocol_version(proto::kProtocolVersion);
  reply.mutable_hello_reply()->set_server_version(options_->server_version);
  phase_ = Phase::kReady;
  ArmTimer(options_->idle_timeout);
  SendLocal(reply, "hello", "");
}

void Session::Dispatch(v1::Envelope message) {
  const std::uint64_t id = message.request_id();
  std::string kind(proto::KindName(message));
  std::string experiment = proto::ExperimentOf(message);
  ++in_service_;
  // `done` may run on any thread: it frames the reply there (keeping big serializations off the
  // network threads), logs, and posts the bytes back to this session's strand.
  auto done = [self = shared_from_this(), id, kind, experiment, started = Clock::now()](v1::Envelope reply) {
    reply.set_request_id(id);
    auto frame = proto::EncodeFrame(reply, self->options_->max_message_bytes);
    if (!frame.ok()) {
      reply = proto::MakeErrorReply(id, frame.status());
      frame = proto::EncodeFrame(reply);
    }
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - started).count();
    self->Log(kind, experiment, ms, Outcome(reply));
    std::string bytes = frame.ok() ? std::move(frame).value() : std::string();
    asio::post(self->socket_.get_executor(),
               [self, bytes = std::move(bytes)]() mutable { self->OnReply(std::move(bytes)); });
  };
  try {
    handler_(std::move(message), std::move(done));
  } catch (const std::exception& e) {
    --in_service_;
    SendLocal(proto::MakeErrorReply(id, Status::Internal(std::string("the request could not be queued: ") + e.what())),
              kind, experiment);
  }
}

void Session::OnReply(std::string frame) {
  --in_service_;
  if (phase_ == Phase::kClosed) return;
  if (!frame.empty()) Enqueue(std::move(frame));
  Pump();
}

void Session::SendLocal(const v1::Envelope& reply, std::string kind, std::string experiment) {
  if (phase_ == Phase::kClosed) return;
  auto frame = proto::EncodeFrame(reply, options_->max_message_bytes);
  Log(std::move(kind), std::move(experiment), 0.0, Outcome(reply));
  if (frame.ok()) Enqueue(std::move(frame).value());
}

void Session::Enqueue(std::string frame) {
  send_queue_.push_back(std::move(frame));
  if (!writing_) DoWrite();
}

void Session::DoRead() {
  reading_ = true;
  socket_.async_read_some(
      asio::buffer(read_buffer_),
      [self = shared_from_this()](const boost::system::error_code& ec, std::size_t n) { self->OnRead(ec, n); });
}

void Session::OnRead(const boost::system::error_code& ec, std::size_t n) {
  reading_ = false;
  if (phase_ == Phase::kClosed) return;
  if (ec == asio::error::eof) {
    // The client has said all it will; answer what it asked, then close.
    peer_finished_ = true;
    (void)decoder_.Feed(std::string_view(read_buffer_.data(), n));
    Pump();
    return;
  }
  if (ec) {
    CloseNow();
    return;
  }
  // A framing error is reported by Pump through decoder_.failed().
  (void)decoder_.Feed(std::string_view(read_buffer_.data(), n));
  if (phase_ == Phase::kReady) ArmTimer(options_->idle_timeout);
  Pump();
}

void Session::DoWrite() {
  writing_ = true;
  asio::async_write(
      socket_, asio::buffer(send_queue_.front()),
      [self = shared_from_this()](const boost::system::error_code& ec, std::size_t) { self->OnWrite(ec); });
}

void Session::OnWrite(const boost::system::error_code& ec) {
  writing_ = false;
  if (phase_ == Phase::kClosed) return;
  if (ec) {
    CloseNow();
    return;
  }
  send_queue_.pop_front();
  if (phase_ == Phase::kReady) ArmTimer(options_->idle_timeout);
  if (!send_queue_.empty()) DoWrite();
  Pump();
}

void Session::ArmTimer(std::chrono::milliseconds after) {
  timer_.expires_after(after);
  timer_.async_wait([self = shared_from_this()](const boost::system::error_code& ec) {
    if (!ec) self->OnTimer();
  });
}

void Session::OnTimer() {
  // A wait that completed just before the timer was re-armed is stale: the new wait is pending.
  if (phase_ == Phase::kClosed || timer_.expiry() > asio::steady_timer::clock_type::now()) return;
  switch (phase_) {
    case Phase::kAwaitingHello:
      SendLocal(proto::MakeErrorReply(0, Status::Unavailable("no hello within " + Seconds(options_->handshake_timeout)),
                                      "hello"),
                "timeout", "");
      BeginClose("handshake timeout");
      return;
    case Phase::kReady:
      if (in_service_ > 0) {
        ArmTimer(options_->idle_timeout);  // computing a reply is not idleness
        return;
      }
      if (writing_) {
        CloseNow();  // the client has not read a reply for a whole idle period
        return;
      }
      SendLocal(proto::MakeErrorReply(0, Status::Unavailable("closing the connection after " +
                                                             Seconds(options_->idle_timeout) + " idle")),
                "timeout", "");
      BeginClose("idle timeout");
      return;
    case Phase::kClosing:
      CloseNow();  // in-flight replies did not finish within close_grace
      return;
    case Phase::kClosed:
      return;
  }
}

void Session::BeginClose(std::string reason) {
  if (phase_ == Phase::kClosing || phase_ == Phase::kClosed) return;
  phase_ = Phase::kClosing;
  close_reason_ = std::move(reason);
  ArmTimer(options_->close_grace);
  Pump();
}

void Session::MaybeFinishClose() {
  if (phase_ == Phase::kClosing && in_service_ == 0 && send_queue_.empty() && !writing_) CloseNow();
}

void Session::CloseNow() {
  if (phase_ == Phase::kClosed) return;
  phase_ = Phase::kClosed;
  boost::system::error_code ignored;
  timer_.cancel();
  socket_.shutdown(asio::ip::tcp::socket::shutdown_both, ignored);
  socket_.close(ignored);
  // send_queue_ is left alone: a write that was in flight still refers to its front until its
  // (aborted) completion runs.
  registry_->Remove(this);
}

void Session::Log(std::string kind, std::string experiment, double duration_ms, std::string outcome) const {
  if (!options_->log) return;
  options_->log(FormatRequestLog({std::chrono::system_clock::now(), peer_, std::move(kind), std::move(experiment),
                                  duration_ms, std::move(outcome)}));
}

}  // namespace ts::net
