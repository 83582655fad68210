// ts_bench_server: the server throughput benchmark of issue 4. Builds a dense copy of Memorial 615B
// in a temporary database, starts the real tunnelsight-server on it, and measures aggregate frame
// throughput to 1, 8, 32 and 64 clients against raw loopback TCP in the same run, seek latency,
// query latency under load and the server's memory; prints the markdown report (report.h) and
// writes it to --out. How the figures are taken: bench/net/run and docs/bench/server-throughput.md.
//
// Usage: ts_bench_server --help (bench_flags.h and Declare below).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <iterator>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "bench_flags.h"
#include "cpu_meter.h"
#include "dense_experiment.h"
#include "latency.h"
#include "machine.h"
#include "raw_loopback.h"
#include "report.h"
#include "server_log.h"
#include "server_process.h"
#include "stream_load.h"
#include "ts/cmdline/report.h"
#include "ts/cmdline/values.h"

namespace ts::bench {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr int kClientCounts[] = {1, 8, 32, 64};
constexpr int kComparisonClientCounts[] = {1, 32};
constexpr int kLoadClients = 32;
// The 32-client throughput target rests on short rounds, so that the raw baselines and the server
// are measured close together in time (report.h: TargetRound), in alternating order. Twenty: one
// round's ratio ranges from about 50 to 120 % here (raw loopback alone jumps between about 3.5 and
// 6 GB/s from one second to the next), and the median of ten still moved by 10 points between runs.
constexpr int kTargetRounds = 20;
constexpr PhaseTiming kTargetRoundTiming{0.3, 1.0};
constexpr int kQueries = 200;  // of each kind
constexpr int kServerThreads = 2;

struct Args : CommonFlags {
  std::vector<std::string> server_env;  // --server-env NAME=VALUE, for experiments
  PhaseTiming timing;
  bool nice_load = false;  // --nice-load: the streaming clients at nice 19
  // --only N --repeat R: after the warm-up, only the throughput phases for N clients, R times
  // (for A/B runs of server changes); no report.
  int only_clients = 0;
  bool only_latency = false;  // --only-latency: the loaded seeks and queries, `repeat` times; no report
  int repeat = 1;
};

void Declare(CLI::App& app, Args& a) {
  using cmdline::AddOption;
  app.name("ts_bench_server");
  app.description("The server throughput benchmark (docs/bench/server-throughput.md, bench/net/run).");
  DeclareCommonFlags(app, a, a.timing.measure_s);
  AddOption(
      app, "--server-env", "NAME=VALUE",
      [&a](std::string_view text) {
        if (text.find('=') == std::string_view::npos || text.starts_with('=')) return cmdline::NotA(text, "NAME=VALUE");
        a.server_env.emplace_back(text);
        return Status::Ok();
      },
      "an environment variable of the server (repeatable), for experiments");
  app.add_flag("--nice-load", a.nice_load, "the streaming clients at nice 19");
  AddOption(app, "--warmup-s", "S", a.timing.warmup_s,
            cmdline::Number("a number of seconds from 0 to 600", 0, 600), "each phase's warm-up, not counted");
  const auto count = cmdline::Whole<int>("a whole number from 1 to 256", 1, 256);
  AddOption(app, "--only", "N", a.only_clients, count,
            "after the warm-up only the throughput phases for N clients, side by side (no report)");
  app.add_flag("--only-latency", a.only_latency, "after the warm-up only the seeks and queries under load (no report)");
  AddOption(app, "--repeat", "K", a.repeat, count, "with --only or --only-latency: K times");
}

void Progress(const std::string& line) { std::cerr << "ts_bench_server: " << line << std::endl; }

// The server's counters as the report keeps them.
Result<ServerCounters> Counters(std::uint16_t port) {
  auto s = QueryServerStatus(port);
  if (!s.ok()) return s.status();
  return ServerCounters{s->frames_computed(), s->keyframes_sent()};
}

struct PhaseOutcome {
  StreamRow row;
  std::uint64_t rss_last_kib = 0, rss_max_kib = 0;
};

// `clients` clients stream for the warm-up and the measured interval; the server's memory is
// sampled every 0.25 s of the measured interval.
Result<PhaseOutcome> RunStreamPhase(ClientKind kind, const ServerProcess& server, const StreamScenario& scenario,
                                    int clients, const PhaseTiming& timing) {
  auto load = StreamLoad::Start(kind, server.port(), scenario, clients);
  if (!load.ok()) return load.status();
  std::this_thread::sleep_for(std::chrono::duration<double>(timing.warmup_s));
  PhaseOutcome out;
  CpuMeter cpu(server.pid());
  cpu.Begin();
  const LoadSnapshot s0 = (*load)->Sample();
  const auto t0 = Clock::now();
  const auto end = t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timing.measure_s));
  while (Clock::now() < end) {
    std::this_thread::sleep_for(std::min<Clock::duration>(std::chrono::milliseconds(250), end - Clock::now()));
    if (auto m = server.Memory(); m.ok()) {
      out.rss_last_kib = m->rss_kib;
      out.rss_max_kib = std::max(out.rss_max_kib, m->rss_kib);
    }
  }
  const LoadSnapshot s1 = (*load)->Sample();
  const auto t1 = Clock::now();
  const CpuUse use = cpu.End();
  TS_RETURN_IF_ERROR((*load)->Stop());
  out.row.kind = kind;
  out.row.timeout_examples = (*load)->TimeoutExamples(3);
  out.row.server = Throughput{clients, s1.bytes - s0.bytes, std::chrono::duration<double>(t1 - t0).count(), use};
  out.row.delta = LoadSnapshot{s1.bytes - s0.bytes, s1.keyframes - s0.keyframes, s1.windows - s0.windows,
                               s1.timeouts - s0.timeouts};
  return out;
}

