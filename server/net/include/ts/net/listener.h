// The listener: accepts connections on one TCP endpoint and starts a Session for each (or hands each
// socket to a callback: the HTTP listener of ts/http), every socket on its own strand
// (make_strand(io_context)), like Beast's advanced_server listener. A failed
// accept (e.g. out of file descriptors) is retried after a short pause and logged at most once a
// second, with the number of failures since the last line.
//
// Thread-safety: Start and Close may be called from any thread. The io_context must outlive it.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>

#include "ts/net/asio.h"
#include "ts/net/connection_registry.h"
#include "ts/net/request_log.h"
#include "ts/net/session.h"
#include "ts/status.h"

namespace ts::net {

class Listener : public std::enable_shared_from_this<Listener> {
 public:
  // Binds and listens on `endpoint` (port 0: any free port). kUnavailable naming the endpoint when
  // that fails. Nothing is accepted before Start.
  static Result<std::shared_ptr<Listener>> Open(boost::asio::io_context& io,
                                                const boost::asio::ip::tcp::endpoint& endpoint, HandlerFactory factory,
                                                std::shared_ptr<const SessionOptions> options,
                                                std::shared_ptr<ConnectionRegistry> registry);
  // Gets each accepted socket (on its strand), called on the listener's strand; must not block.
  using Accepted = std::function<void(boost::asio::ip::tcp::socket socket)>;
  // As above, each accepted socket going to `accepted`; accept failures are told to `log` (may be
  // empty). `what` ("--http") starts the message of a failure to listen.
  static Result<std::shared_ptr<Listener>> Open(boost::asio::io_context& io,
                                                const boost::asio::ip::tcp::endpoint& endpoint, Accepted accepted,
                                                LogSink log, const std::string& what = "");

  void Start();
  // Stops accepting and closes the listening socket; existing sessions are not touched.
  void Close();

  // The bound endpoint, with the real port when 0 was asked for.
  const boost::asio::ip::tcp::endpoint& local_endpoint() const { return local_endpoint_; }

  Listener(boost::asio::io_context& io, Accepted accepted, LogSink log);  // use Open

 private:
  void DoAccept();

  boost::asio::io_context& io_;
  boost::asio::strand<boost::asio::io_context::executor_type> strand_;
  boost::asio::ip::tcp::acceptor acceptor_;
  boost::asio::steady_timer retry_timer_;
  Accepted accepted_;
  LogSink log_;
  boost::asio::ip::tcp::endpoint local_endpoint_;
  bool closed_ = false;  // on strand_
  // Accept failures not logged yet, and when the last line was written (on strand_).
  std::size_t unlogged_failures_ = 0;
  std::chrono::steady_clock::time_point last_failure_log_{};
};

}  // namespace ts::net
