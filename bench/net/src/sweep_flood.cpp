#include "sweep_flood.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <thread>

#include "ts/core/queries.h"
#include "ts/core/route_dose.h"
#include "ts/proto/envelope.h"
#include "ts/proto/framing.h"

namespace ts::bench {
namespace {

bool SendAll(int fd, const std::string& bytes) {
  std::size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = ::send(fd, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) return false;
    sent += static_cast<std::size_t>(n);
  }
  return true;
}

// Reads one framed message (the Hello's reply); false on a close or an error.
bool ReadOneMessage(int fd) {
  proto::FrameDecoder decoder(proto::kMaxMessageBytes);
  char buffer[4096];
  while (!decoder.has_message()) {
    const ssize_t n = ::recv(fd, buffer, sizeof buffer, 0);
    if (n <= 0) return false;
    (void)decoder.Feed(std::string_view(buffer, static_cast<std::size_t>(n)));
    if (decoder.failed()) return false;
  }
  return true;
}

}  // namespace

Result<SweepAtLimits> SweepAtTheLimits(const core::Experiment& experiment) {
  const core::Tunnel& tunnel = experiment.info.tunnel;
  double first = std::numeric_limits<double>::infinity(), last = -first;
  for (const auto& s : experiment.sensors) {
    if (s.series.times_s.empty()) continue;
    first = std::min(first, s.series.times_s.front());
    last = std::max(last, s.series.times_s.back());
  }
  if (!(last > first)) return Status::InvalidArgument("the experiment has no record to sweep over");
  const std::vector<core::Waypoint> route = {{{0.5, 0, 1.6}, {}}, {{tunnel.length_m - 0.5, 0, 1.6}, {}}};
  // As the server cuts a walk (core::QueryRouteDose's defaults).
  auto walk = core::PlanWalk({route, 1.0, first, 1.0, std::min(tunnel.width_m, tunnel.height_m) / 16.0, 10'000'000});
  if (!walk.ok()) return walk.status();
  SweepAtLimits out;
  out.steps_per_walk = walk->size();
  out.departures = std::min<std::size_t>(
      10'000, static_cast<std::size_t>(0.95 * static_cast<double>(core::kMaxSweepSteps) / static_cast<double>(walk->size())));
  if (out.departures < 2) return Status::InvalidArgument("the tunnel is too long for a sweep at the limits");
  auto* sweep = out.request.mutable_sweep_request();
  sweep->set_experiment(experiment.info.name);
  for (const auto& w : route) {
    auto* p = sweep->add_waypoints()->mutable_position_m();
    p->set_x(w.position.x);
    p->set_y(w.position.y);
    p->set_z(w.position.z);
  }
  sweep->set_speed_m_s(1.0);
  sweep->set_from_s(first);
  sweep->set_to_s(last);
  sweep->set_every_s((last - first) / static_cast<double>(out.departures - 1) * (1 + 1e-9));
  return out;
}

Result<std::unique_ptr<SweepFlood>> SweepFlood::Start(std::uint16_t port, int connections, int per_connection,
                                                      const v1::Envelope& sweep) {
  std::unique_ptr<SweepFlood> flood(new SweepFlood());
  v1::Envelope hello;
  hello.set_request_id(1);
  hello.mutable_hello()->set_protocol_version(proto::kProtocolVersion);
  hello.mutable_hello()->set_client_name("sweep-flood");
  auto hello_frame = proto::EncodeFrame(hello);
  if (!hello_frame.ok()) return hello_frame.status();
  std::string requests;
  for (int i = 0; i < per_connection; ++i) {
    v1::Envelope e = sweep;
    e.set_request_id(static_cast<std::uint64_t>(i) + 2);
    auto frame = proto::EncodeFrame(e);
    if (!frame.ok()) return frame.status();
    requests += *frame;
  }
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(port);
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  for (int c = 0; c < connections; ++c) {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    if (fd < 0) return Status::Unavailable("socket failed");
    flood->fds_.push_back(fd);
    if (::connect(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0)
      return Status::Unavailable("cannot connect to port " + std::to_string(port));
    if (!SendAll(fd, *hello_frame) || !ReadOneMessage(fd)) return Status::Unavailable("no answer to the hello");
    if (!SendAll(fd, requests)) return Status::Unavailable("cannot send the sweeps");
    flood->bytes_sent_ += hello_frame->size() + requests.size();
  }
  return flood;
}

SweepFlood::~SweepFlood() { Close(); }

void SweepFlood::Close() {
  for (int fd : fds_) ::close(fd);
  fds_.clear();
}

Result<double> ProcessCpuSeconds(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // Fields after the command name (which may hold spaces) in parentheses: state is field 3,
  // utime and stime fields 14 and 15.
  const auto close = stat.rfind(')');
  if (close == std::string::npos) return Status::IoError("cannot read /proc/" + std::to_string(pid) + "/stat");
  std::istringstream rest(stat.substr(close + 2));
  std::string field;
  double utime = 0, stime = 0;
  for (int i = 3; i <= 15 && rest >> field; ++i) {
    if (i == 14) utime = std::stod(field);
    if (i == 15) stime = std::stod(field);
  }
  return (utime + stime) / static_cast<double>(::sysconf(_SC_CLK_TCK));
}

Result<std::chrono::steady_clock::duration> WaitUntilQuiet(pid_t pid, std::chrono::steady_clock::duration at_most) {
  using Clock = std::chrono::steady_clock;
  constexpr auto kWindow = std::chrono::milliseconds(250);
  const auto start = Clock::now();
  while (Clock::now() - start < at_most) {
    auto before = ProcessCpuSeconds(pid);
    if (!before.ok()) return before.status();
    std::this_thread::sleep_for(kWindow);
    auto after = ProcessCpuSeconds(pid);
    if (!after.ok()) return after.status();
    if ((*after - *before) / std::chrono::duration<double>(kWindow).count() < 0.1) return Clock::now() - start;
  }
  return Status::Unavailable("process " + std::to_string(pid) + " was still busy");
}

}  // namespace ts::bench