// The latency phases' requests in the server's log. Their connections are told apart by how many
// requests of a kind they made (the streaming clients make fewer), idle first: the seek clients
// made two setup requests and `seeks` seeks, the query clients one uncounted request and
// kQueries counted ones of each kind.
ServerSide ServerSideOf(const std::string& log, int seeks) {
  const std::vector<LoggedRequest> requests = ParseRequestLog(log);
  auto phases = [&](std::string_view kind, std::size_t setup, std::size_t counted) {
    std::vector<LatencyStats> out;
    for (auto& durations : DurationsByClient(requests, kind)) {
      if (durations.size() != setup + counted) continue;
      out.push_back(Summarize(std::vector<double>(durations.begin() + static_cast<long>(setup), durations.end())));
    }
    return out;
  };
  auto assign = [](const std::vector<LatencyStats>& found, std::optional<LatencyStats>& idle,
                   std::optional<LatencyStats>& loaded) {
    if (found.size() != 2) return;  // not told apart: say nothing rather than something wrong
    idle = found[0];
    loaded = found[1];
  };
  ServerSide side;
  assign(phases("playback", 2, static_cast<std::size_t>(seeks)), side.seek_idle, side.seek_loaded);
  assign(phases("probe", 1, static_cast<std::size_t>(kQueries)), side.probe_idle, side.probe_loaded);
  assign(phases("visibility", 1, static_cast<std::size_t>(kQueries)), side.visibility_idle, side.visibility_loaded);
  assign(phases("dose", 1, static_cast<std::size_t>(kQueries)), side.dose_idle, side.dose_loaded);
  return side;
}

