#include "raw_loopback.h"

#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "asio.h"

namespace ts::bench {
namespace {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;
using Clock = std::chrono::steady_clock;

// One per reader, on its own cache line: the readers count without sharing a line.
struct alignas(64) Counter {
  std::atomic<std::uint64_t> bytes{0};
};

// A blocking socket connected to 127.0.0.1:port, or -1.
int ConnectBlocking(std::uint16_t port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return -1;
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(port);
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
    ::close(fd);
    return -1;
  }
  const int one = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  return fd;
}

using Messages = std::vector<std::string>;

// Writes messages[next], messages[next + 1], ... (wrapping) back to back until `stop`.
void WriteForever(const std::shared_ptr<tcp::socket>& socket, const std::shared_ptr<const Messages>& messages,
                  std::size_t next, const std::shared_ptr<std::atomic<bool>>& stop) {
  asio::async_write(*socket, asio::buffer((*messages)[next]),
                    [socket, messages, next, stop](const boost::system::error_code& ec, std::size_t) {
                      if (ec || stop->load(std::memory_order_relaxed)) return;
                      WriteForever(socket, messages, (next + 1) % messages->size(), stop);
                    });
}

std::uint64_t Sum(const std::vector<Counter>& counters) {
  std::uint64_t total = 0;
  for (const auto& c : counters) total += c.bytes.load(std::memory_order_relaxed);
  return total;
}

}  // namespace

Result<Throughput> MeasureRawLoopback(int clients, std::size_t message_bytes, std::size_t distinct_messages,
                                      const PhaseTiming& timing, pid_t server_pid) {
  try {
    asio::io_context io;
    tcp::acceptor acceptor(io, tcp::endpoint(asio::ip::address_v4::loopback(), 0));
    const std::uint16_t port = acceptor.local_endpoint().port();

    std::vector<Counter> counters(static_cast<std::size_t>(clients));
    std::vector<int> reader_fds(static_cast<std::size_t>(clients), -1);
    for (int i = 0; i < clients; ++i) {
      // Connected before anyone accepts: the listen backlog holds them.
      reader_fds[static_cast<std::size_t>(i)] = ConnectBlocking(port);
      if (reader_fds[static_cast<std::size_t>(i)] < 0) {
        for (int fd : reader_fds) {
          if (fd >= 0) ::close(fd);
        }
        return Status::Unavailable("raw loopback: cannot connect reader " + std::to_string(i));
      }
    }
    std::vector<std::shared_ptr<tcp::socket>> senders;
    for (int i = 0; i < clients; ++i) {
      auto socket = std::make_shared<tcp::socket>(io);
      acceptor.accept(*socket);
      socket->set_option(tcp::no_delay(true));
      senders.push_back(std::move(socket));
    }
    acceptor.close();

    std::vector<std::thread> readers;
    for (int i = 0; i < clients; ++i) {
      readers.emplace_back([fd = reader_fds[static_cast<std::size_t>(i)], &counter = counters[static_cast<std::size_t>(i)]] {
        std::vector<char> buffer(kReadBufferBytes);
        for (;;) {
          const ssize_t n = ::recv(fd, buffer.data(), buffer.size(), 0);
          if (n <= 0) return;
          counter.bytes.fetch_add(static_cast<std::uint64_t>(n), std::memory_order_relaxed);
        }
      });
    }
    // Distinct bytes in each (every page written, so that it is real memory).
    auto messages = std::make_shared<Messages>();
    for (std::size_t m = 0; m < std::max<std::size_t>(distinct_messages, 1); ++m)
      messages->emplace_back(message_bytes, static_cast<char>('A' + m % 26));
    auto stop = std::make_shared<std::atomic<bool>>(false);
    for (std::size_t c = 0; c < senders.size(); ++c) {
      // Connections spread over the messages, as the clients' windows spread over the keyframes.
      WriteForever(senders[c], messages, c * messages->size() / senders.size(), stop);
    }
    std::vector<std::thread> io_threads;
    for (int i = 0; i < 2; ++i) io_threads.emplace_back([&io] { io.run(); });

    std::this_thread::sleep_for(std::chrono::duration<double>(timing.warmup_s));
    CpuMeter cpu(server_pid);
    cpu.Begin();
    const std::uint64_t b0 = Sum(counters);
    const auto t0 = Clock::now();
    std::this_thread::sleep_for(std::chrono::duration<double>(timing.measure_s));
    const std::uint64_t b1 = Sum(counters);
    const auto t1 = Clock::now();
    const CpuUse use = cpu.End();

    // Each write chain ends after its current write (the readers still read); then run() returns.
    stop->store(true);
    for (auto& t : io_threads) t.join();
    for (auto& s : senders) {
      boost::system::error_code ignored;
      s->shutdown(tcp::socket::shutdown_both, ignored);
      s->close(ignored);
    }
    for (auto& t : readers) t.join();
    for (int fd : reader_fds) ::close(fd);
    return Throughput{clients, b1 - b0, std::chrono::duration<double>(t1 - t0).count(), use};
  } catch (const std::exception& e) {
    return Status::Unavailable(std::string("raw loopback: ") + e.what());
  }
}

}  // namespace ts::bench
