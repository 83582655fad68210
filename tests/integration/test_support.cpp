#include "test_support.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <cerrno>

#include "ts/import/bundle.h"
#include "ts/store/experiment_store.h"

namespace ts::testing {

namespace fs = std::filesystem;

Status MakeSampleDatabase(const fs::path& db_file) {
  auto experiment = import::ReadBundle(fs::path(TS_SAMPLES_DIR) / "memorial-615b");
  if (!experiment.ok()) return experiment.status();
  auto store = store::ExperimentStore::Open(db_file);
  if (!store.ok()) return store.status();
  return (*store)->Import(*experiment);
}

std::unique_ptr<TestServer> TestServer::Start(std::string* error,
                                              const std::function<void(server::ServerConfig&)>& tweak) {
  std::unique_ptr<TestServer> t(new TestServer());
  const fs::path db = t->dir_.path() / "experiments.db";
  if (Status s = MakeSampleDatabase(db); !s.ok()) {
    *error = s.ToString();
    return nullptr;
  }
  server::ServerConfig config;
  config.db_file = db;
  config.port = 0;
  config.worker_threads = 2;
  config.session.log = [raw = t.get()](const std::string& line) {
    std::lock_guard lock(raw->mu_);
    raw->logs_.push_back(line);
  };
  if (tweak) tweak(config);
  auto server = server::Server::Start(std::move(config));
  if (!server.ok()) {
    *error = server.status().ToString();
    return nullptr;
  }
  t->server_ = std::move(server).value();
  return t;
}

std::vector<std::string> TestServer::logs() const {
  std::lock_guard lock(mu_);
  return logs_;
}

RawConnection::RawConnection(std::uint16_t port, std::chrono::milliseconds timeout) {
  fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd_ < 0) return;
  timeval tv{};
  tv.tv_sec = static_cast<time_t>(timeout.count() / 1000);
  tv.tv_usec = static_cast<suseconds_t>((timeout.count() % 1000) * 1000);
  ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(port);
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
    ::close(fd_);
    fd_ = -1;
  }
}

RawConnection::~RawConnection() {
  if (fd_ >= 0) ::close(fd_);
}

bool RawConnection::SendBytes(const std::string& bytes) {
  std::size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = ::send(fd_, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) return false;
    sent += static_cast<std::size_t>(n);
  }
  return true;
}

bool RawConnection::Send(const proto::v1::Envelope& envelope) {
  auto frame = proto::EncodeFrame(envelope);
  return frame.ok() && SendBytes(*frame);
}

std::optional<proto::v1::Envelope> RawConnection::Greet(std::uint32_t version) {
  proto::v1::Envelope hello;
  hello.set_request_id(1000);
  hello.mutable_hello()->set_protocol_version(version);
  hello.mutable_hello()->set_client_name("integration-test");
  if (!Send(hello)) return std::nullopt;
  return Receive();
}

std::optional<proto::v1::Envelope> RawConnection::Receive() {
  char buf[64 * 1024];
  while (!decoder_.has_message()) {
    if (eof_ || decoder_.failed()) return std::nullopt;
    const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
    if (n == 0) eof_ = true;
    if (n <= 0) return std::nullopt;  // closed, or timed out (EAGAIN)
    (void)decoder_.Feed(std::string_view(buf, static_cast<std::size_t>(n)));
  }
  return decoder_.Next();
}

bool RawConnection::Shutdown() { return ::shutdown(fd_, SHUT_WR) == 0; }

bool RawConnection::ClosedByPeer() {
  if (decoder_.has_message()) return false;
  if (eof_) return true;
  char c;
  const ssize_t n = ::recv(fd_, &c, 1, 0);
  // A reset after unread data counts as closing too.
  return n == 0 || (n < 0 && errno == ECONNRESET);
}

}  // namespace ts::testing