std::string FileText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// One side-by-side round for `clients`: the raw baselines (one message; the frame cache's
// footprint), then the server to as many skimming clients (whose phase also gives the memory); or,
// `server_first`, the same in the opposite order.
struct Round {
  TargetRound figures;
  PhaseOutcome phase;
};
Result<Round> MeasureRound(const BenchResults& r, const ServerProcess& s, int clients, const PhaseTiming& timing,
                           bool server_first = false) {
  Result<Throughput> raw = Status::Unavailable("not measured"), raw_footprint = raw;
  Result<PhaseOutcome> phase = Status::Unavailable("not measured");
  auto measure_raw = [&](Result<Throughput>& out, std::size_t distinct) {
    out = MeasureRawLoopback(clients, r.warm.max_frame_bytes, distinct, SenderPlacement::kSameProcess, timing, s.pid());
    return out.status();
  };
  std::vector<std::function<Status()>> steps = {
      [&] { return measure_raw(raw, 1); },
      [&] { return measure_raw(raw_footprint, r.warm.keyframes_total); },
      [&] {
        phase = RunStreamPhase(ClientKind::kSkim, s, r.scenario, clients, timing);
        if (phase.ok()) return Status::Ok();
        return Status(phase.status().code(), std::to_string(clients) + " skimming clients: " + phase.status().message());
      }};
  if (server_first) std::reverse(steps.begin(), steps.end());
  for (const auto& step : steps) TS_RETURN_IF_ERROR(step());
  phase->row.raw = *raw;
  phase->row.raw_footprint = *raw_footprint;
  return Round{TargetRound{*raw, *raw_footprint, phase->row.server}, std::move(phase).value()};
}

// "4.81 GB/s (cpu 1.04 + 0.93, 0.216 + 0.193 core-s/GB)": the throughput, the cores of the server
// (or child sender) and of this process, and each per gigabyte.
std::string Gbps(const Throughput& t) {
  const double gb = t.BytesPerSecond() / 1e9;
  return fmt::format("{:>5.2f} GB/s (cpu {:.2f} + {:.2f}, {:.3f} + {:.3f} core-s/GB)", gb, t.cpu.server_cores,
                     t.cpu.bench_cores, gb > 0 ? t.cpu.server_cores / gb : 0.0, gb > 0 ? t.cpu.bench_cores / gb : 0.0);
}

// --only N: the raw baselines and N skimming clients, side by side, `repeat` times; with the raw
// sender also in a child process (whose CPU is then told apart from the readers'), for one message
// and for the frame cache's footprint.
Status Explore(const Args& args, const BenchResults& r, const ServerProcess& s) {
  const int n = args.only_clients;
  for (int rep = 0; rep < args.repeat; ++rep) {
    auto child = MeasureRawLoopback(n, r.warm.max_frame_bytes, 1, SenderPlacement::kChildProcess, args.timing, s.pid());
    if (!child.ok()) return child.status();
    auto child_footprint = MeasureRawLoopback(n, r.warm.max_frame_bytes, r.warm.keyframes_total,
                                              SenderPlacement::kChildProcess, args.timing, s.pid());
    if (!child_footprint.ok()) return child_footprint.status();
    auto round = MeasureRound(r, s, n, args.timing);
    if (!round.ok()) return round.status();
    const TargetRound& f = round->figures;
    const Throughput& t = f.server;
    const double kf = static_cast<double>(round->phase.row.delta.keyframes);
    auto ratio = [&](const Throughput& raw) { return 100 * t.BytesPerSecond() / raw.BytesPerSecond(); };
    std::printf("%d clients, round %d: server %s, %.1f switches/keyframe\n"
                "  raw one message:  same process %s, child %s\n"
                "  raw footprint:    same process %s, child %s\n"
                "  ratio to each: %.0f %% / %.0f %% / %.0f %% / %.0f %%\n",
                n, rep + 1, Gbps(t).c_str(), kf > 0 ? static_cast<double>(t.cpu.server_context_switches) / kf : 0.0,
                Gbps(f.raw).c_str(), Gbps(*child).c_str(), Gbps(f.raw_footprint).c_str(), Gbps(*child_footprint).c_str(),
                ratio(f.raw), ratio(*child), ratio(f.raw_footprint), ratio(*child_footprint));
    std::fflush(stdout);
  }
  return Status::Ok();
}

