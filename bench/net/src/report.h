// Everything one run of ts_bench_server measured, and its markdown report (the tables, the target
// verdicts and how the figures were taken), as printed and as written to
// docs/bench/server-throughput.md. Plain values and a pure function; thread-safe.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "latency.h"
#include "machine.h"
#include "stream_load.h"
#include "throughput.h"

namespace ts::bench {

struct StreamRow {
  ClientKind kind = ClientKind::kLight;
  Throughput server;  // keyframe bytes received by the clients
  LoadSnapshot delta;  // over the measured interval
  std::optional<Throughput> raw;  // the raw loopback figure of the same N, this run: one hot message
  std::optional<Throughput> raw_footprint;  // ... and messages spanning the frame cache's footprint
  std::vector<std::string> timeout_examples;  // windows given up on, described
};

// The server's own handling time of the latency phases' requests, from its request log: idle
// and loaded each; absent where the log did not tell.
struct ServerSide {
  std::optional<LatencyStats> seek_idle, seek_loaded;
  std::optional<LatencyStats> probe_idle, probe_loaded, visibility_idle, visibility_loaded, dose_idle, dose_loaded;
};

struct ServerCounters {
  std::uint64_t frames_computed = 0, keyframes_sent = 0;
};

// One round of the 32-client target: the two raw baselines and the server, measured one right after
// the other in short phases (the machine's loopback throughput drifts by more than the target's
// margin within seconds), every other round in the opposite order.
struct TargetRound {
  Throughput raw, raw_footprint, server;
};

struct BenchResults {
  MachineInfo machine;
  std::string date, commit, build_type, load_start, load_end;
  std::string server_binary;
  std::vector<std::string> server_env;  // extra environment of the server child
  int server_threads = 2;
  PhaseTiming timing;
  StreamScenario scenario;
  std::size_t keyframes = 0;  // in the bench experiment
  WarmPass warm;
  ServerCounters after_warm, after_throughput, at_end;
  std::vector<Throughput> raw, raw_footprint;  // per N: one hot message; keyframes_total distinct ones
  std::vector<StreamRow> streams;
  std::vector<TargetRound> target_rounds;
  PhaseTiming target_timing;  // of each phase of a target round
  LatencyStats seek_idle, seek_loaded;
  SeekOptions seek_options;
  QueryLatency queries, queries_idle;
  Throughput load_during_latency;  // the 32 light clients while seeks and queries ran
  CpuUse idle_latency_cpu;         // while the idle seeks and queries ran
  ServerSide server_side;
  int load_clients = 32;
  std::uint64_t rss_fresh_kib = 0, rss_warm_kib = 0, rss_64_kib = 0, rss_64_max_kib = 0, hwm_kib = 0;
  std::uint64_t server_log_bytes = 0, server_log_lines = 0;
  int server_exit_code = 0;
  double total_seconds = 0;
};

std::string RenderMarkdown(const BenchResults& r);

}  // namespace ts::bench
