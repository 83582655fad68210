#include "wire_connection.h"

#include "ts/proto/envelope.h"
#include "ts/transport/tls_context.h"

namespace ts::client::internal {
namespace {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;

std::string Millis(Clock::duration d) {
  return std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(d).count()) + " ms";
}

}  // namespace

WireConnection::WireConnection(PushHandler on_push, std::size_t max_message_bytes)
    : socket_(io_), on_push_(std::move(on_push)), decoder_(max_message_bytes) {}

WireConnection::~WireConnection() { Close(); }

Result<std::unique_ptr<WireConnection>> WireConnection::Open(const std::string& host, std::uint16_t port,
                                                             const WireOptions& options, PushHandler on_push) {
  try {
    const auto deadline = Clock::now() + options.connect_timeout;
    std::unique_ptr<WireConnection> c(new WireConnection(std::move(on_push), options.max_message_bytes));
    TS_RETURN_IF_ERROR(c->Connect(host, port, options.tls, deadline));
    c->StartReading();
    v1::Envelope hello;
    hello.mutable_hello()->set_protocol_version(proto::kProtocolVersion);
    hello.mutable_hello()->set_client_name(options.client_name);
    hello.mutable_hello()->set_token(options.token);
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    auto reply = c->Call(std::move(hello), v1::Envelope::kHelloReply, std::max(left, std::chrono::milliseconds(1)));
    if (!reply.ok()) return reply.status();
    c->server_version_ = reply->envelope.hello_reply().server_version();
    c->role_ = reply->envelope.hello_reply().role();
    return c;
  } catch (const std::exception& e) {
    return Status::Internal(std::string("client library error: ") + e.what());
  }
}

Status WireConnection::Connect(const std::string& host, std::uint16_t port, const TlsOptions& tls,
                               Clock::time_point deadline) {
  const std::string where = host + ":" + std::to_string(port);
  // Runs io_ on this thread until `done` or the deadline; on timeout cancels and drains.
  auto run_until = [&](const bool& done, const std::function<void()>& cancel) {
    while (!done && Clock::now() < deadline) {
      if (io_.run_one_until(deadline) == 0 && io_.stopped()) break;
    }
    if (done) return true;
    cancel();
    io_.restart();
    while (!done && io_.run_one() > 0) {
    }
    return false;
  };
  tcp::resolver resolver(io_);
  tcp::resolver::results_type endpoints;
  boost::system::error_code ec;
  bool done = false;
  resolver.async_resolve(host, std::to_string(port), [&](const boost::system::error_code& e, auto results) {
    ec = e;
    endpoints = std::move(results);
    done = true;
  });
  if (!run_until(done, [&] { resolver.cancel(); })) return Status::Unavailable("resolving " + host + " timed out");
  if (ec) return Status::Unavailable("cannot resolve " + host + ": " + ec.message());
  io_.restart();
  done = false;
  asio::async_connect(socket_, endpoints, [&](const boost::system::error_code& e, const tcp::endpoint&) {
    ec = e;
    done = true;
  });
  if (!run_until(done, [&] { socket_.close(ec); })) return Status::Unavailable("connecting to " + where + " timed out");
  if (ec) return Status::Unavailable("cannot connect to " + where + ": " + ec.message());
  socket_.set_option(tcp::no_delay(true), ec);
  io_.restart();
  if (!tls.enabled) {
    stream_.emplace(std::move(socket_));
    return Status::Ok();
  }
  auto context = transport::ClientTlsContext(tls.ca_file);
  if (!context.ok()) return context.status();
  tls_context_ = std::move(context).value();
  stream_.emplace(std::move(socket_), *tls_context_);
  auto* ssl_stream = stream_->tls_stream();
  // The name the certificate must carry (SNI tells the server which one is wanted).
  // SSL_set_tlsext_host_name without its macro's C cast.
  (void)SSL_ctrl(ssl_stream->native_handle(), SSL_CTRL_SET_TLSEXT_HOSTNAME, TLSEXT_NAMETYPE_host_name,
                 const_cast<char*>(host.c_str()));
  ssl_stream->set_verify_callback(asio::ssl::host_name_verification(host), ec);
  done = false;
  stream_->AsyncHandshake(transport::AnyStream::Side::client, [&](const boost::system::error_code& e) {
    ec = e;
    done = true;
  });
  if (!run_until(done, [&] { stream_->Close(); })) {
    return Status::Unavailable("the TLS handshake with " + where + " timed out (is it a TLS server?)");
  }
  if (ec) {
    // A plain server answers the ClientHello with bytes that are no TLS record, or hangs up.
    const bool plain = ec == asio::ssl::error::stream_truncated || ec == asio::error::eof ||
                       (ec.category() == asio::error::get_ssl_category() &&
                        ERR_GET_REASON(static_cast<unsigned long>(ec.value())) == SSL_R_WRONG_VERSION_NUMBER);
    return Status::Unavailable("TLS with " + where + " failed: " + transport::TlsErrorText(ec) +
                               (plain ? " (the server does not seem to speak TLS: connect without --tls)" : ""));
  }
  io_.restart();
  return Status::Ok();
}

void WireConnection::StartReading() {
  work_.emplace(io_.get_executor());
  asio::post(io_, [this] { ReadMore(); });
  reader_ = std::thread([this] {
    for (;;) {
      try {
        io_.run();
        return;
      } catch (const std::exception& e) {
        Break(Status::Internal(std::string("client library error: ") + e.what()));
      }
    }
  });
}