// Seeks and queries while kLoadClients skimming clients stream, and what those received meanwhile.
struct LoadedLatency {
  LatencyStats seeks;
  QueryLatency queries;
  Throughput load;
};
Result<LoadedLatency> MeasureLoadedLatency(const Args& args, const BenchResults& r, const ServerProcess& s,
                                           std::uint32_t seed) {
  auto load = StreamLoad::Start(ClientKind::kSkim, s.port(), r.scenario, kLoadClients);
  if (!load.ok()) return load.status();
  std::this_thread::sleep_for(std::chrono::duration<double>(args.timing.warmup_s));
  CpuMeter cpu(s.pid());
  cpu.Begin();
  const LoadSnapshot l0 = (*load)->Sample();
  const auto t0 = Clock::now();
  SeekOptions seek_options = r.seek_options;
  seek_options.seed = seed;
  auto seeks = MeasureSeekLatency(s.port(), r.scenario, seek_options);
  auto queries = seeks.ok() ? MeasureQueryLatency(s.port(), r.scenario.experiment, kQueries, seed + 6)
                            : Result<QueryLatency>(seeks.status());
  const LoadSnapshot l1 = (*load)->Sample();
  const auto t1 = Clock::now();
  const CpuUse use = cpu.End();
  const Status stopped = (*load)->Stop();
  if (!seeks.ok()) return Status(seeks.status().code(), "seeks under load: " + seeks.status().message());
  if (!queries.ok()) return Status(queries.status().code(), "queries under load: " + queries.status().message());
  TS_RETURN_IF_ERROR(stopped);
  return LoadedLatency{*seeks, *queries,
                       Throughput{kLoadClients, l1.bytes - l0.bytes, std::chrono::duration<double>(t1 - t0).count(), use}};
}

// --only-latency: the loaded seeks and queries alone, `repeat` times (for A/B runs of server changes).
Status ExploreLatency(const Args& args, const BenchResults& r, const ServerProcess& s) {
  auto line = [](const char* what, const LatencyStats& l) {
    std::printf("  %-10s p50 %6.2f ms  p99 %6.2f ms  max %6.2f ms  failed %zu\n", what, l.p50_ms, l.p99_ms, l.max_ms,
                l.failures);
  };
  for (int rep = 0; rep < args.repeat; ++rep) {
    auto loaded = MeasureLoadedLatency(args, r, s, r.seek_options.seed + 1 + static_cast<std::uint32_t>(rep) * 100);
    if (!loaded.ok()) return loaded.status();
    std::printf("latency under %d skimming clients, round %d (they received %.2f GB/s; cpu server %.2f, bench %.2f, "
                "others %.2f):\n",
                kLoadClients, rep + 1, loaded->load.BytesPerSecond() / 1e9, loaded->load.cpu.server_cores,
                loaded->load.cpu.bench_cores, loaded->load.cpu.other_cores);
    line("seek", loaded->seeks);
    line("probe", loaded->queries.probe);
    line("visibility", loaded->queries.visibility);
    line("dose", loaded->queries.dose);
    std::fflush(stdout);
  }
  return Status::Ok();
}

