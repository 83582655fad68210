// What the faulty-client tests share: a well-behaved client that records correct answers before a
// fault and checks them while and after it happens, a sampler of a process's resident memory, and
// the open-file limit raised for a thousand connections.
//
// Thread-safety: a WellBehavedClient is used from one thread; an RssWatch samples on a thread of
// its own and may be read from any thread. Failures are values or GoogleTest failures; nothing throws.
#pragma once

#include <sys/types.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "ts/client/client.h"
#include "ts/client/scene_client.h"
#include "ts/status.h"

namespace ts::testing {

// Raises this process's soft RLIMIT_NOFILE towards `want` (never above the hard limit); children
// started afterwards inherit it. The soft limit now.
std::size_t RaiseOpenFileLimit(std::size_t want);

// Samples VmRSS of `pid` every 10 ms from construction until Stop (or destruction).
class RssWatch {
 public:
  explicit RssWatch(pid_t pid);
  ~RssWatch();
  RssWatch(const RssWatch&) = delete;
  RssWatch& operator=(const RssWatch&) = delete;

  void Stop();
  std::size_t peak() const { return peak_.load(); }

 private:
  std::atomic<bool> stop_{false};
  std::atomic<std::size_t> peak_{0};
  std::thread thread_;
};

// A Client (probe, list, server status) and a SceneClient (a cross-section scene of the sample) on
// one server. Start records the answers and keyframes it later expects, bit for bit.
class WellBehavedClient {
 public:
  // nullptr, with the reason in `error`, when it cannot connect or get its first answers.
  static std::unique_ptr<WellBehavedClient> Start(std::uint16_t port, std::string* error);

  // The same probe answer and the same keyframes (seeking to each recorded one) as at Start, and
  // the sample in the list; the first difference or error otherwise, prefixed with `when`.
  Status Check(const std::string& when);
  // The server's open connections (this client's two included), from ServerStatus.
  Result<int> ServerConnections();
  // Waits up to `within` for ServerConnections() to be at most `at_most`; the last count seen.
  Result<int> WaitForConnectionsAtMost(int at_most, std::chrono::milliseconds within);

 private:
  WellBehavedClient() = default;

  std::unique_ptr<client::Client> queries_;
  std::unique_ptr<client::SceneClient> scenes_;
  client::ProbeRequest probe_;
  std::vector<double> probe_values_;
  client::SceneInfo scene_;
  std::map<std::uint32_t, std::vector<float>> keyframes_;  // index -> temperature values
};

// "123.4 MiB".
std::string Mib(std::size_t bytes);

}  // namespace ts::testing
