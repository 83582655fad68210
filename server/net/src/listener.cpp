#include "ts/net/listener.h"

namespace ts::net {
namespace {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;

constexpr std::chrono::milliseconds kAcceptRetry{100};
constexpr std::chrono::seconds kFailureLogEvery{1};

std::string ToString(const tcp::endpoint& ep) { return ep.address().to_string() + ":" + std::to_string(ep.port()); }

}  // namespace

Listener::Listener(asio::io_context& io, Accepted accepted, LogSink log)
    : io_(io),
      strand_(asio::make_strand(io)),
      acceptor_(strand_),
      retry_timer_(strand_),
      accepted_(std::move(accepted)),
      log_(std::move(log)) {}

Result<std::shared_ptr<Listener>> Listener::Open(asio::io_context& io, const tcp::endpoint& endpoint,
                                                 HandlerFactory factory, std::shared_ptr<const SessionOptions> options,
                                                 std::shared_ptr<ConnectionRegistry> registry) {
  LogSink log = options->log;
  auto start = [factory = std::move(factory), options = std::move(options),
                registry = std::move(registry)](tcp::socket socket) {
    std::make_shared<Session>(std::move(socket), factory, options, registry)->Start();
  };
  return Open(io, endpoint, std::move(start), std::move(log));
}

Result<std::shared_ptr<Listener>> Listener::Open(asio::io_context& io, const tcp::endpoint& endpoint, Accepted accepted,
                                                 LogSink log, const std::string& what) {
  auto listener = std::make_shared<Listener>(io, std::move(accepted), std::move(log));
  boost::system::error_code ec;
  auto fail = [&](const char* step) {
    return Status::Unavailable((what.empty() ? "" : what + ": ") + "cannot listen on " + ToString(endpoint) + ": " +
                               step + ": " + ec.message());
  };
  tcp::acceptor& a = listener->acceptor_;
  if (a.open(endpoint.protocol(), ec)) return fail("open");
  if (a.set_option(asio::socket_base::reuse_address(true), ec)) return fail("set reuse_address");
  if (a.bind(endpoint, ec)) return fail("bind");
  if (a.listen(asio::socket_base::max_listen_connections, ec)) return fail("listen");
  listener->local_endpoint_ = a.local_endpoint(ec);
  if (ec) return fail("local_endpoint");
  return listener;
}

void Listener::Start() {
  asio::post(strand_, [self = shared_from_this()] { self->DoAccept(); });
}

void Listener::Close() {
  asio::post(strand_, [self = shared_from_this()] {
    self->closed_ = true;
    boost::system::error_code ignored;
    self->retry_timer_.cancel();
    self->acceptor_.close(ignored);
  });
}

void Listener::DoAccept() {
  if (closed_) return;
  // Each accepted socket gets a strand of its own: the session's state lives there.
  acceptor_.async_accept(
      asio::make_strand(io_), [self = shared_from_this()](const boost::system::error_code& ec, tcp::socket socket) {
        if (self->closed_ || ec == asio::error::operation_aborted) return;
        if (ec) {
          ++self->unlogged_failures_;
          const auto now = std::chrono::steady_clock::now();
          if (self->log_ && now - self->last_failure_log_ >= kFailureLogEvery) {
            self->log_("listener: accept failed: " + ec.message() + " (" + std::to_string(self->unlogged_failures_) +
                       (self->unlogged_failures_ == 1 ? " time" : " times") + " since the last such line); retrying");
            self->unlogged_failures_ = 0;
            self->last_failure_log_ = now;
          }
          self->retry_timer_.expires_after(kAcceptRetry);
          self->retry_timer_.async_wait([self](const boost::system::error_code& wait_ec) {
            if (!wait_ec) self->DoAccept();
          });
          return;
        }
        self->accepted_(std::move(socket));
        self->DoAccept();
      });
}

}  // namespace ts::net
