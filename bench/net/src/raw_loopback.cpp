#include "raw_loopback.h"

#include <netinet/in.h>
#include <netinet/tcp.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <atomic>
#include <chrono>
#include <memory>
#include <optional>
#include <string_view>
#include <string>
#include <thread>
#include <vector>

#include "asio.h"
#include "ts/transport/any_stream.h"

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

// Distinct bytes in each (every page written, so that it is real memory).
std::shared_ptr<const Messages> MakeMessages(std::size_t message_bytes, std::size_t distinct_messages) {
  auto messages = std::make_shared<Messages>();
  for (std::size_t m = 0; m < std::max<std::size_t>(distinct_messages, 1); ++m)
    messages->emplace_back(message_bytes, static_cast<char>('A' + m % 26));
  return messages;
}

// Writes messages[next], messages[next + 1], ... (wrapping) back to back until `stop`.
void WriteForever(const std::shared_ptr<tcp::socket>& socket, const std::shared_ptr<const Messages>& messages,
                  std::size_t next, const std::shared_ptr<std::atomic<bool>>& stop) {
  // The server's writes (transport::LargeWrites): the same bytes per system call.
  asio::async_write(*socket, asio::buffer((*messages)[next]), transport::LargeWrites(),
                    [socket, messages, next, stop](const boost::system::error_code& ec, std::size_t) {
                      if (ec || stop->load(std::memory_order_relaxed)) return;
                      WriteForever(socket, messages, (next + 1) % messages->size(), stop);
                    });
}

// Starts one write chain per socket: connections spread over the messages, as the clients'
// windows spread over the keyframes.
void StartWriting(const std::vector<std::shared_ptr<tcp::socket>>& senders,
                  const std::shared_ptr<const Messages>& messages, const std::shared_ptr<std::atomic<bool>>& stop) {
  for (std::size_t c = 0; c < senders.size(); ++c) {
    senders[c]->set_option(tcp::no_delay(true));
    WriteForever(senders[c], messages, c * messages->size() / senders.size(), stop);
  }
}

std::uint64_t Sum(const std::vector<Counter>& counters) {
  std::uint64_t total = 0;
  for (const auto& c : counters) total += c.bytes.load(std::memory_order_relaxed);
  return total;
}

void CloseAll(const std::vector<int>& fds) {
  for (int fd : fds) {
    if (fd >= 0) ::close(fd);
  }
}

// A listening socket on 127.0.0.1 (any port), or -1.
int ListenLoopback(std::uint16_t& port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return -1;
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof addr;
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0 || ::listen(fd, 128) != 0 ||
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len) != 0) {
    ::close(fd);
    return -1;
  }
  port = ntohs(addr.sin_port);
  return fd;
}

// The sending side of the connections: `sender_fds` (accepted sockets, handed over), written on 2
// threads of this process until `stop`, or by a child process (this program run with
// --raw-sender) until it is killed.
class Sender {
 public:
  static Result<std::unique_ptr<Sender>> Start(SenderPlacement placement, const std::vector<int>& sender_fds,
                                               std::size_t message_bytes, std::size_t distinct_messages) {
    std::unique_ptr<Sender> s(new Sender);
    if (placement == SenderPlacement::kChildProcess) {
      TS_RETURN_IF_ERROR(s->Spawn(sender_fds, message_bytes, distinct_messages));
      return s;
    }
    try {
      std::vector<std::shared_ptr<tcp::socket>> sockets;
      for (int fd : sender_fds) {
        auto socket = std::make_shared<tcp::socket>(s->io_);
        socket->assign(tcp::v4(), fd);
        sockets.push_back(std::move(socket));
      }
      StartWriting(sockets, MakeMessages(message_bytes, distinct_messages), s->stop_);
      s->sockets_ = std::move(sockets);
      for (int i = 0; i < kSenderThreads; ++i) s->threads_.emplace_back([io = &s->io_] { io->run(); });
    } catch (const std::exception& e) {
      return Status::Unavailable(std::string("raw loopback sender: ") + e.what());
    }
    return s;
  }

  pid_t child() const { return child_; }

  // Ends the writing; the readers then see their connections end.
  void Stop() {
    if (child_ > 0) {
      ::kill(child_, SIGKILL);
      int status = 0;
      while (::waitpid(child_, &status, 0) < 0 && errno == EINTR) {
      }
      child_ = -1;
      return;
    }
    // Each write chain ends after its current write; then run() returns.
    stop_->store(true);
    for (auto& t : threads_) t.join();
    threads_.clear();
    for (auto& socket : sockets_) {
      boost::system::error_code ignored;
      socket->shutdown(tcp::socket::shutdown_both, ignored);
      socket->close(ignored);
    }
    sockets_.clear();
  }

  ~Sender() { Stop(); }

 private:
  static constexpr int kSenderThreads = 2;
  Sender() = default;

