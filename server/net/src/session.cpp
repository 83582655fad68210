#include "ts/net/session.h"

#include <google/protobuf/descriptor.h>
#include <google/protobuf/message.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <optional>
#include <vector>

#include "session_text.h"
#include "ts/net/connection_registry.h"
#include "ts/transport/tls_context.h"

namespace ts::net {
namespace {

namespace asio = boost::asio;
using Clock = std::chrono::steady_clock;
using internal::CutErrorText;
using internal::Mib;
using internal::Outcome;

std::string PeerOf(const asio::ip::tcp::socket& socket) {
  boost::system::error_code ec;
  const auto ep = socket.remote_endpoint(ec);
  if (ec) return "unknown";
  return ep.address().to_string() + ":" + std::to_string(ep.port());
}

std::string Seconds(std::chrono::milliseconds d) {
  const auto ms = d.count();
  return ms % 1000 == 0 ? std::to_string(ms / 1000) + " s" : std::to_string(ms) + " ms";
}

// The first string field of `message` (recursively; `bytes` fields are data, not strings) longer
// than `max`, as an InvalidArgument naming its path below the request ("experiment",
// "spec.fields"); OK when there is none.
Status CheckStrings(const google::protobuf::Message& message, std::size_t max, const std::string& prefix,
                    std::string* field) {
  using google::protobuf::FieldDescriptor;
  const auto* reflection = message.GetReflection();
  std::vector<const FieldDescriptor*> fields;
  reflection->ListFields(message, &fields);
  for (const FieldDescriptor* f : fields) {
    const std::string name = prefix + std::string(f->name());
    if (f->type() == FieldDescriptor::TYPE_STRING) {
      const int n = f->is_repeated() ? reflection->FieldSize(message, f) : 1;
      for (int i = 0; i < n; ++i) {
        std::string scratch;
        const std::string& value = f->is_repeated() ? reflection->GetRepeatedStringReference(message, f, i, &scratch)
                                                    : reflection->GetStringReference(message, f, &scratch);
        if (value.size() > max) {
          *field = name;
          return Status::InvalidArgument(name + " is " + std::to_string(value.size()) +
                                         " bytes long: a string of a request may have at most " + std::to_string(max) +
                                         " bytes (--max-string-bytes)");
        }
      }
    } else if (f->type() == FieldDescriptor::TYPE_MESSAGE) {
      const int n = f->is_repeated() ? reflection->FieldSize(message, f) : 1;
      for (int i = 0; i < n; ++i) {
        const auto& sub = f->is_repeated() ? reflection->GetRepeatedMessage(message, f, i) : reflection->GetMessage(message, f);
        TS_RETURN_IF_ERROR(CheckStrings(sub, max, name + ".", field));
      }
    }
  }
  return Status::Ok();
}

// `envelope`'s strings checked, the path named below its body message ("experiment").
Status CheckRequestStrings(const v1::Envelope& envelope, std::size_t max, std::string* field) {
  using google::protobuf::FieldDescriptor;
  const auto* reflection = envelope.GetReflection();
  std::vector<const FieldDescriptor*> fields;
  reflection->ListFields(envelope, &fields);
  for (const FieldDescriptor* f : fields) {
    if (f->type() == FieldDescriptor::TYPE_MESSAGE && !f->is_repeated()) {
      TS_RETURN_IF_ERROR(CheckStrings(reflection->GetMessage(envelope, f), max, "", field));
    }
  }
  return Status::Ok();
}

}  // namespace

Session::Session(asio::ip::tcp::socket socket, HandlerFactory factory, std::shared_ptr<const SessionOptions> options,
                 std::shared_ptr<ConnectionRegistry> registry)
    : Session(MakeTcpTransport(std::move(socket), options->tls), std::move(factory), options, std::move(registry)) {}

Session::Session(std::shared_ptr<SessionTransport> transport, HandlerFactory factory,
                 std::shared_ptr<const SessionOptions> options, std::shared_ptr<ConnectionRegistry> registry)
    : transport_(std::move(transport)),
      timer_(executor()),
      message_timer_(executor()),
      factory_(std::move(factory)),
      options_(std::move(options)),
      registry_(std::move(registry)),
      peer_(PeerOf(transport_->socket())),
      decoder_(options_->max_message_bytes) {
  // Replies are small and awaited; without this, one sent while a keyframe's tail is unacknowledged
  // waits for the peer's (possibly delayed) ACK.
  boost::system::error_code ignored;
  transport_->socket().set_option(asio::ip::tcp::no_delay(true), ignored);
}

// A second descriptor of the socket, registered with the bulk io_context (its own epoll set). On
// any failure the session simply writes everything on the network threads.
void Session::OpenBulkLane() {
  const int fd = ::dup(transport_->socket().native_handle());
  if (fd < 0) return;
  boost::system::error_code ec;
  const auto protocol = transport_->socket().local_endpoint(ec).protocol();
  if (ec) {
    ::close(fd);
    return;
  }
  auto socket = std::make_unique<asio::ip::tcp::socket>(asio::make_strand(*options_->bulk_io()));
  socket->assign(protocol, fd, ec);
  if (ec) {
    ::close(fd);
    return;
  }
  bulk_socket_ = std::move(socket);
}

Session::~Session() {
  if (handler_) handler_->Closed();
  registry_->Remove(this);
  ReleaseInbound();
  ts::MutexLock lock(write_mu_);
  ReleaseQueuedLocked(queued_bytes_);
}

void Session::Start() {
  const auto added = registry_->Add(shared_from_this(), options_->max_connections);
  if (added != ConnectionRegistry::Added::kYes) {
    // Shutting down, or at the connection limit: refuse, with a reason the client can show.
    const std::string reason =
        added == ConnectionRegistry::Added::kClosed
            ? std::string("the server is shutting down")
            : "the server is at its limit of " + std::to_string(options_->max_connections) +
                  " connections (--max-connections): try again later";
    asio::post(executor(), [self = shared_from_this(), reason] {
      if (self->transport_->tls_pending()) {
        self->CloseNow();  // nothing can be said before the TLS handshake
        return;
      }
      // What the client sent already is read first: closing with it unread would reset the
      // connection and could destroy the answer before the client reads it.
      boost::system::error_code ignored;
      auto& socket = self->transport_->socket();
      std::vector<char> unread(std::min<std::size_t>(socket.available(ignored), kReadBufferBytes));
      if (!unread.empty()) (void)socket.receive(asio::buffer(unread), 0, ignored);
      self->transport_ready_ = true;
      self->SendLocal(proto::MakeErrorReply(0, Status::Unavailable(reason)), "connect", "");
      self->BeginClose(reason);
    });
    return;
  }
  if (options_->bulk_io && transport_->raw_socket()) OpenBulkLane();
  asio::post(executor(), [self = shared_from_this()] {
    self->ArmTimer(self->options_->handshake_timeout);
    if (self->transport_->tls_pending()) {
      self->ExpectTls();
      return;
    }
    self->transport_ready_ = true;
    self->Pump();
  });
}

void Session::Drain() {
  asio::post(executor(), [self = shared_from_this()] { self->BeginClose("the server is shutting down"); });
}

void Session::Stop() {
  asio::post(executor(), [self = shared_from_this()] { self->CloseNow(); });
}

void Session::Reauthenticate() {
  asio::post(executor(), [self = shared_from_this()] {
    if (self->phase_ != Phase::kReady || !self->options_->authenticate) return;
    Result<auth::Grant> granted = Status::Internal("the token check failed");
    try {
      granted = self->options_->authenticate(self->token_);
    } catch (const std::exception& e) {
      granted = Status::Internal(std::string("the token check failed: ") + e.what());
    }
    if (granted.ok() && auth::Allows(granted->role, self->role_)) return;
    const std::string why = granted.ok()
                                ? "now grants role " + std::string(auth::RoleName(granted->role)) +
                                      ", less than this connection's " + std::string(auth::RoleName(self->role_))
                                : "is no longer valid (" + granted.status().message() + ")";
    self->SendLocal(proto::MakeErrorReply(0,
                                          Status::PermissionDenied("the server reread its tokens: this connection's "
                                                                   "token " +
                                                                   why + "; connect again with a valid one"),
                                          "token"),
                    "token", "");
    self->BeginClose("token withdrawn");
  });
}

// A TLS port: a first byte that is not a TLS handshake record (22) comes from a plain-text
// client, which is told so in plain text; otherwise the TLS handshake, then the protocol.
void Session::ExpectTls() {
  transport_->socket().async_wait(
      asio::socket_base::wait_read, [self = shared_from_this()](const boost::system::error_code& ec) {
        if (self->phase_ == Phase::kClosed) return;
        unsigned char first = 0;
        boost::system::error_code peek_ec;
        const std::size_t n =
            ec ? 0
               : self->transport_->socket().receive(asio::buffer(&first, 1), asio::socket_base::message_peek, peek_ec);
        if (ec || peek_ec || n == 0) {
          self->CloseNow();
          return;
        }
        if (first != kTlsHandshakeRecord) {
          self->RefusePlainText();
          return;
        }
        self->transport_->AsyncHandshake([self](const boost::system::error_code& hs) {
          if (self->phase_ == Phase::kClosed) return;
          if (hs) {
            self->Log("tls", "", 0, transport::TlsErrorText(hs));
            self->CloseNow();
            return;
          }
          self->transport_ready_ = true;
          self->Pump();
        });
      });
}

void Session::RefusePlainText() {
  // What the client sent (its Hello) is read first: closing with it unread would reset the
  // connection and could destroy the answer before the client reads it.
  boost::system::error_code ignored;
  std::vector<char> unread(std::min<std::size_t>(transport_->socket().available(ignored), kReadBufferBytes));
  if (!unread.empty()) (void)transport_->socket().receive(asio::buffer(unread), 0, ignored);
  auto frame = proto::EncodeFrame(proto::MakeErrorReply(
      0, Status::Unavailable("this server speaks TLS: connect with TLS (the CLI's and viewer's --tls)"), "tls"));
  auto bytes = std::make_shared<std::string>(frame.ok() ? std::move(frame).value() : std::string());
  Log("connect", "", 0, "plain text on a TLS port");
  asio::async_write(transport_->socket(), asio::buffer(*bytes),
                    [self = shared_from_this(), bytes](const boost::system::error_code&, std::size_t) {
                      boost::system::error_code e;
                      self->transport_->socket().shutdown(asio::ip::tcp::socket::shutdown_send, e);
                      self->CloseNow();
                    });
}

// Moves the session forward after any event: dispatches decoded messages while there is room, then
// reads more only when nothing decoded is waiting and the send queue has room (backpressure).
void Session::Pump() {
  if (phase_ == Phase::kClosed || !transport_ready_) return;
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
  if ((decoder_.failed() || !refused_.ok()) && !decoder_.has_message()) {
    const Status error = decoder_.failed() ? decoder_.status() : refused_;
    SendLocal(proto::MakeErrorReply(0, error), "stream", "");
    BeginClose(error.message());
    return;
  }
  if (peer_finished_ && !decoder_.has_message()) {
    if (decoder_.buffered_bytes() > 0) {
      // The client's side ended inside a message: say so (it may still be reading), then close.
      SendLocal(proto::MakeErrorReply(
                    0, Status::InvalidArgument("framing error: the stream ended inside a message (" +
                                               std::to_string(decoder_.buffered_bytes()) + " bytes of it received)")),
                "stream", "");
    }
    BeginClose("the client closed its side");  // answers what is in flight, then closes
    return;
  }
  if (!decoder_.has_message() && decoder_.buffered_bytes() == 0 && !decoder_.failed() && refused_.ok() &&
      inbound_peak_ > kFreeInboundBytes) {
    // A big message was taken out: its buffer's capacity goes with a fresh decoder.
    decoder_ = proto::FrameDecoder(options_->max_message_bytes);
    inbound_peak_ = 0;
  }
  if (!reading_ && !peer_finished_ && !decoder_.has_message() && HasRoom()) {
    DoRead();
  } else if (!reading_ && !peer_finished_ && !watching_) {
    WatchForClose();
  }
}

// Reading is paused (backpressure), yet a client that leaves must be seen: a flood of pipelined
// requests followed by a close would otherwise keep the server computing for nobody until the first
// reply fails. Readiness with nothing to read is the end of the stream; a reset is a close.
void Session::WatchForClose() {
  watching_ = true;
  transport_->socket().async_wait(
      asio::ip::tcp::socket::wait_read,
      [self = shared_from_this()](const boost::system::error_code& ec) { self->OnWatch(ec); });
}

void Session::OnWatch(const boost::system::error_code& ec) {
  watching_ = false;
  if (ec || phase_ == Phase::kClosed || reading_ || peer_finished_) return;
  char byte = 0;
  const ssize_t n = ::recv(transport_->socket().native_handle(), &byte, 1, MSG_PEEK | MSG_DONTWAIT);
  if (n == 0) {
    peer_finished_ = true;  // as OnRead's end of stream: answer what is in flight, then close
    Pump();
  } else if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) {
    CloseNow();
  }
  // Bytes waiting: the next read takes them once there is room (the next Pump watches again).
}