void WireConnection::ReadMore() {
  stream_->AsyncReadSome(asio::buffer(read_buffer_), [this](const boost::system::error_code& ec, std::size_t n) {
    if (ec) {
      Break(Status::Unavailable(ec == asio::error::eof ? "the server closed the connection"
                                                       : "receiving from the server failed: " + ec.message()));
      return;
    }
    bytes_received_ += n;
    (void)decoder_.Feed(std::string_view(read_buffer_.data(), n));
    const auto now = Clock::now();
    while (auto message = decoder_.Next()) OnMessage(std::move(*message), now);
    if (decoder_.failed()) {
      Break(Status::Unavailable("the server sent a malformed message: " + decoder_.status().message()));
      return;
    }
    ReadMore();
  });
}

void WireConnection::OnMessage(v1::Envelope message, Clock::time_point received) {
  const std::uint64_t id = message.request_id();
  if (id == 0) {
    // Id 0 carries errors about the stream itself (the server closes after one), or a push.
    if (message.has_error()) {
      Break(proto::StatusFromError(message.error()));
      return;
    }
    if (on_push_) {
      const std::size_t bytes = proto::kFrameHeaderBytes + message.ByteSizeLong();
      on_push_(std::move(message), received, bytes);
    }
    return;
  }
  {
    ts::MutexLock lock(mu_);
    auto it = waiting_.find(id);
    if (it == waiting_.end()) return;  // its caller gave up waiting
    it->second.emplace(WireReply{std::move(message), received});
  }
  replied_.notify_all();
}

void WireConnection::Break(Status why) {
  {
    ts::MutexLock lock(mu_);
    if (!broken_.ok()) return;
    broken_ = std::move(why);
    for (auto& [id, reply] : waiting_) {
      if (!reply) reply.emplace(broken_);
    }
  }
  replied_.notify_all();
  asio::post(io_, [this] {
    if (stream_) stream_->Close();
  });
}

Status WireConnection::broken() const {
  ts::MutexLock lock(mu_);
  if (closed_) return Status::Unavailable("the connection was closed");
  return broken_;
}

void WireConnection::QueueWrite(std::string frame) {
  writes_.push_back(std::move(frame));
  if (writes_.size() == 1) WriteNext();
}

void WireConnection::WriteNext() {
  stream_->AsyncWrite(asio::buffer(writes_.front()), [this](const boost::system::error_code& ec, std::size_t) {
    if (ec) {
      writes_.clear();
      Break(Status::Unavailable("sending to the server failed: " + ec.message()));
      return;
    }
    writes_.pop_front();
    if (!writes_.empty()) WriteNext();
  });
}

Result<WireReply> WireConnection::Call(v1::Envelope request, v1::Envelope::BodyCase expected,
                                       std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  const std::string kind(proto::KindName(request));
  std::uint64_t id = 0;
  {
    ts::MutexLock lock(mu_);
    if (closed_) return Status::Unavailable("the connection was closed");
    if (!broken_.ok()) return broken_;
    id = next_id_++;
    waiting_.emplace(id, std::nullopt);
  }
  request.set_request_id(id);
  auto frame = proto::EncodeFrame(request);
  if (!frame.ok()) {
    ts::MutexLock lock(mu_);
    waiting_.erase(id);
    return frame.status();
  }
  asio::post(io_, [this, frame = std::move(frame).value()]() mutable { QueueWrite(std::move(frame)); });

  ts::MutexLock lock(mu_);
  replied_.wait_until(lock, deadline, [&]() REQUIRES(mu_) { return waiting_.at(id).has_value(); });
  std::optional<Result<WireReply>> got = std::move(waiting_.at(id));
  waiting_.erase(id);
  lock.unlock();
  if (!got) return Status::Unavailable("no reply to " + kind + " within " + Millis(timeout));
  if (!got->ok()) return got->status();
  WireReply reply = std::move(*got).value();
  auto checked = CheckReply(kind, std::move(reply.envelope), expected);
  if (!checked.ok()) return checked.status();
  reply.envelope = std::move(checked).value();
  return reply;
}

Result<v1::Envelope> CheckReply(std::string_view request_kind, v1::Envelope reply, v1::Envelope::BodyCase expected) {
  if (reply.has_error()) return proto::StatusFromError(reply.error());
  if (reply.body_case() != expected) {
    return Status::Internal("the server answered " + std::string(request_kind) + " with " +
                            std::string(proto::KindName(reply)));
  }
  return reply;
}

Result<v1::Envelope> CheckReply(const v1::Envelope& request, v1::Envelope reply, v1::Envelope::BodyCase expected) {
  return CheckReply(proto::KindName(request), std::move(reply), expected);
}

void WireConnection::Close() {
  {
    ts::MutexLock lock(mu_);
    if (closed_) return;
    closed_ = true;
  }
  asio::post(io_, [this] {
    if (stream_) stream_->Close();
  });
  work_.reset();
  if (reader_.joinable()) reader_.join();
  {
    ts::MutexLock lock(mu_);
    for (auto& [id, reply] : waiting_) {
      if (!reply) reply.emplace(Status::Unavailable("the connection was closed"));
    }
  }
  replied_.notify_all();
}

}  // namespace ts::client::internal
