#include "report.h"

#include <fmt/format.h>

#include <algorithm>
#include <sstream>

#include "skim_decoder.h"
#include "ts/transport/any_stream.h"

namespace ts::bench {
namespace {

std::string Fixed(double v, int digits) { return fmt::format("{:.{}f}", v, digits); }

std::string GBs(double bytes_per_s) { return Fixed(bytes_per_s / 1e9, 2) + " GB/s"; }
std::string Gbit(double bytes_per_s) { return Fixed(bytes_per_s * 8 / 1e9, 1) + " Gbit/s"; }
std::string MiB(std::uint64_t kib) { return Fixed(static_cast<double>(kib) / 1024.0, 0) + " MiB"; }
std::string Ms(double ms) { return Fixed(ms, ms < 10 ? 2 : 1) + " ms"; }
// "1.20 / 0.70 / 0.10 cores" (server, bench, others) or "0.70 / 0.10 cores" without the server.
std::string Cpu(const CpuUse& c, bool with_server) {
  return (with_server ? Fixed(c.server_cores, 2) + " / " : std::string()) + Fixed(c.bench_cores, 2) + " / " +
         Fixed(c.other_cores, 2);
}
// Phases in which the rest of the machine took this much CPU are marked as disturbed.
constexpr double kBusyCores = 0.5;
constexpr const char* kBusyMark = "†";
std::string Busy(const CpuUse& c) { return c.other_cores > kBusyCores ? std::string(" ") + kBusyMark : std::string(); }
std::string Verdict(bool pass) { return pass ? "**PASS**" : "**FAIL**"; }

void LatencyRow(std::ostringstream& out, const std::string& what, const LatencyStats& s,
                const std::optional<LatencyStats>& server) {
  out << "| " << what << " | " << s.samples << " | " << Ms(s.p50_ms) << " | " << Ms(s.p99_ms) << " | " << Ms(s.max_ms)
      << " | " << (server ? Ms(server->p50_ms) + " / " + Ms(server->p99_ms) : std::string("–")) << " | " << s.failures
      << (s.first_failure.empty() ? "" : " (" + s.first_failure + ")") << " |\n";
}

double RatioToRaw(const TargetRound& t) { return t.server.BytesPerSecond() / t.raw.BytesPerSecond(); }
double RatioToFootprint(const TargetRound& t) { return t.server.BytesPerSecond() / t.raw_footprint.BytesPerSecond(); }

// The median of `of` over `rounds` (the mean of the middle two for an even count). REQUIRES: not empty.
template <typename Of>
double MedianOf(const std::vector<TargetRound>& rounds, Of of) {
  std::vector<double> v;
  for (const TargetRound& t : rounds) v.push_back(of(t));
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

std::string RenderMarkdown(const BenchResults& r) {
  std::ostringstream out;
  const double frame_mb = static_cast<double>(r.warm.max_frame_bytes) / 1e6;
  out << "# Server throughput (issue 4)\n\n"
      << "Written by `bench/net/run` (`ts_bench_server`); every figure below is from the run described here.\n\n"
      << "| | |\n|---|---|\n"
      << "| machine | " << r.machine.cpu << ", " << r.machine.cores << " cores, " << r.machine.memory << " |\n"
      << "| system | " << r.machine.os << ", Linux " << r.machine.kernel << " |\n"
      << "| date | " << r.date << " |\n"
      << "| commit | " << r.commit << " |\n"
      << "| build | " << r.build_type << " |\n"
      << "| load average (1, 5, 15 min) | at start " << r.load_start << "; at end " << r.load_end << " |\n"
      << "| server | `tunnelsight-server --threads " << r.server_threads
      << "` (child process, 2 network threads, 2 keyframe writers)";
  for (const auto& e : r.server_env) out << ", environment `" << e << "`";
  if (r.scenario.nice) out << "; the streaming clients run at nice 19 (`--nice-load`)";
  out << " |\n"
      << "| run time | " << Fixed(r.total_seconds, 0) << " s |\n\n";

  out << "## Setup\n\n"
      << "- Experiment `" << r.scenario.experiment << "`: `samples/memorial-615b` read with the bundle importer, every "
      << "sensor resampled to 1 s steps over t = 600 to 1200 s (linear in time, NaN where the source has no value), "
      << "stored with `ts::store`: " << r.keyframes << " keyframes.\n"
      << "- Scene: temperature, float32, the whole tunnel on " << r.scenario.nx << " x " << r.scenario.ny << " x "
      << r.scenario.nz << " = " << r.scenario.nx * r.scenario.ny * r.scenario.nz << " points; one keyframe is "
      << r.warm.max_frame_bytes << " bytes on the wire (" << Fixed(frame_mb, 2) << " MB). lookahead_s "
      << Fixed(r.scenario.lookahead_s, 0) << ", speed " << Fixed(r.scenario.speed, 0) << ", loop, play.\n"
      << "- Each client seeks to the next window (windows start every " << r.scenario.window
      << " keyframes, cycling through the record; client i starts at window i) and reads until it holds the "
      << r.scenario.window << " keyframes of that window or " << r.scenario.window_timeout.count()
      << " ms passed (a timeout), counting every byte received.\n"
      << "- Frame cache warmed first by one light client walking every window at speed 4: " << r.warm.keyframes_seen
      << " of " << r.warm.keyframes_total << " keyframes in " << Fixed(r.warm.seconds, 1) << " s ("
      << r.warm.windows_timed_out << " windows timed out); `frames_computed` " << r.after_warm.frames_computed
      << " after it, " << r.after_throughput.frames_computed << " after the throughput phases, "
      << r.at_end.frames_computed << " at the end"
      << (r.at_end.frames_computed == r.after_warm.frames_computed
              ? " (equal: every later frame came from the cache).\n"
              : " (not equal: the cache did not hold every frame, and later phases computed some again).\n")
      << "- Three kinds of client. Skimming clients (the targets' rows) find frame boundaries and parse small "
      << "messages whole, but of a keyframe read only its head (scene, index, time) from the first "
      << kSkimPrefixBytes << " bytes and skip its values without copying them: per byte they cost what a raw "
      << "loopback reader costs, so that the ratio measures the server, not the clients it shares the cores with. "
      << "Light clients parse every Envelope with `ts::proto` (`FrameDecoder`; a copy of the values into the "
      << "message) but do not decode values. SceneClients are the real client library, which decodes every "
      << "keyframe on its reader thread.\n"
      << "- Raw loopback: an in-process Boost.Asio sender on 2 threads writes " << r.warm.max_frame_bytes
      << "-byte messages back to back (one `async_write` in flight per connection, up to "
      << transport::kMaxWriteBytes / 1024 << " KiB per system call as the server's writes: `transport::LargeWrites`) "
      << "to N reader threads doing "
      << "blocking `recv` into a 256 KiB buffer (the light clients' buffer size), twice: with *one* message, "
      << "the same cache-hot bytes copied by every write, and with *" << r.warm.keyframes_total
      << " distinct* messages, each connection walking them from its own start, so that the sender reads from "
      << "as much memory as the server's frame cache holds (" << Fixed(static_cast<double>(r.warm.keyframes_total) *
                                                                     static_cast<double>(r.warm.max_frame_bytes) / 1048576.0, 0)
      << " MiB), as the server's writes must. Both measured just before the server phase of the same N.\n"
      << "- Every phase: " << Fixed(r.timing.warmup_s, 1) << " s warm-up, then " << Fixed(r.timing.measure_s, 1)
      << " s measured. Clients, readers and the server share the machine's " << r.machine.cores << " cores (and "
      << "with whatever else runs on it: the CPU columns say how much), so figures under load include waiting for a "
      << "core that the benchmark's own clients hold.\n\n";

  out << "## Aggregate frame throughput\n\n"
      << "CPU is in cores (CPU seconds per second) over the measured interval: the server child, this benchmark's "
      << "process (clients; for raw loopback the sender and readers) and everything else on the machine.\n\n"
      << "| clients | client | server → clients | keyframes/s | raw loopback, same N: one message / frame-cache "
         "footprint | ratio to each | CPU server / bench / "
         "others | server page faults / context switches per keyframe | windows done / timed out |\n"
      << "|---:|---|---:|---:|---:|---:|---|---:|---:|\n";
  for (const auto& row : r.streams) {
    const double kf_s = row.server.seconds > 0 ? static_cast<double>(row.delta.keyframes) / row.server.seconds : 0;
    out << "| " << row.server.clients << " | " << Describe(row.kind).description << " | " << GBs(row.server.BytesPerSecond()) << " ("
        << Gbit(row.server.BytesPerSecond()) << ") | " << Fixed(kf_s, 0) << " | ";
    if (row.raw && row.raw_footprint) {
      out << GBs(row.raw->BytesPerSecond()) << " / " << GBs(row.raw_footprint->BytesPerSecond()) << " | "
          << Fixed(100.0 * row.server.BytesPerSecond() / row.raw->BytesPerSecond(), 0) << " % / "
          << Fixed(100.0 * row.server.BytesPerSecond() / row.raw_footprint->BytesPerSecond(), 0) << " %";
    } else {
      out << "– | –";
    }
    auto per_keyframe = [&](std::uint64_t count) {
      return row.delta.keyframes > 0 ? static_cast<double>(count) / static_cast<double>(row.delta.keyframes) : 0.0;
    };
    out << " | " << Cpu(row.server.cpu, true) << Busy(row.server.cpu) << " | "
        << Fixed(per_keyframe(row.server.cpu.server_minor_faults), 1)
        << " / " << Fixed(per_keyframe(row.server.cpu.server_context_switches), 1) << " | " << row.delta.windows << " / "
        << row.delta.timeouts << " |\n";
  }
  out << "\n| readers | raw loopback, one message | CPU bench / others | raw loopback, frame-cache footprint | CPU "
         "bench / others |\n|---:|---:|---|---:|---|\n";
  for (std::size_t i = 0; i < r.raw.size() && i < r.raw_footprint.size(); ++i) {
    const Throughput& hot = r.raw[i];
    const Throughput& wide = r.raw_footprint[i];
    out << "| " << hot.clients << " | " << GBs(hot.BytesPerSecond()) << " (" << Gbit(hot.BytesPerSecond()) << ") | "
        << Cpu(hot.cpu, false) << Busy(hot.cpu) << " | " << GBs(wide.BytesPerSecond()) << " ("
        << Gbit(wide.BytesPerSecond()) << ") | " << Cpu(wide.cpu, false) << Busy(wide.cpu) << " |\n";
  }
  bool busy = r.load_during_latency.cpu.other_cores > kBusyCores || r.idle_latency_cpu.other_cores > kBusyCores;
  for (const auto& raw : r.raw) busy = busy || raw.cpu.other_cores > kBusyCores;
  for (const auto& raw : r.raw_footprint) busy = busy || raw.cpu.other_cores > kBusyCores;
  for (const auto& row : r.streams) busy = busy || row.server.cpu.other_cores > kBusyCores;
  if (busy) {
    out << "\n" << kBusyMark << " other processes took more than " << Fixed(kBusyCores, 1)
        << " cores during that phase (here or in a latency phase below): its figure is not comparable with the "
           "others.\n";
  }
  bool any_timeout = false;
  for (const auto& row : r.streams) any_timeout = any_timeout || !row.timeout_examples.empty();
  if (any_timeout || !r.warm.first_timeout.empty()) {
    out << "\nWindows given up on (the first per client, up to three clients per row):\n\n";
    if (!r.warm.first_timeout.empty()) out << "- warm-up pass: " << r.warm.first_timeout << "\n";
    for (const auto& row : r.streams) {
      for (const auto& e : row.timeout_examples) {
        out << "- " << row.server.clients << " " << Describe(row.kind).name << " clients"
            << ": " << e << "\n";
      }
    }
  }

  if (!r.target_rounds.empty()) {
    out << "\n## Throughput with 32 clients, round by round\n\n"
        << "This machine's loopback throughput drifts by more than the target's margin within seconds (the raw "
        << "baseline alone varies by a third between the phases above), so the 32-client target rests on "
        << r.target_rounds.size() << " short rounds, each the raw baselines and the server right after one another ("
        << Fixed(r.target_timing.warmup_s, 1) << " s warm-up, " << Fixed(r.target_timing.measure_s, 1)
        << " s measured per phase; raw, then server in odd rounds, server first in even ones), after the table's "
        << "rows. The verdict takes the median of the rounds' ratios.\n\n"
        << "| round | server → 32 clients | raw, one message | raw, frame-cache footprint | ratio to each | CPU "
           "server / bench / others |\n|---:|---:|---:|---:|---:|---|\n";
    for (std::size_t i = 0; i < r.target_rounds.size(); ++i) {
      const TargetRound& t = r.target_rounds[i];
      out << "| " << i + 1 << " | " << GBs(t.server.BytesPerSecond()) << Busy(t.server.cpu) << " | "
          << GBs(t.raw.BytesPerSecond()) << Busy(t.raw.cpu) << " | " << GBs(t.raw_footprint.BytesPerSecond())
          << Busy(t.raw_footprint.cpu) << " | "
          << Fixed(100 * RatioToRaw(t), 0) << " % / " << Fixed(100 * RatioToFootprint(t), 0) << " % | "
          << Cpu(t.server.cpu, true) << " |\n";
    }
    out << "| median | " << GBs(MedianOf(r.target_rounds, [](const TargetRound& t) { return t.server.BytesPerSecond(); }))
        << " | " << GBs(MedianOf(r.target_rounds, [](const TargetRound& t) { return t.raw.BytesPerSecond(); })) << " | "
        << GBs(MedianOf(r.target_rounds, [](const TargetRound& t) { return t.raw_footprint.BytesPerSecond(); }))
        << " | " << Fixed(100 * MedianOf(r.target_rounds, RatioToRaw), 0) << " % / "
        << Fixed(100 * MedianOf(r.target_rounds, RatioToFootprint), 0) << " % | |\n";
  }

  out << "\n## Seek to first keyframe\n\n"
      << "The real SceneClient plays the same scene at 1x (looping, the server's default lookahead) and seeks "
      << r.seek_options.seeks << " times to random keyframe times, each at least " << r.seek_options.min_jump
      << " keyframes from the previous one; a sample is the time from sending the PlaybackRequest to the arrival "
      << "(the last byte read, stamped by the client's reader thread) of the keyframe at the target time, the first "
      << "of the new bracketing pair. Frames come from the warm cache. The last keyframe is never a target: with loop "
      << "on, a clock at the record's end reads as its start.\n\n"
      << "The server-side column is the server's own log (`duration_ms`: from the request handed to its handler to "
      << "the reply handed back, i.e. waiting for a worker and the work; not reading, writing or the keyframe's "
      << "way out).\n\n"
      << "| load | seeks | p50 | p99 | max | server-side p50 / p99 | failed |\n|---|---:|---:|---:|---:|---:|---|\n";
  LatencyRow(out, "idle (no other client)" + std::string(Busy(r.idle_latency_cpu)), r.seek_idle, r.server_side.seek_idle);
  LatencyRow(out, std::to_string(r.load_clients) + " skimming clients streaming" + Busy(r.load_during_latency.cpu),
             r.seek_loaded, r.server_side.seek_loaded);

  out << "\n## Queries\n\n"
      << "The real Client, one request after another: probe (" << r.queries.probe_points << " random points, "
      << r.queries.probe_fields << " fields: temperature, optical_density, o2, co, co2, visibility), visibility (one "
      << "ray along the tunnel from a random point at 1.8 m, the exact integrator), dose (a "
      << Fixed(r.queries.route_m, 0) << " m route at " << Fixed(r.queries.speed_m_s, 1) << " m/s, cut by the server into "
      << r.queries.dose_steps << " sub-steps per docs/science.md); random times of the record; one uncounted call "
      << "of each first. Idle, then while " << r.load_clients << " skimming clients stream: they received "
      << GBs(r.load_during_latency.BytesPerSecond()) << " over the " << Fixed(r.load_during_latency.seconds, 1)
      << " s of the loaded seeks and queries (CPU server / bench / others " << Cpu(r.load_during_latency.cpu, true)
      << " cores" << Busy(r.load_during_latency.cpu) << ").\n\n"
      << "| query | load | requests | p50 | p99 | max | server-side p50 / p99 | failed |\n"
      << "|---|---|---:|---:|---:|---:|---:|---|\n";
  const std::string idle = "idle" + Busy(r.idle_latency_cpu);
  const std::string loaded = std::to_string(r.load_clients) + " streaming" + Busy(r.load_during_latency.cpu);
  const ServerSide& side = r.server_side;
  LatencyRow(out, "probe | " + idle, r.queries_idle.probe, side.probe_idle);
  LatencyRow(out, "probe | " + loaded, r.queries.probe, side.probe_loaded);
  LatencyRow(out, "visibility | " + idle, r.queries_idle.visibility, side.visibility_idle);
  LatencyRow(out, "visibility | " + loaded, r.queries.visibility, side.visibility_loaded);
  LatencyRow(out, "dose | " + idle, r.queries_idle.dose, side.dose_idle);
  LatencyRow(out, "dose | " + loaded, r.queries.dose, side.dose_loaded);

  out << "\n## Server memory\n\n| when | VmRSS |\n|---|---:|\n"
      << "| started, 0 clients | " << MiB(r.rss_fresh_kib) << " |\n"
      << "| frame cache warm, 0 clients | " << MiB(r.rss_warm_kib) << " |\n"
      << "| 64 skimming clients streaming (end of phase) | " << MiB(r.rss_64_kib) << " |\n"
      << "| 64 skimming clients streaming (highest sample, every 0.25 s) | " << MiB(r.rss_64_max_kib) << " |\n"
      << "| VmHWM (peak) at the end | " << MiB(r.hwm_kib) << " |\n\n"
      << "The server's stderr (one log line per request) took " << r.server_log_lines << " lines, "
      << r.server_log_bytes << " bytes; `keyframes_sent` " << r.at_end.keyframes_sent
      << "; exit code after SIGTERM " << r.server_exit_code << ".\n";

  out << "\n## Targets\n\n"
      << "Other processes taking more than " << Fixed(kBusyCores, 1) << " cores can only slow the server's phases "
      << "down, so a target met despite them is met; one missed while they ran, or a raw loopback baseline taken "
      << "while they ran, is **NOT COMPARABLE**.\n\n"
      << "| target | measured | verdict |\n|---|---|---|\n";
  auto verdict = [&](bool pass, bool disturbed) {
    return pass || !disturbed ? Verdict(pass) : std::string("**NOT COMPARABLE**");
  };
  if (!r.target_rounds.empty()) {
    // A round whose baseline was slowed flatters its ratio, and one whose server phase was slowed
    // understates it: the verdict counts only undisturbed rounds, and says so when there are none.
    auto line = [&](const std::string& baseline, double (*ratio)(const TargetRound&), bool footprint) {
      std::vector<TargetRound> clean;
      for (const TargetRound& t : r.target_rounds) {
        const Throughput& raw = footprint ? t.raw_footprint : t.raw;
        if (raw.cpu.other_cores <= kBusyCores && t.server.cpu.other_cores <= kBusyCores) clean.push_back(t);
      }
      out << "| throughput with 32 clients >= 70 % of raw loopback (" << baseline << "), median of "
          << clean.size() << " undisturbed rounds of " << r.target_rounds.size() << " | ";
      if (clean.empty()) {
        out << "– | **NOT COMPARABLE** |\n";
        return;
      }
      const double median = MedianOf(clean, ratio);
      out << Fixed(100 * median, 0) << " % | " << Verdict(median >= 0.70) << " |\n";
    };
    line("one cache-hot message", RatioToRaw, false);
    line("messages spanning the frame cache's footprint", RatioToFootprint, true);
  }
  const bool idle_disturbed = r.idle_latency_cpu.other_cores > kBusyCores;
  const bool load_disturbed = r.load_during_latency.cpu.other_cores > kBusyCores;
  auto seek_line = [&](const std::string& when, const LatencyStats& s, bool disturbed) {
    out << "| seek p99 < 20 ms, " << when << " | " << Ms(s.p99_ms) << " (" << s.failures << " failed) | "
        << verdict(s.samples > 0 && s.failures == 0 && s.p99_ms < 20, disturbed) << " |\n";
  };
  seek_line("idle", r.seek_idle, idle_disturbed);
  seek_line("under " + std::to_string(r.load_clients) + " streaming clients", r.seek_loaded, load_disturbed);
  auto query_line = [&](const std::string& what, const LatencyStats& s) {
    out << "| " << what << " p99 < 10 ms under " << r.load_clients << " streaming clients | " << Ms(s.p99_ms) << " ("
        << s.failures << " failed) | " << verdict(s.samples > 0 && s.failures == 0 && s.p99_ms < 10, load_disturbed)
        << " |\n";
  };
  query_line("probe", r.queries.probe);
  query_line("visibility", r.queries.visibility);
  query_line("dose", r.queries.dose);
  return out.str();
}

}  // namespace ts::bench