void Session::Handle(v1::Envelope message) {
  std::string field;
  if (Status strings = CheckRequestStrings(message, options_->max_string_bytes, &field); !strings.ok()) {
    SendLocal(proto::MakeErrorReply(message.request_id(), strings, field), std::string(proto::KindName(message)), "");
    if (phase_ == Phase::kAwaitingHello) BeginClose("no hello");
    return;
  }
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
  ConnectionContext context{peer_, auth::Role::kRead, ""};
  if (options_->authenticate) {
    Result<auth::Grant> granted = Status::Internal("the token check failed");
    try {
      granted = options_->authenticate(message.hello().token());
    } catch (const std::exception& e) {
      granted = Status::Internal(std::string("the token check failed: ") + e.what());
    }
    if (!granted.ok()) {
      SendLocal(proto::MakeErrorReply(id, Status::PermissionDenied(granted.status().message()), "token"), "hello", "");
      BeginClose("token refused");
      return;
    }
    context.role = granted->role;
    context.token_id = granted->token_id;
  }
  unauthenticated_ = context.role == auth::Role::kNone;
  token_ = message.hello().token();
  role_ = context.role;
  ready_at_ = Clock::now();
  try {
    handler_ = factory_(context, MakeChannel(shared_from_this()));
    abandon_ = handler_;
  } catch (const std::exception& e) {
    SendLocal(proto::MakeErrorReply(id, Status::Internal(std::string("cannot serve this connection: ") + e.what())),
              "hello", "");
    BeginClose("no handler");
    return;
  }
  v1::Envelope reply;
  reply.set_request_id(id);
  reply.mutable_hello_reply()->set_protocol_version(proto::kProtocolVersion);
  reply.mutable_hello_reply()->set_server_version(options_->server_version);
  reply.mutable_hello_reply()->set_role(std::string(auth::RoleName(context.role)));
  phase_ = Phase::kReady;
  {
    ts::MutexLock lock(write_mu_);
    accepting_pushes_ = true;
  }
  Touch();
  ArmTimer(unauthenticated_ ? std::min(options_->idle_timeout, options_->unauthenticated_timeout)
                            : options_->idle_timeout);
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
    CutErrorText(reply, kMaxEchoedBytes);
    auto frame = proto::EncodeFrame(reply, self->options_->max_message_bytes);
    if (!frame.ok()) {
      reply = proto::MakeErrorReply(id, frame.status());
      frame = proto::EncodeFrame(reply);
    }
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - started).count();
    self->Log(kind, experiment, ms, Outcome(reply));
    std::string bytes = frame.ok() ? std::move(frame).value() : std::string();
    asio::post(self->executor(),
               [self, id, bytes = std::move(bytes)]() mutable { self->OnReply(id, std::move(bytes)); });
  };
  try {
    handler_->Handle(std::move(message), std::move(done));
  } catch (const std::exception& e) {
    --in_service_;
    SendLocal(proto::MakeErrorReply(id, Status::Internal(std::string("the request could not be queued: ") + e.what())),
              kind, experiment);
  }
}