Status Run(const Args& args, BenchResults& r, const fs::path& tmp) {
  const auto started = Clock::now();
  r.machine = DescribeMachine();
  r.date = UtcNow();
  r.commit = args.commit;
  r.build_type = TS_BENCH_BUILD_TYPE;
  r.load_start = LoadAverage();
  r.timing = args.timing;
  r.server_binary = args.server.string();
  r.server_threads = kServerThreads;
  r.server_env = args.server_env;
  r.load_clients = kLoadClients;
  r.scenario.experiment = "bench-dense";
  r.scenario.nice = args.nice_load;

  const fs::path db = tmp / "bench.db";
  auto keyframes = MakeDenseDatabase(args.bundle, ResampleSpec{"bench-dense", 600, 1200, 1}, db);
  if (!keyframes.ok()) return keyframes.status();
  r.keyframes = *keyframes;
  Progress("database with " + std::to_string(r.keyframes) + " sample times in " + db.string());

  const fs::path log = tmp / "server.log";
  auto server = ServerProcess::Start(args.server,
                                     {"--db", db.string(), "--listen", "127.0.0.1:0", "--threads",
                                      std::to_string(kServerThreads)},
                                     args.server_env, log, std::chrono::seconds(20));
  if (!server.ok()) return server.status();
  ServerProcess& s = **server;
  Progress("server pid " + std::to_string(s.pid()) + " on port " + std::to_string(s.port()));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  if (auto m = s.Memory(); m.ok()) r.rss_fresh_kib = m->rss_kib;

  StreamScenario warm = r.scenario;
  warm.speed = 4;  // slow enough that the server computes each frame before the playback passes it
  warm.window_timeout = std::chrono::seconds(10);
  auto pass = WarmFrameCache(s.port(), warm);
  if (!pass.ok()) return pass.status();
  r.warm = *pass;
  Progress("frame cache warm: " + std::to_string(r.warm.keyframes_seen) + " keyframes of " +
           std::to_string(r.warm.max_frame_bytes) + " bytes in " + std::to_string(r.warm.seconds) + " s");
  if (r.warm.max_frame_bytes == 0) return Status::Unavailable("the warm-up pass received no keyframe");
  auto counters = Counters(s.port());
  if (!counters.ok()) return counters.status();
  r.after_warm = *counters;
  if (auto m = s.Memory(); m.ok()) r.rss_warm_kib = m->rss_kib;

  if (args.only_latency) {
    TS_RETURN_IF_ERROR(ExploreLatency(args, r, s));
    (void)s.Stop(std::chrono::seconds(10));
    return Status::Ok();
  }
  if (args.only_clients > 0) {
    TS_RETURN_IF_ERROR(Explore(args, r, s));
    (void)s.Stop(std::chrono::seconds(10));
    return Status::Ok();
  }

  for (int n : kClientCounts) {
    auto round = MeasureRound(r, s, n, args.timing);
    if (!round.ok()) return round.status();
    const TargetRound& f = round->figures;
    r.raw.push_back(f.raw);
    r.raw_footprint.push_back(f.raw_footprint);
    r.streams.push_back(round->phase.row);
    if (n == 64) {
      r.rss_64_kib = round->phase.rss_last_kib;
      r.rss_64_max_kib = round->phase.rss_max_kib;
    }
    Progress(std::to_string(n) + " skimming clients: " + std::to_string(f.server.BytesPerSecond() / 1e9) +
             " GB/s, raw " + std::to_string(f.raw.BytesPerSecond() / 1e9) + " GB/s (one message), " +
             std::to_string(f.raw_footprint.BytesPerSecond() / 1e9) + " GB/s (the frame cache's footprint)");
  }
  // The 32-client target's rounds (report.h), after the table's rows.
  r.target_timing = kTargetRoundTiming;
  for (int i = 0; i < kTargetRounds; ++i) {
    auto round = MeasureRound(r, s, kLoadClients, kTargetRoundTiming, i % 2 == 1);
    if (!round.ok()) return Status(round.status().code(), "target round: " + round.status().message());
    const TargetRound& f = round->figures;
    r.target_rounds.push_back(f);
    Progress("target round " + std::to_string(i + 1) + ": " + std::to_string(f.server.BytesPerSecond() / 1e9) +
             " GB/s, raw " + std::to_string(f.raw.BytesPerSecond() / 1e9) + " / " +
             std::to_string(f.raw_footprint.BytesPerSecond() / 1e9));
  }

  // The costlier clients, for comparison: on a machine whose cores the clients share with the
  // server, what a client spends per byte is taken from the server.
  for (ClientKind kind : {ClientKind::kLight, ClientKind::kSceneClient}) {
    for (int n : kComparisonClientCounts) {
      auto phase = RunStreamPhase(kind, s, r.scenario, n, args.timing);
      if (!phase.ok()) return Status(phase.status().code(), std::to_string(n) + " " + Describe(kind).name + " clients: " + phase.status().message());
      for (std::size_t i = 0; i < r.raw.size(); ++i) {
        if (r.raw[i].clients != n) continue;
        phase->row.raw = r.raw[i];
        phase->row.raw_footprint = r.raw_footprint[i];
      }
      r.streams.push_back(phase->row);
      Progress(std::to_string(n) + " " + Describe(kind).name + " clients: " +
               std::to_string(phase->row.server.BytesPerSecond() / 1e9) + " GB/s");
    }
  }
  counters = Counters(s.port());
  if (!counters.ok()) return counters.status();
  r.after_throughput = *counters;

  CpuMeter idle_cpu(s.pid());
  idle_cpu.Begin();
  auto idle = MeasureSeekLatency(s.port(), r.scenario, r.seek_options);
  if (!idle.ok()) return Status(idle.status().code(), "seeks, idle: " + idle.status().message());
  r.seek_idle = *idle;
  auto idle_queries = MeasureQueryLatency(s.port(), r.scenario.experiment, kQueries, 5);
  if (!idle_queries.ok()) return Status(idle_queries.status().code(), "queries, idle: " + idle_queries.status().message());
  r.queries_idle = *idle_queries;
  r.idle_latency_cpu = idle_cpu.End();
  Progress("idle: seek p99 " + std::to_string(r.seek_idle.p99_ms) + " ms, probe p99 " +
           std::to_string(r.queries_idle.probe.p99_ms) + " ms");

  {
    auto loaded = MeasureLoadedLatency(args, r, s, r.seek_options.seed + 1);
    if (!loaded.ok()) return loaded.status();
    r.seek_loaded = loaded->seeks;
    r.queries = loaded->queries;
    r.load_during_latency = loaded->load;
    Progress("seek under load p99 " + std::to_string(r.seek_loaded.p99_ms) + " ms; probe p99 " +
             std::to_string(r.queries.probe.p99_ms) + " ms");
  }

  counters = Counters(s.port());
  if (!counters.ok()) return counters.status();
  r.at_end = *counters;
  if (auto m = s.Memory(); m.ok()) r.hwm_kib = m->hwm_kib;
  auto code = s.Stop(std::chrono::seconds(10));
  r.server_exit_code = code.ok() ? *code : -1;
  const std::string text = FileText(log);
  r.server_log_bytes = text.size();
  r.server_log_lines = static_cast<std::uint64_t>(std::count(text.begin(), text.end(), '\n'));
  r.server_side = ServerSideOf(text, r.seek_options.seeks);
  r.load_end = LoadAverage();
  r.total_seconds = std::chrono::duration<double>(Clock::now() - started).count();
  return Status::Ok();
}

