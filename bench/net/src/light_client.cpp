#include "light_client.h"

#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "ts/proto/envelope.h"

namespace ts::bench {

Result<std::unique_ptr<LightClient>> LightClient::Connect(std::uint16_t port, std::chrono::milliseconds timeout,
                                                          Framing framing) {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return Status::Unavailable(std::string("socket: ") + std::strerror(errno));
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(port);
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd);
    return Status::Unavailable("cannot connect to 127.0.0.1:" + std::to_string(port) + ": " + why);
  }
  // As the real client library does: requests are small and must not wait for Nagle.
  const int one = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  const timeval slice{0, static_cast<suseconds_t>(std::chrono::microseconds(kWaitSlice).count())};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &slice, sizeof slice);
  std::unique_ptr<LightClient> client(new LightClient(fd, framing));
  v1::Envelope hello;
  hello.mutable_hello()->set_protocol_version(proto::kProtocolVersion);
  hello.mutable_hello()->set_client_name("ts_bench_server light client");
  auto reply = client->Call(std::move(hello), nullptr, timeout);
  if (!reply.ok()) return reply.status();
  if (!reply->has_hello_reply()) return Status::Unavailable("the server answered Hello with " + std::string(proto::KindName(*reply)));
  return client;
}

LightClient::~LightClient() {
  if (fd_ >= 0) ::close(fd_);
}

Result<std::uint64_t> LightClient::Send(v1::Envelope request) {
  const std::uint64_t id = next_id_++;
  request.set_request_id(id);
  auto frame = proto::EncodeFrame(request);
  if (!frame.ok()) return frame.status();
  std::size_t sent = 0;
  while (sent < frame->size()) {
    const ssize_t n = ::send(fd_, frame->data() + sent, frame->size() - sent, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return Status::Unavailable(std::string("sending to the server failed: ") + std::strerror(errno));
    sent += static_cast<std::size_t>(n);
  }
  return id;
}

Result<std::optional<v1::Envelope>> LightClient::Next(Clock::time_point deadline) {
  for (;;) {
    if (auto message = Ready()) return message;
    if (Status why; Failed(why)) return Status::Unavailable("the server sent a malformed frame: " + why.message());
    // A blocking read, as the raw loopback readers do (one system call per read, rather than a
    // failed read and a poll whenever the server is slower than the client); the socket's receive
    // time-out (kWaitSlice) bounds how far past `deadline` it waits.
    ssize_t n = ::recv(fd_, buffer_.data(), buffer_.size(), 0);
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      if (Clock::now() >= deadline) return std::optional<v1::Envelope>();
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n == 0) return Status::Unavailable("the server closed the connection");
    if (n < 0) return Status::Unavailable(std::string("receiving failed: ") + std::strerror(errno));
    bytes_received_.fetch_add(static_cast<std::uint64_t>(n), std::memory_order_relaxed);
    Feed(std::string_view(buffer_.data(), static_cast<std::size_t>(n)));
  }
}

std::optional<v1::Envelope> LightClient::Ready() {
  return framing_ == Framing::kParse ? decoder_.Next() : skimmer_.Next();
}

bool LightClient::Failed(Status& why) const {
  why = framing_ == Framing::kParse ? decoder_.status() : skimmer_.status();
  return !why.ok();
}

void LightClient::Feed(std::string_view bytes) {
  if (framing_ == Framing::kParse) {
    (void)decoder_.Feed(bytes);
  } else {
    (void)skimmer_.Feed(bytes);
  }
}

Result<v1::Envelope> LightClient::Call(v1::Envelope request, const PushSink& on_push, std::chrono::milliseconds timeout) {
  auto id = Send(std::move(request));
  if (!id.ok()) return id.status();
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    auto message = Next(deadline);
    if (!message.ok()) return message.status();
    if (!message->has_value()) return Status::Unavailable("no reply within " + std::to_string(timeout.count()) + " ms");
    v1::Envelope& m = **message;
    if (m.request_id() == 0 && m.has_error()) return proto::StatusFromError(m.error());
    if (m.request_id() == *id) {
      if (m.has_error()) return proto::StatusFromError(m.error());
      return std::move(m);
    }
    if (m.request_id() == 0 && on_push) on_push(m);
  }
}

}  // namespace ts::bench