bool Session::AccountInbound() {
  const std::size_t held = decoder_.buffered_bytes() + transport_->buffered_bytes();
  inbound_peak_ = std::max(inbound_peak_, held);
  if (held == 0) {
    if (message_started_) {
      message_started_ = false;
      message_timer_.cancel();
    }
  } else if (!message_started_) {
    message_started_ = true;
    message_timer_.expires_after(options_->message_timeout);
    message_timer_.async_wait([self = shared_from_this()](const boost::system::error_code& ec) {
      if (!ec) self->OnMessageTimer();
    });
  }
  const auto& budget = options_->inbound_budget;
  if (!budget) return true;
  const std::size_t want = held > kFreeInboundBytes ? held - kFreeInboundBytes : 0;
  if (want <= inbound_charged_) {
    budget->Release(inbound_charged_ - want);
    inbound_charged_ = want;
    return true;
  }
  if (budget->TryCharge(want - inbound_charged_)) {
    inbound_charged_ = want;
    return true;
  }
  SendLocal(proto::MakeErrorReply(
                0, Status::ResourceExhausted("the server's buffer for unfinished messages is full (its limit is " +
                                             Mib(budget->limit()) + ", " + budget->flag() + "): a message of which " +
                                             std::to_string(held) + " bytes came is refused")),
            "stream", "");
  BeginClose("the buffer for unfinished messages is full");
  ReleaseInbound();
  return false;
}

