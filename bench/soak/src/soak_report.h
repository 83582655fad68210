// The soak tool's report: one row per sample (server memory, throughput, query latency, errors so
// far), a summary of the whole run, and every error, as markdown tables. Pure formatting; thread-safe.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "soak_client.h"

namespace ts::soak {

struct SampleRow {
  double at_s = 0;
  std::optional<double> rss_mib, hwm_mib;  // absent: the server's memory is not readable here
  std::optional<int> connections;          // the server's own count
  double keyframes_per_s = 0, mib_per_s = 0;
  std::array<double, kQueryKinds> queries_per_s{};
  double p50_ms = 0, p99_ms = 0, max_ms = 0;  // query latency in the interval
  std::size_t errors = 0;                     // since the start
  // The server's own counters (ServerStatusReply) in the interval: field frames computed and
  // keyframes written to sockets; absent when the status could not be read.
  std::optional<double> frames_computed_per_s, keyframes_sent_per_s;
  // CPU cores used in the interval: the server (when started here), ts_soak, the rest of the machine.
  std::optional<double> server_cores;
  double soak_cores = 0, other_cores = 0;
};

struct SoakSummary {
  std::string setup;  // one line: clients, grid, speed, server
  double seconds = 0;
  std::uint64_t keyframes = 0, keyframe_bytes = 0, reconnects = 0;
  std::array<std::uint64_t, kQueryKinds> queries{};
  double p50_ms = 0, p99_ms = 0, max_ms = 0;
  // Stalls (10 s without a keyframe) and how they ended.
  std::uint64_t stalls = 0, recoveries = 0;
  int stalled_clients = 0;           // clients with at least one stall
  double longest_gap_s = 0;          // the longest time between two keyframes of one client
  int longest_gap_client = -1;
  int silent_at_end = 0;             // clients without a keyframe in the last 10 s of the run
};

// The q-quantile (0..1) of `values` (sorted in place); 0 when empty.
double Quantile(std::vector<double>& values, double q);

// "| t s | RSS MiB | ..." header and separator, and one row.
std::string RowHeader();
std::string FormatRow(const SampleRow& row);
// The whole report: setup, the rows, the summary and the errors (every one, oldest first).
std::string FormatReport(const SoakSummary& summary, const std::vector<SampleRow>& rows,
                         const std::vector<ErrorRecord>& errors);

}  // namespace ts::soak