  Status Spawn(const std::vector<int>& sender_fds, std::size_t message_bytes, std::size_t distinct_messages) {
    std::string fd_list;
    for (int fd : sender_fds) fd_list += (fd_list.empty() ? "" : ",") + std::to_string(fd);
    const std::string bytes = std::to_string(message_bytes);
    const std::string distinct = std::to_string(distinct_messages);
    const pid_t pid = ::fork();
    if (pid < 0) return Status::Unavailable(std::string("raw loopback: fork: ") + std::strerror(errno));
    if (pid == 0) {
      // The sockets were accepted without CLOEXEC: the new program inherits them.
      const char* argv[] = {"ts_bench_server", "--raw-sender", bytes.c_str(), distinct.c_str(), fd_list.c_str(),
                            nullptr};
      ::execv("/proc/self/exe", const_cast<char* const*>(argv));
      ::_exit(127);
    }
    child_ = pid;
    return Status::Ok();
  }

  asio::io_context io_;
  std::vector<std::shared_ptr<tcp::socket>> sockets_;
  std::vector<std::thread> threads_;
  std::shared_ptr<std::atomic<bool>> stop_ = std::make_shared<std::atomic<bool>>(false);
  pid_t child_ = -1;
};

std::optional<std::size_t> ParseSize(std::string_view text) {
  std::size_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return v;
}

}  // namespace

int RunRawSender(int argc, char** argv) {
  if (argc != 5) return 2;
  const auto bytes = ParseSize(argv[2]);
  const auto distinct = ParseSize(argv[3]);
  if (!bytes || !distinct) return 2;
  std::vector<int> fds;
  for (std::string_view list = argv[4]; !list.empty();) {
    const std::size_t comma = std::min(list.find(','), list.size());
    const auto fd = ParseSize(list.substr(0, comma));
    if (!fd) return 2;
    fds.push_back(static_cast<int>(*fd));
    list.remove_prefix(std::min(comma + 1, list.size()));
  }
  // The in-process sender, in this process: it writes until the parent kills it.
  auto sender = Sender::Start(SenderPlacement::kSameProcess, fds, *bytes, *distinct);
  if (!sender.ok()) return 1;
  for (;;) ::pause();
}

Result<Throughput> MeasureRawLoopback(int clients, std::size_t message_bytes, std::size_t distinct_messages,
                                      SenderPlacement placement, const PhaseTiming& timing, pid_t server_pid) {
  std::uint16_t port = 0;
  const int listener = ListenLoopback(port);
  if (listener < 0) return Status::Unavailable(std::string("raw loopback: cannot listen: ") + std::strerror(errno));
  std::vector<int> reader_fds, sender_fds;
  for (int i = 0; i < clients; ++i) {
    // Connected before anyone accepts: the listen backlog holds them.
    reader_fds.push_back(ConnectBlocking(port));
    if (reader_fds.back() < 0) break;
    sender_fds.push_back(::accept4(listener, nullptr, nullptr, 0));  // no CLOEXEC: a child inherits it
    if (sender_fds.back() < 0) break;
  }
  ::close(listener);
  if (static_cast<int>(sender_fds.size()) != clients || sender_fds.back() < 0 || reader_fds.back() < 0) {
    CloseAll(reader_fds);
    CloseAll(sender_fds);
    return Status::Unavailable("raw loopback: cannot connect " + std::to_string(clients) + " readers");
  }

  std::vector<Counter> counters(static_cast<std::size_t>(clients));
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
  auto sender = Sender::Start(placement, sender_fds, message_bytes, distinct_messages);
  // The child has its own copies, and an in-process sender's sockets own theirs.
  if (placement == SenderPlacement::kChildProcess) CloseAll(sender_fds);
  if (!sender.ok()) {
    for (int fd : reader_fds) ::shutdown(fd, SHUT_RDWR);
    for (auto& t : readers) t.join();
    CloseAll(reader_fds);
    return sender.status();
  }

  std::this_thread::sleep_for(std::chrono::duration<double>(timing.warmup_s));
  // A child sender's CPU is counted in the server column (the server is idle meanwhile).
  CpuMeter cpu((*sender)->child() > 0 ? (*sender)->child() : server_pid);
  cpu.Begin();
  const std::uint64_t b0 = Sum(counters);
  const auto t0 = Clock::now();
  std::this_thread::sleep_for(std::chrono::duration<double>(timing.measure_s));
  const std::uint64_t b1 = Sum(counters);
  const auto t1 = Clock::now();
  const CpuUse use = cpu.End();

  (*sender)->Stop();
  for (auto& t : readers) t.join();
  CloseAll(reader_fds);
  return Throughput{clients, b1 - b0, std::chrono::duration<double>(t1 - t0).count(), use};
}

}  // namespace ts::bench