// Lets go of the unfinished message (the decoder is renewed: its buffer is freed) and its charge.
// Messages decoded before it are answered by the close, which has begun (or finished) by now.
void Session::ReleaseInbound() {
  if (inbound_charged_ > 0) options_->inbound_budget->Release(inbound_charged_);
  inbound_charged_ = 0;
  if (decoder_.buffered_bytes() > 0 && !decoder_.has_message()) decoder_ = proto::FrameDecoder(options_->max_message_bytes);
  message_started_ = false;
  message_timer_.cancel();
}

void Session::OnMessageTimer() {
  if (phase_ != Phase::kAwaitingHello && phase_ != Phase::kReady) return;
  if (!message_started_ || message_timer_.expiry() > asio::steady_timer::clock_type::now()) return;
  if (!reading_) {
    // The server paused reading (backpressure): the client could not finish; not its time.
    message_timer_.expires_after(options_->message_timeout);
    message_timer_.async_wait([self = shared_from_this()](const boost::system::error_code& ec) {
      if (!ec) self->OnMessageTimer();
    });
    return;
  }
  SendLocal(proto::MakeErrorReply(
                0, Status::Unavailable("a message must arrive whole within " + Seconds(options_->message_timeout) +
                                       " of its first byte (--message-timeout): " +
                                       std::to_string(decoder_.buffered_bytes() + transport_->buffered_bytes()) +
                                       " bytes of it came")),
            "timeout", "");
  BeginClose("message timeout");
  ReleaseInbound();
}

