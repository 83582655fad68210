// ts_bench_fairness: issue 15's fairness target. The real tunnelsight-server (--threads 2) on
// Memorial 615B; four raw connections each pipeline sixteen sweeps at the limits (sweep_flood.h)
// and never read; meanwhile another client sends one-point probes one after another. Reports the
// probe's latency idle, under the flood and after the flood's connections close, the server's CPU,
// and how long the server keeps computing after they close (their queued work should be dropped and
// the running sweeps stopped). Writes the markdown to --out (docs/bench/fairness.md via
// bench/net/run-fairness).
//
// Usage: ts_bench_fairness --help (bench_flags.h and Declare below).
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "bench_flags.h"
#include "latency.h"
#include "machine.h"
#include "server_process.h"
#include "sweep_flood.h"
#include "ts/client/client.h"
#include "ts/cmdline/report.h"
#include "ts/cmdline/values.h"
#include "ts/import/bundle.h"
#include "ts/store/experiment_store.h"

namespace ts::bench {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

constexpr double kTargetP99Ms = 50;
constexpr auto kQuietPhase = std::chrono::seconds(2);  // idle, and after the flood

struct Args : CommonFlags {
  double measure_s = 10;
  int connections = 4, sweeps = 16;
};

void Declare(CLI::App& app, Args& a) {
  using cmdline::AddOption;
  app.name("ts_bench_fairness");
  app.description("Another client's probes under a flood of sweeps (docs/bench/fairness.md, bench/net/run-fairness).");
  DeclareCommonFlags(app, a, a.measure_s);
  // The server's send queue holds 16 replies per connection.
  AddOption(app, "--connections", "N", a.connections, cmdline::Whole<int>("a whole number from 1 to 64", 1, 64),
            "raw connections of the flood (default 4)");
  AddOption(app, "--sweeps", "N", a.sweeps, cmdline::Whole<int>("a whole number from 1 to 16", 1, 16),
            "sweeps each connection pipelines (default 16)");
}

void Progress(const std::string& what) { std::cerr << "ts_bench_fairness: " << what << "\n"; }

double Ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

// One-point, one-field probes, one after another, until `until` (or `count` of them).
LatencyStats Probes(client::Client& c, const std::string& experiment, double t_s, Clock::time_point until,
                    int count = 0) {
  client::ProbeRequest r;
  r.experiment = experiment;
  r.time_s = t_s;
  r.points = {{100, 0, 1.6}};
  std::vector<double> ms;
  std::size_t failures = 0;
  std::string first;
  while (count > 0 ? static_cast<int>(ms.size() + failures) < count : Clock::now() < until) {
    const auto t0 = Clock::now();
    auto got = c.Probe(r);
    if (got.ok()) {
      ms.push_back(Ms(Clock::now() - t0));
    } else if (failures++ == 0) {
      first = got.status().ToString();
    }
  }
  return Summarize(std::move(ms), failures, first);
}

struct Phase {
  LatencyStats probes;
  double server_cores = 0;
};

// Probes for `length`, with the server's CPU use meanwhile.
Phase ProbePhase(client::Client& c, pid_t server, const std::string& experiment, double t_s, Clock::duration length) {
  const auto cpu_now = [server] {
    auto seconds = ProcessCpuSeconds(server);
    return seconds.ok() ? *seconds : 0.0;
  };
  const double cpu = cpu_now();
  const auto start = Clock::now();
  Phase p{Probes(c, experiment, t_s, start + length), 0};
  p.server_cores = (cpu_now() - cpu) / (Ms(Clock::now() - start) / 1000);
  return p;
}

std::string Row(const std::string& phase, const LatencyStats& s, double cores) {
  return fmt::format("| {} | {} | {:.2f} | {:.2f} | {:.2f} | {} | {:.2f} |\n", phase, s.samples, s.p50_ms, s.p99_ms,
                     s.max_ms, s.failures, cores);
}

Status Run(const Args& args) {
  const MachineInfo machine = DescribeMachine();
  const std::string load_before = LoadAverage();
  const fs::path tmp = fs::temp_directory_path() / ("ts-bench-fairness." + std::to_string(::getpid()));
  fs::create_directories(tmp);
  auto experiment = import::ReadBundle(args.bundle);
  if (!experiment.ok()) return experiment.status();
  const std::string name = experiment->info.name;
  {
    auto store = store::ExperimentStore::Open(tmp / "bench.db");
    if (!store.ok()) return store.status();
    TS_RETURN_IF_ERROR((*store)->Import(*experiment));
  }
  auto sweep = SweepAtTheLimits(*experiment);
  if (!sweep.ok()) return sweep.status();
  auto server = ServerProcess::Start(args.server, {"--db", (tmp / "bench.db").string(), "--listen", "127.0.0.1:0", "--threads", "2"}, {},
                                     tmp / "server.log", 20s);
  if (!server.ok()) return server.status();
  ServerProcess& s = **server;
  auto connected = client::Client::Connect("127.0.0.1", s.port(), 20s);
  if (!connected.ok()) return connected.status();
  client::Client& c = **connected;
  const double t_probe = 600;

  // One sweep alone, through the client (it also builds the field model).
  (void)Probes(c, name, t_probe, Clock::now(), 5);
  const double cpu0 = ProcessCpuSeconds(s.pid()).value();
  const auto sweep_start = Clock::now();
  {
    client::SweepRequest r;
    const auto& w = sweep->request.sweep_request();
    r.experiment = name;
    for (const auto& p : w.waypoints()) r.waypoints.push_back({{p.position_m().x(), p.position_m().y(), p.position_m().z()}, {}});
    r.speed_m_s = w.speed_m_s();
    r.from_s = w.from_s();
    r.to_s = w.to_s();
    r.every_s = w.every_s();
    auto got = c.Sweep(r);
    if (!got.ok()) return got.status();
  }
  const double sweep_s = Ms(Clock::now() - sweep_start) / 1000;
  const double sweep_cpu_s = ProcessCpuSeconds(s.pid()).value() - cpu0;
  Progress("one sweep at the limits: " + std::to_string(sweep_s) + " s");

  const Phase idle = ProbePhase(c, s.pid(), name, t_probe, kQuietPhase);
  Progress("idle probes done");

  auto flood = SweepFlood::Start(s.port(), args.connections, args.sweeps, sweep->request);
  if (!flood.ok()) return flood.status();
  const Phase flooded =
      ProbePhase(c, s.pid(), name, t_probe, std::chrono::milliseconds(static_cast<int>(args.measure_s * 1000)));
  const LatencyStats& loaded = flooded.probes;
  Progress("probes under the flood done");

  (*flood)->Close();
  auto quiet = WaitUntilQuiet(s.pid(), 60s);
  const double quiet_s = quiet.ok() ? Ms(*quiet) / 1000 : -1;
  const Phase after = ProbePhase(c, s.pid(), name, t_probe, kQuietPhase);
  auto memory = s.Memory();
  (void)s.Stop(5s);
  if (!args.keep) fs::remove_all(tmp);

  std::ostringstream md;
  md << "# Fairness under a sweep flood (issue 15, finding 2)\n\n"
     << "Generated by `bench/net/run-fairness` (`ts_bench_fairness`, " << TS_BENCH_BUILD_TYPE << ") at commit "
     << args.commit << " on " << machine.cpu << " (" << machine.cores << " cores, " << machine.memory << "), "
     << UtcNow() << ", load average " << load_before << " before the run.\n\n"
     << "The real `tunnelsight-server --threads 2` on `" << name << "`. The flood: " << args.connections
     << " raw connections, each pipelining " << args.sweeps << " sweeps at the limits (" << sweep->departures
     << " departures of " << sweep->steps_per_walk << " sub-steps: 95 % of the 10,000,000 a sweep may walk), "
     << (*flood)->bytes_sent() << " bytes sent in all, no reply ever read. One such sweep alone took "
     << sweep_s << " s (" << sweep_cpu_s << " CPU s), so the flood is about "
     << static_cast<int>(args.connections * args.sweeps * sweep_cpu_s / 2 + 0.5)
     << " s of work for the server's two workers. Meanwhile another client sends one-point, one-field probes "
     << "one after another (2 s idle, " << args.measure_s << " s under the flood, 2 s once the server is quiet again after "
     << "the flood's connections closed). Latency is the client's round trip; server cores are its CPU seconds per "
     << "second over the phase (the probing client's own CPU is not counted).\n\n"
     << "| phase | probes | p50 ms | p99 ms | max ms | failed | server cores |\n|---|---|---|---|---|---|---|\n"
     << Row("idle", idle.probes, idle.server_cores) << Row("under the flood", loaded, flooded.server_cores)
     << Row("after the flood's connections closed", after.probes, after.server_cores) << "\n"
     << "After the flood's connections closed, the server fell under 0.1 cores within "
     << (quiet_s >= 0 ? std::to_string(quiet_s) + " s" : std::string("(not within 60 s)"))
     << " (the connections' queued sweeps are dropped when the server sees them go, after the close grace "
     << "of 5 s for replies in flight, and the running ones stop at their next departure).";
  if (memory.ok()) md << " Server peak RSS (VmHWM): " << memory->hwm_kib / 1024 << " MiB.";
  md << "\n\n**Target: a probe's p99 under the flood < " << kTargetP99Ms << " ms: "
     << (loaded.samples > 0 && loaded.failures == 0 && loaded.p99_ms < kTargetP99Ms ? "met" : "NOT met") << "** ("
     << loaded.p99_ms << " ms).\n";
  if (loaded.failures > 0) md << "\nFailures under the flood: " << loaded.failures << " (" << loaded.first_failure << ")\n";
  std::cout << md.str();
  if (!args.out.empty()) {
    std::ofstream out(args.out);
    out << md.str();
    if (!out) return Status::IoError("cannot write " + args.out.string());
  }
  return Status::Ok();
}

}  // namespace
}  // namespace ts::bench

int main(int argc, char** argv) {
  ts::bench::Args args;
  const auto declare = [&args](CLI::App& app) { ts::bench::Declare(app, args); };
  if (auto code = ts::cmdline::ParseOrExit("ts_bench_fairness", declare, argc, argv)) return *code;
  const ts::Status status = ts::bench::Run(args);
  if (!status.ok()) {
    std::cerr << "ts_bench_fairness: " << status.ToString() << "\n";
    return 1;
  }
  return 0;
}
