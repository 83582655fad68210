// ts_soak: N clients streaming and querying a tunnelsight-server for a given time (bench/soak/README.md).
// Wiring only: flags, the server (started here on a fresh database, or --server), the clients'
// threads, a sample row every few seconds (printed as it comes), and the report at the end.
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <thread>

#include "cpu_meter.h"
#include "dense_experiment.h"
#include "light_client.h"
#include "server_process.h"
#include "soak_client.h"
#include "soak_flags.h"
#include "soak_report.h"
#include "ts/client/client.h"
#include "ts/cmdline/report.h"

namespace fs = std::filesystem;
using namespace ts;
using namespace ts::soak;
namespace v1 = ::tunnelsight::v1;

namespace {

constexpr const char* kDenseName = "soak-dense";

// The server to soak: started here (with its folder) or the one named by --server.
struct Server {
  std::unique_ptr<bench::ServerProcess> process;  // null with --server
  fs::path dir;
  Target target;
};

Result<Server> PrepareServer(const SoakFlags& flags) {
  Server s;
  if (!flags.server.empty()) {
    auto hp = client::ParseHostPort(flags.server);
    if (!hp.ok()) return hp.status();
    s.target.host = hp->first;
    s.target.port = hp->second;
    s.target.experiment = flags.experiment.empty() ? kDenseName : flags.experiment;
  } else {
    s.dir = fs::temp_directory_path() / ("ts-soak-" + std::to_string(::getpid()));
    fs::create_directories(s.dir);
    const fs::path db = s.dir / "soak.db";
    // The sample resampled every second: a keyframe a second, 16 a second at 16x.
    auto times = bench::MakeDenseDatabase(flags.bundle, {kDenseName, 0, 2507, 1}, db);
    if (!times.ok()) return times.status();
    std::fprintf(stderr, "ts_soak: %zu sample times in %s\n", *times, db.c_str());
    auto p = bench::ServerProcess::Start(flags.server_binary, {"--db", db.string(), "--listen", "127.0.0.1:0"}, {},
                                         s.dir / "server-stderr.txt", std::chrono::seconds(20));
    if (!p.ok()) return p.status();
    s.process = std::move(p).value();
    s.target = {"127.0.0.1", s.process->port(), kDenseName, {}, 0, 0};
  }
  auto c = client::Client::Connect(s.target.host, s.target.port);
  if (!c.ok()) return c.status();
  auto m = (*c)->GetMetadata(s.target.experiment);
  if (!m.ok()) return m.status();
  s.target.tunnel_m = m->tunnel_size_m;
  s.target.start_s = m->start_time_s;
  s.target.end_s = m->end_time_s;
  return s;
}

// The server's keyframe counters (ServerStatusReply), read on a connection of their own.
struct ServerCounters {
  std::uint64_t frames_computed = 0, keyframes_sent = 0;
};
Result<ServerCounters> ReadServerCounters(std::uint16_t port) {
  auto c = bench::LightClient::Connect(port, std::chrono::seconds(5));
  if (!c.ok()) return c.status();
  v1::Envelope request;
  request.mutable_server_status_request();
  auto reply = (*c)->Call(std::move(request), nullptr, std::chrono::seconds(5));
  if (!reply.ok()) return reply.status();
  if (!reply->has_server_status_reply()) return Status::Unavailable("no ServerStatusReply");
  return ServerCounters{reply->server_status_reply().frames_computed(), reply->server_status_reply().keyframes_sent()};
}

struct Totals {
  std::uint64_t keyframes = 0, bytes = 0, reconnects = 0;
  std::array<std::uint64_t, kQueryKinds> queries{};
};

Totals Sum(const std::vector<std::unique_ptr<SoakClient>>& clients) {
  Totals t;
  for (const auto& c : clients) {
    t.keyframes += c->counters().keyframes.load();
    t.bytes += c->counters().keyframe_bytes.load();
    t.reconnects += c->counters().reconnects.load();
    for (int k = 0; k < kQueryKinds; ++k) t.queries[k] += c->counters().queries[k].load();
  }
  return t;
}

int Run(const SoakFlags& flags) {
  auto server = PrepareServer(flags);
  if (!server.ok()) {
    std::fprintf(stderr, "ts_soak: %s\n", server.status().ToString().c_str());
    return 1;
  }
  auto monitor = client::Client::Connect(server->target.host, server->target.port);
  const auto start = Clock::now();
  ErrorLog errors(start);
  LatencyLog latencies;
  std::atomic<bool> stop{false};
  std::vector<std::unique_ptr<SoakClient>> clients;
  std::vector<std::thread> threads;
  for (int i = 0; i < flags.clients; ++i) {
    clients.push_back(std::make_unique<SoakClient>(i, server->target, flags, errors, latencies));
    threads.emplace_back([c = clients.back().get(), &stop] { c->Run(stop); });
  }
  std::printf("%s", RowHeader().c_str());
  std::vector<SampleRow> rows;
  Totals last;
  auto last_at = start;
  // The counters and the CPU split say whether a slow interval is the server wasting work (frames
  // computed but never sent) or the machine being short of CPU.
  const bool local = server->target.host == "127.0.0.1";
  std::optional<ServerCounters> last_counters;
  if (local) {
    if (auto c = ReadServerCounters(server->target.port); c.ok()) last_counters = *c;
  }
  bench::CpuMeter cpu(server->process ? server->process->pid() : -1);
  cpu.Begin();
  for (auto next = start + flags.sample_every; next <= start + flags.duration; next += flags.sample_every) {
    std::this_thread::sleep_until(next);
    const auto now = Clock::now();
    const Totals t = Sum(clients);
    const double dt = std::chrono::duration<double>(now - last_at).count();
    SampleRow row;
    row.at_s = std::chrono::duration<double>(now - start).count();
    if (server->process) {
      if (auto m = server->process->Memory(); m.ok()) {
        row.rss_mib = static_cast<double>(m->rss_kib) / 1024;
        row.hwm_mib = static_cast<double>(m->hwm_kib) / 1024;
      } else {
        errors.Add(-1, "server", m.status().ToString());
      }
    }
    if (monitor.ok()) {
      auto status = (*monitor)->GetServerStatus();
      if (status.ok()) row.connections = status->connections;
      if (!status.ok()) errors.Add(-1, "server", "status: " + status.status().ToString());
    }
    const bench::CpuUse use = cpu.End();
    cpu.Begin();
    if (server->process) row.server_cores = use.server_cores;
    row.soak_cores = use.bench_cores;
    row.other_cores = use.other_cores;
    if (local) {
      auto c = ReadServerCounters(server->target.port);
      if (c.ok() && last_counters) {
        row.frames_computed_per_s = static_cast<double>(c->frames_computed - last_counters->frames_computed) / dt;
        row.keyframes_sent_per_s = static_cast<double>(c->keyframes_sent - last_counters->keyframes_sent) / dt;
      }
      if (c.ok()) last_counters = *c;
    }
    row.keyframes_per_s = static_cast<double>(t.keyframes - last.keyframes) / dt;
    row.mib_per_s = static_cast<double>(t.bytes - last.bytes) / (1 << 20) / dt;
    for (int k = 0; k < kQueryKinds; ++k)
      row.queries_per_s[k] = static_cast<double>(t.queries[k] - last.queries[k]) / dt;
    auto interval = latencies.Take();
    row.p50_ms = Quantile(interval, 0.5);
    row.p99_ms = Quantile(interval, 0.99);
    row.max_ms = Quantile(interval, 1);
    row.errors = errors.size();
    std::printf("%s", FormatRow(row).c_str());
    std::fflush(stdout);
    rows.push_back(row);
    last = t;
    last_at = now;
  }
  stop = true;
  for (auto& t : threads) t.join();

  const Totals t = Sum(clients);
  SoakSummary summary;
  summary.setup = std::to_string(flags.clients) + " clients, each streaming a " + std::to_string(flags.nx) + "x" +
                  std::to_string(flags.ny) + "x" + std::to_string(flags.nz) + " scene (temperature, CO; float32) at " +
                  std::to_string(static_cast<int>(flags.speed)) + "x, looping, and asking a query every " +
                  std::to_string(flags.query_every.count()) + " ms; " +
                  (server->process ? "tunnelsight-server started on " + server->target.experiment
                                   : "server " + flags.server + ", " + server->target.experiment);
  summary.seconds = std::chrono::duration<double>(last_at - start).count();
  summary.keyframes = t.keyframes;
  summary.keyframe_bytes = t.bytes;
  summary.reconnects = t.reconnects;
  summary.queries = t.queries;
  auto all = latencies.All();
  summary.p50_ms = Quantile(all, 0.5);
  summary.p99_ms = Quantile(all, 0.99);
  summary.max_ms = Quantile(all, 1);
  for (std::size_t i = 0; i < clients.size(); ++i) {
    const Counters& c = clients[i]->counters();
    summary.stalls += c.stalls.load();
    summary.recoveries += c.recoveries.load();
    if (c.stalls.load() > 0) summary.stalled_clients++;
    const double gap = static_cast<double>(c.longest_gap_ns.load()) * 1e-9;
    if (gap > summary.longest_gap_s) {
      summary.longest_gap_s = gap;
      summary.longest_gap_client = static_cast<int>(i);
    }
    if (clients[i]->since_keyframe_s() > 10) summary.silent_at_end++;
  }
  if (server->process) {
    auto code = server->process->Stop(std::chrono::seconds(10));
    if (!code.ok() || *code != 0) {
      errors.Add(-1, "server", "stop: " + (code.ok() ? "exit " + std::to_string(*code) : code.status().ToString()));
    }
    std::error_code ec;
    fs::remove_all(server->dir, ec);
  }
  const auto all_errors = errors.Snapshot();
  const std::string report = FormatReport(summary, rows, all_errors);
  std::printf("\n%s", report.c_str());
  if (!flags.out.empty()) {
    std::ofstream out(flags.out);
    out << report;
    if (!out) std::fprintf(stderr, "ts_soak: cannot write %s\n", flags.out.c_str());
  }
  return all_errors.empty() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string_view> args(argv + 1, argv + argc);
  cmdline::Refusal refusal{};
  auto flags = ParseSoakFlags(args, &refusal);
  if (!flags.ok()) return cmdline::Refuse("ts_soak", flags.status(), refusal, Usage());
  if (flags->help) {
    std::printf("%s", Usage().c_str());
    return 0;
  }
  if (flags->server_binary.empty()) flags->server_binary = TS_SOAK_SERVER_BINARY;
  if (flags->bundle.empty()) flags->bundle = TS_SOAK_MEMORIAL_BUNDLE;
  return Run(*flags);
}