void Session::DoRead() {
  reading_ = true;
  transport_->AsyncRead([self = shared_from_this()](const boost::system::error_code& ec, std::string_view framed,
                                                    Status refused) { self->OnRead(ec, framed, refused); });
}

void Session::OnRead(const boost::system::error_code& ec, std::string_view framed, const Status& refused) {
  reading_ = false;
  if (phase_ == Phase::kClosed) return;
  if (!ec && !refused.ok()) {
    // What the transport refused (a WebSocket text message, one over the limit) is answered as a
    // framing error is, by Pump: the messages before it first, then the error, then the close.
    refused_ = refused;
    ReleaseInbound();
    Pump();
    return;
  }
  if (ec == asio::error::eof) {
    // The client has said all it will; answer what it asked, then close.
    peer_finished_ = true;
    (void)decoder_.Feed(framed);
    if (!AccountInbound()) return;
    Pump();
    return;
  }
  if (ec) {
    CloseNow();
    return;
  }
  // A framing error is reported by Pump through decoder_.failed().
  (void)decoder_.Feed(framed);
  if (!AccountInbound()) return;
  if (phase_ == Phase::kReady) Touch();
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
  if (!transport_ready_) {
    CloseNow();  // the TLS handshake did not finish in time: nothing can be said on this stream
    return;
  }
  switch (phase_) {
    case Phase::kAwaitingHello:
      SendLocal(proto::MakeErrorReply(0, Status::Unavailable("no hello within " + Seconds(options_->handshake_timeout)),
                                      "hello"),
                "timeout", "");
      BeginClose("handshake timeout");
      return;
    case Phase::kReady:
      if (unauthenticated_ && Clock::now() - ready_at_ >= options_->unauthenticated_timeout) {
        SendLocal(proto::MakeErrorReply(0, Status::Unavailable("a connection without a token (role none) is closed " +
                                                               Seconds(options_->unauthenticated_timeout) +
                                                               " after its hello (--unauthenticated-timeout)"),
                                        "token"),
                  "timeout", "");
        BeginClose("unauthenticated timeout");
        return;
      }
      if (const auto idle_since = Clock::now() - LastActivity(); idle_since < options_->idle_timeout) {
        auto next = std::chrono::duration_cast<std::chrono::milliseconds>(options_->idle_timeout - idle_since);
        if (unauthenticated_) {
          next = std::min(next, std::chrono::duration_cast<std::chrono::milliseconds>(
                                    ready_at_ + options_->unauthenticated_timeout - Clock::now()));
        }
        ArmTimer(next + std::chrono::milliseconds(1));
        return;
      }
      if (in_service_ > 0) {
        ArmTimer(options_->idle_timeout);  // computing a reply is not idleness
        return;
      }
      if (Writing()) {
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
  // Streams stop here; replies in flight still go out.
  DropPushes();
  if (auto handler = std::move(handler_)) handler->Closed();
  ArmTimer(options_->close_grace);
  Pump();
}

void Session::MaybeFinishClose() {
  if (phase_ != Phase::kClosing || in_service_ > 0) return;
  bool idle = false;
  {
    ts::MutexLock lock(write_mu_);
    idle = send_queue_.empty() && !writing_;
  }
  if (idle) CloseNow();
}

void Session::CloseNow() {
  if (phase_ == Phase::kClosed) return;
  phase_ = Phase::kClosed;
  std::deque<std::string> unsent;  // freed outside the lock
  {
    ts::MutexLock lock(write_mu_);
    write_closed_ = true;
    // What the client never read is let go of now, not when the last reference goes.
    for (const std::string& frame : send_queue_) ReleaseQueuedLocked(frame.size());
    unsent.swap(send_queue_);
  }
  timer_.cancel();
  ReleaseInbound();
  transport_->Close();  // shuts the socket down: a bulk write in flight fails at once
  if (bulk_socket_) {
    asio::post(bulk_socket_->get_executor(), [self = shared_from_this()] {
      boost::system::error_code ignored;
      self->bulk_socket_->close(ignored);
    });
  }
  // writing_frames_ and writing_parts_ are left alone: a write that was in flight still refers to
  // them until its (aborted) completion runs, on either lane.
  DropPushes();
  if (auto handler = std::move(handler_)) handler->Closed();
  // Nobody reads this connection's replies any more: the work still queued for it can go.
  if (auto handler = abandon_.lock()) handler->Abandoned();
  abandon_.reset();
  registry_->Remove(this);
}

void Session::Log(std::string kind, std::string experiment, double duration_ms, std::string outcome) const {
  if (!options_->log && !options_->observe) return;
  const RequestLogEntry entry{
      std::chrono::system_clock::now(), peer_, std::move(kind), std::move(experiment), duration_ms, std::move(outcome)};
  if (options_->observe) options_->observe(entry);
  if (options_->log) options_->log(FormatRequestLog(entry));
}

}  // namespace ts::net