int Main(int argc, char** argv) {
  Args args;
  if (auto code = cmdline::ParseOrExit("ts_bench_server", [&args](CLI::App& app) { Declare(app, args); }, argc, argv)) {
    return *code;
  }
  const fs::path tmp = fs::temp_directory_path() /
                       ("ts-bench-server-" + std::to_string(getpid()) + "-" +
                        std::to_string(Clock::now().time_since_epoch().count()));
  std::error_code ec;
  fs::create_directories(tmp, ec);
  if (ec) {
    std::cerr << "ts_bench_server: cannot create " << tmp << ": " << ec.message() << "\n";
    return 1;
  }
  BenchResults results;
  const Status status = Run(args, results, tmp);
  if (!status.ok()) {
    // What the server said last is the first thing to read when a phase failed.
    const std::string log = FileText(tmp / "server.log");
    const std::size_t from = log.size() > 4000 ? log.size() - 4000 : 0;
    if (!log.empty()) std::cerr << "ts_bench_server: the server's stderr ends with:\n" << log.substr(from) << "\n";
  }
  if (args.keep) {
    Progress("kept " + tmp.string());
  } else {
    fs::remove_all(tmp, ec);
  }
  if (!status.ok()) {
    std::cerr << "ts_bench_server: " << status.ToString() << "\n";
    return 1;
  }
  if (args.only_clients > 0 || args.only_latency) return 0;
  const std::string report = RenderMarkdown(results);
  std::cout << report;
  if (!args.out.empty()) {
    if (args.out.has_parent_path()) fs::create_directories(args.out.parent_path(), ec);
    std::ofstream out(args.out, std::ios::binary | std::ios::trunc);
    out << report;
    if (!out) {
      std::cerr << "ts_bench_server: cannot write " << args.out << "\n";
      return 1;
    }
    Progress("wrote " + args.out.string());
  }
  return 0;
}

}  // namespace
}  // namespace ts::bench

int main(int argc, char** argv) {
  if (argc > 1 && std::string_view(argv[1]) == "--raw-sender") return ts::bench::RunRawSender(argc, argv);
  return ts::bench::Main(argc, argv);
}
