// Helpers for the integration tests, beside the shared ones of tests/support (TempDir, ReadAll): a
// temporary database holding the sample experiment, and a raw TCP connection that speaks the
// framing by hand (to send what a well-behaved client never would).
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "ts/proto/framing.h"
#include "ts/server/server.h"
#include "ts/status.h"
#include "ts/testing/temp_dir.h"

namespace ts::testing {

// Creates `db_file` holding the sample bundle samples/memorial-615b.
Status MakeSampleDatabase(const std::filesystem::path& db_file);

// The wired server (ts::server::Server, as main starts it) on 127.0.0.1:0 over a fresh sample
// database, its request log captured.
class TestServer {
 public:
  // nullptr (with the reason in `error`) when it cannot start. `tweak` may adjust the config.
  static std::unique_ptr<TestServer> Start(std::string* error,
                                           const std::function<void(server::ServerConfig&)>& tweak = {});
  std::uint16_t port() const { return server_->port(); }
  server::Server& server() { return *server_; }
  std::vector<std::string> logs() const;

 private:
  TestServer() : dir_("server") {}
  TempDir dir_;
  mutable std::mutex mu_;
  std::vector<std::string> logs_;  // guarded by mu_
  std::unique_ptr<server::Server> server_;
};

// A blocking TCP connection to 127.0.0.1:port with a receive timeout.
class RawConnection {
 public:
  explicit RawConnection(std::uint16_t port, std::chrono::milliseconds timeout = std::chrono::seconds(5));
  ~RawConnection();
  RawConnection(const RawConnection&) = delete;
  RawConnection& operator=(const RawConnection&) = delete;

  bool connected() const { return fd_ >= 0; }
  bool SendBytes(const std::string& bytes);
  bool Send(const proto::v1::Envelope& envelope);
  // Sends Hello{version} and returns the reply.
  std::optional<proto::v1::Envelope> Greet(std::uint32_t version = 1);
  // The next message; nullopt on timeout, close or a framing error.
  std::optional<proto::v1::Envelope> Receive();
  // Closes the sending side (the server sees end of stream); whether that worked.
  bool Shutdown();
  // Whether the server closes the connection (end of stream) within the timeout, with no message.
  bool ClosedByPeer();

 private:
  int fd_ = -1;
  proto::FrameDecoder decoder_;
  bool eof_ = false;
};

}  // namespace ts::testing
