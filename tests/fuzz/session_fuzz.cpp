// Fuzzes the handshake and everything a connection does with the bytes a client sends, on a real
// ts::net::Session over a real loopback TCP connection: the Hello check (version and token, through
// a real auth::AccessPolicy), the framing, the dispatch to a handler, backpressure, pushes and the
// close. The Hello check lives inside Session (Greet), so the smallest real unit is the session.
// Input: the bytes the client writes; then it closes its side and reads until the server closes.
// Checks beyond "no crash": everything the server sends is well framed; a client that sent any byte
// gets at least one message, the first being a HelloReply or an ErrorReply; the session closes and
// leaves the registry (a hang is reported by libFuzzer's -timeout).
#include <pthread.h>
#include <signal.h>

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "fuzz_support.h"
#include "ts/auth/access.h"
#include "ts/net/asio.h"
#include "ts/net/connection_registry.h"
#include "ts/net/session.h"

namespace {

namespace asio = boost::asio;
namespace v1 = ::tunnelsight::v1;
using asio::ip::tcp;
using ts::fuzz::Require;

// Answers every request at once; a request with an odd id also gets a push under one key, so that
// replaced and dropped pushes happen too.
class EchoHandler final : public ts::net::ConnectionHandler {
 public:
  explicit EchoHandler(std::shared_ptr<ts::net::PushChannel> channel) : channel_(std::move(channel)) {}
  void Handle(v1::Envelope request, ts::net::ReplyCallback done) override {
    if (request.request_id() % 2 == 1) {
      v1::Envelope push;
      push.mutable_session_state();
      channel_->Push("state", push, nullptr);
    }
    v1::Envelope reply;
    reply.mutable_server_status_reply()->set_requests_served(request.request_id());
    done(std::move(reply));
  }
  void Closed() override { channel_.reset(); }

 private:
  std::shared_ptr<ts::net::PushChannel> channel_;
};

struct World {
  asio::io_context io;
  tcp::acceptor acceptor{io, tcp::endpoint(asio::ip::address_v4::loopback(), 0)};
  std::shared_ptr<ts::net::ConnectionRegistry> registry = std::make_shared<ts::net::ConnectionRegistry>();
  std::shared_ptr<const ts::net::SessionOptions> options;
  ts::auth::AccessPolicy policy;

  World() {
    auto tokens = ts::auth::TokenTable::Parse("fuzz-write-token-000001 write\nfuzz-admin-token-000001 admin\n", "fuzz");
    Require(tokens.ok(), "the fuzz token table does not parse");
    policy.tokens = std::move(tokens).value();
    auto o = std::make_shared<ts::net::SessionOptions>();
    // Long enough never to fire while the client is still writing: the client always closes.
    o->handshake_timeout = o->idle_timeout = o->close_grace = std::chrono::seconds(20);
    o->send_queue_limit = 4;  // small, so that backpressure is reached
    o->max_message_bytes = 1 << 16;
    o->authenticate = [this](std::string_view token) { return policy.Authenticate(token); };
    options = std::move(o);
  }
};

World& TheWorld() {
  static World* world = new World;  // never destroyed: sessions of a crashing run may still refer to it
  return *world;
}

// Blocks SIGALRM on this thread while it lives; a pending alarm is delivered at its end.
class AlarmHeldBack {
 public:
  AlarmHeldBack() {
    sigset_t alarm;
    sigemptyset(&alarm);
    sigaddset(&alarm, SIGALRM);
    pthread_sigmask(SIG_BLOCK, &alarm, &saved_);
  }
  ~AlarmHeldBack() { pthread_sigmask(SIG_SETMASK, &saved_, nullptr); }
  AlarmHeldBack(const AlarmHeldBack&) = delete;
  AlarmHeldBack& operator=(const AlarmHeldBack&) = delete;

 private:
  sigset_t saved_;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  World& w = TheWorld();
  tcp::socket client(w.io);
  tcp::socket accepted(asio::make_strand(w.io));
  {
    // libFuzzer's -timeout alarm (SIGALRM) can interrupt a blocking connect, which Asio then throws
    // as "Interrupted system call": the alarm waits until the pair is connected.
    const AlarmHeldBack held;
    client.connect(w.acceptor.local_endpoint());
    w.acceptor.accept(accepted);
  }
  ts::net::HandlerFactory factory = [](const ts::net::ConnectionContext&,
                                       std::shared_ptr<ts::net::PushChannel> channel) {
    return std::make_shared<EchoHandler>(std::move(channel));
  };
  std::make_shared<ts::net::Session>(std::move(accepted), factory, w.options, w.registry)->Start();

  const std::string sent(reinterpret_cast<const char*>(data), size);
  std::string received;
  std::array<char, 4096> buffer;
  std::function<void()> read_more = [&] {
    client.async_read_some(asio::buffer(buffer), [&](const boost::system::error_code& ec, std::size_t n) {
      received.append(buffer.data(), n);
      if (!ec) read_more();
    });
  };
  asio::async_write(client, asio::buffer(sent), [&](const boost::system::error_code&, std::size_t) {
    boost::system::error_code ignored;
    client.shutdown(tcp::socket::shutdown_send, ignored);
  });
  read_more();
  w.io.run();
  w.io.restart();

  Require(w.registry->size() == 0, "the session is still registered after it closed");
  ts::proto::FrameDecoder replies(w.options->max_message_bytes);
  Require(replies.Feed(received).ok(), "the server sent a malformed frame");
  Require(replies.buffered_bytes() == 0, "the server's last frame is incomplete");
  if (size == 0) return 0;
  auto first = replies.Next();
  Require(first.has_value(), "a client that sent bytes got no answer");
  Require(first->has_hello_reply() || first->has_error(), "the first answer is neither HelloReply nor ErrorReply");
  return 0;
}
