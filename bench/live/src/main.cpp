// ts_bench_live: issue 19's live-ingestion target (docs/bench/live.md, bench/live/run). The real
// tunnelsight-server as a child process; one feeder appending a row of `--channels` readings
// `--rate` times a second for `--minutes` to a live experiment (each batch acknowledged only once
// durable); `--viewers` streaming clients riding its live edge with the viewer's own scene (the
// whole tunnel, temperature and optical density, the distance to the nearest sensor). For every
// keyframe a viewer receives at the time of a row: the delay from the row's acknowledgement to the
// keyframe's arrival. Every `--sample-s`: the server's resident memory against the rows stored.
// Prints a markdown report on stdout (and into --out).
#include <fmt/format.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "live_tunnel.h"
#include "machine.h"
#include "server_process.h"
#include "ts/client/client.h"
#include "ts/client/scene_client.h"
#include "ts/cmdline/report.h"
#include "ts/cmdline/values.h"

namespace ts::bench {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
constexpr const char* kToken = "live-bench-write-token-0123456789";

struct Args {
  fs::path out, server = TS_BENCH_SERVER_BINARY;
  int channels = 2000, viewers = 32;
  double rate = 10, minutes = 10, sample_s = 30;
  bool keep = false;
};

void Declare(CLI::App& app, Args& a) {
  using cmdline::AddOption;
  app.name("ts_bench_live");
  app.description("The live-ingestion benchmark (docs/bench/live.md, bench/live/run).");
  AddOption(app, "--out", "FILE", a.out, cmdline::Verbatim(), "also write the report here");
  AddOption(app, "--server", "BINARY", a.server, cmdline::Verbatim(), "the tunnelsight-server to run");
  AddOption(app, "--channels", "N", a.channels, cmdline::Whole<int>("a multiple of 10 from 10 to 20000", 10, 20000),
            "readings per row (default 2000)");
  AddOption(app, "--viewers", "N", a.viewers, cmdline::Whole<int>("a whole number from 0 to 256", 0, 256),
            "streaming clients on the live edge (default 32)");
  AddOption(app, "--rate", "R", a.rate, cmdline::Number("rows per second from 0.1 to 100", 0.1, 100),
            "rows a second (default 10)");
  AddOption(app, "--minutes", "M", a.minutes, cmdline::Number("minutes from 0.1 to 120", 0.1, 120),
            "how long the feeder runs (default 10)");
  AddOption(app, "--sample-s", "S", a.sample_s, cmdline::Number("seconds from 1 to 600", 1, 600),
            "seconds between memory samples (default 30)");
  app.add_flag("--keep", a.keep, "keep the temporary folder (database, server log)");
}

void Progress(const std::string& line) { std::cerr << "ts_bench_live: " << line << std::endl; }

// When each row was acknowledged, by row number (row k is at time k / rate).
class Acks {
 public:
  explicit Acks(std::size_t rows) : at_(rows) {}
  void Set(std::size_t row, Clock::time_point t) {
    std::lock_guard lock(mu_);
    if (row < at_.size()) at_[row] = t;
  }
  std::optional<Clock::time_point> Get(std::size_t row) const {
    std::lock_guard lock(mu_);
    if (row >= at_.size() || at_[row] == Clock::time_point{}) return std::nullopt;
    return at_[row];
  }

 private:
  mutable std::mutex mu_;
  std::vector<Clock::time_point> at_;
};

// One streaming client on the live edge: the delay of every keyframe at a row's time.
struct Viewer {
  std::unique_ptr<client::SceneClient> client;
  std::mutex mu;
  std::vector<double> delays_ms;
  std::atomic<int> keyframes{0}, extensions{0}, early{0};
};

double Percentile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const double at = p * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(at));
  const auto hi = std::min(v.size() - 1, lo + 1);
  return v[lo] + (v[hi] - v[lo]) * (at - static_cast<double>(lo));
}

struct MemorySample {
  double minute = 0;
  std::int64_t rows = 0;
  std::uint64_t rss_kib = 0;
};

int Main(int argc, char** argv) {
  Args a;
  if (auto code = cmdline::ParseOrExit(
          "ts_bench_live", [&a](CLI::App& app) { Declare(app, a); }, argc, argv))
    return *code;
  if (a.channels % 10 != 0) {
    std::cerr << "ts_bench_live: --channels must be a multiple of 10\n";
    return 2;
  }
  const fs::path tmp = fs::temp_directory_path() / ("ts-bench-live-" + std::to_string(getpid()));
  fs::create_directories(tmp);
  {
    std::ofstream tokens(tmp / "tokens");
    tokens << kToken << " write\n";
  }
  fs::permissions(tmp / "tokens", fs::perms::owner_read | fs::perms::owner_write, fs::perm_options::replace);
  auto server = ServerProcess::Start(a.server,
                                     {"--db", (tmp / "live.db").string(), "--listen", "127.0.0.1:0", "--create-db",
                                      "--tokens", (tmp / "tokens").string()},
                                     {}, tmp / "server.log", std::chrono::seconds(20));
  if (!server.ok()) {
    std::cerr << "ts_bench_live: " << server.status().ToString() << "\n";
    return 1;
  }
  const std::uint16_t port = (*server)->port();
  client::ConnectOptions writer_options;
  writer_options.token = kToken;
  writer_options.client_name = "ts_bench_live feeder";
  auto feeder = client::Client::Connect("127.0.0.1", port, writer_options);
  if (!feeder.ok()) {
    std::cerr << "ts_bench_live: " << feeder.status().ToString() << "\n";
    return 1;
  }
  const LiveTunnel tunnel = MakeLiveTunnel("live-bench", a.channels);
  client::CreateLiveRequest create;
  create.experiment_toml = tunnel.experiment_toml;
  create.sensors_csv = tunnel.sensors_csv;
  auto created = (*feeder)->CreateLive(create);
  if (!created.ok()) {
    std::cerr << "ts_bench_live: " << created.status().ToString() << "\n";
    return 1;
  }
  // The first rows, so that the viewers' scenes have an edge to ride.
  const double dt = 1.0 / a.rate;
  const auto rows_total = static_cast<std::size_t>(std::llround(a.minutes * 60 * a.rate));
  Acks acks(rows_total + 2);
  auto append = [&](std::size_t row) -> Status {
    client::AppendRowsRequest rows;
    rows.experiment = tunnel.name;
    rows.columns = tunnel.columns;
    rows.times_s = {static_cast<double>(row) * dt};
    rows.values = ReadingsAt(tunnel, rows.times_s[0]);
    rows.source = "bench";
    auto done = (*feeder)->AppendRows(rows);
    if (!done.ok()) return done.status();
    acks.Set(row, Clock::now());
    return Status::Ok();
  };
  for (std::size_t r = 0; r < 2; ++r) {
    if (Status s = append(r); !s.ok()) {
      std::cerr << "ts_bench_live: " << s.ToString() << "\n";
      return 1;
    }
  }
  auto metadata = (*feeder)->GetMetadata(tunnel.name);
  if (!metadata.ok()) {
    std::cerr << "ts_bench_live: " << metadata.status().ToString() << "\n";
    return 1;
  }
  // The viewer's own scene (viewer/convert.cpp): the whole tunnel, nx = L/8 + 1 in [16, 128], 9 x 9.
  client::SceneSpec spec;
  spec.experiment = tunnel.name;
  spec.fields = {"temperature", "optical_density"};
  spec.nx = std::clamp(static_cast<int>(std::lround(1000.0 / 8.0)) + 1, 16, 128);
  spec.ny = 9;
  spec.nz = 9;
  spec.nearest_sensor = true;
  std::vector<std::unique_ptr<Viewer>> viewers;
  for (int v = 0; v < a.viewers; ++v) {
    auto viewer = std::make_unique<Viewer>();
    Viewer* raw = viewer.get();
    client::SceneClientOptions options;
    options.client_name = "ts_bench_live viewer";
    options.on_keyframe = [raw, &acks, dt](client::Keyframe k) {
      ++raw->keyframes;
      const double row = k.time_s / dt;
      const auto nearest = static_cast<std::size_t>(std::llround(row));
      if (std::fabs(row - static_cast<double>(nearest)) > 1e-6) return;
      auto acked = acks.Get(nearest);
      std::lock_guard lock(raw->mu);
      if (!acked) {
        // The server stores, then publishes, then answers: the keyframe beat the reply to the feeder.
        ++raw->early;
        raw->delays_ms.push_back(0);
        return;
      }
      raw->delays_ms.push_back(std::max(0.0, std::chrono::duration<double, std::milli>(k.received - *acked).count()));
    };
    options.on_scene_extended = [raw](client::SceneExtension) { ++raw->extensions; };
    auto c = client::SceneClient::Connect("127.0.0.1", port, options);
    if (!c.ok()) {
      std::cerr << "ts_bench_live: viewer " << v << ": " << c.status().ToString() << "\n";
      return 1;
    }
    raw->client = std::move(c).value();
    auto info = raw->client->OpenScene(spec, 0);
    if (!info.ok()) {
      std::cerr << "ts_bench_live: viewer " << v << ": " << info.status().ToString() << "\n";
      return 1;
    }
    auto live = raw->client->Playback(info->scene_id, client::PlaybackCommand::GoLive());
    if (!live.ok()) {
      std::cerr << "ts_bench_live: viewer " << v << ": " << live.status().ToString() << "\n";
      return 1;
    }
    viewers.push_back(std::move(viewer));
  }
  Progress(fmt::format("{} channels at {} rows/s for {} min, {} viewers on port {}", a.channels, a.rate, a.minutes,
                       a.viewers, port));

  std::vector<MemorySample> memory;
  std::vector<double> append_ms;
  const auto started = Clock::now();
  auto next_sample = started;
  std::size_t failures = 0;
  std::string first_failure;
  for (std::size_t row = 2; row < rows_total + 2; ++row) {
    const auto due = started + std::chrono::duration_cast<Clock::duration>(
                                   std::chrono::duration<double>(static_cast<double>(row - 2) * dt));
    std::this_thread::sleep_until(due);
    const auto sent = Clock::now();
    if (Status s = append(row); !s.ok()) {
      if (failures++ == 0) first_failure = s.ToString();
    }
    append_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - sent).count());
    if (Clock::now() >= next_sample) {
      auto m = (*server)->Memory();
      memory.push_back({std::chrono::duration<double>(Clock::now() - started).count() / 60,
                        static_cast<std::int64_t>(row + 1), m.ok() ? m->rss_kib : 0});
      next_sample += std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(a.sample_s));
      Progress(fmt::format("{:.1f} min: {} rows, server RSS {:.1f} MiB", memory.back().minute, row + 1,
                           memory.back().rss_kib / 1024.0));
    }
  }
  std::this_thread::sleep_for(std::chrono::seconds(2));  // the last keyframes
  const double wall_s = std::chrono::duration<double>(Clock::now() - started).count();
  auto end_memory = (*server)->Memory();

  std::vector<double> all;
  int keyframes = 0, extensions = 0, early = 0;
  std::vector<double> viewer_p99;
  for (auto& v : viewers) {
    std::lock_guard lock(v->mu);
    all.insert(all.end(), v->delays_ms.begin(), v->delays_ms.end());
    viewer_p99.push_back(Percentile(v->delays_ms, 0.99));
    keyframes += v->keyframes;
    extensions += v->extensions;
    early += v->early;
  }
  for (auto& v : viewers) v->client.reset();
  (*feeder).reset();
  (void)(*server)->Stop(std::chrono::seconds(10));

  std::ostringstream r;
  const MachineInfo machine = DescribeMachine();
  r << "# Live ingestion: from an acknowledged append to the viewers' keyframe\n\n";
  r << fmt::format(
      "Measured {} on {} ({} cores, {}), {}. `ts_bench_live --channels {} --rate {} --minutes {} "
      "--viewers {}` (bench/live/run): the real tunnelsight-server on loopback, one feeder appending one "
      "row of {} readings every {:.0f} ms, each acknowledged only once durable (SQLite WAL, synchronous "
      "FULL), and {} streaming clients riding the live edge with the viewer's scene ({} x 9 x 9 points, "
      "temperature and optical density float32, the distance to the nearest sensor).\n\n",
      UtcNow(), machine.cpu, machine.cores, machine.memory, machine.os, a.channels, a.rate, a.minutes, a.viewers,
      a.channels, 1000 * dt, a.viewers, spec.nx);
  r << "| what | value |\n|---|---|\n";
  r << fmt::format("| rows appended | {} in {:.0f} s ({} failed{}) |\n", rows_total, wall_s, failures,
                   failures ? ": " + first_failure : "");
  r << fmt::format("| append round trip (durable), p50 / p99 / max | {:.1f} / {:.1f} / {:.1f} ms |\n",
                   Percentile(append_ms, 0.5), Percentile(append_ms, 0.99),
                   append_ms.empty() ? NAN : *std::max_element(append_ms.begin(), append_ms.end()));
  r << fmt::format("| keyframes received at a row's time (all viewers) | {} of {} rows x {} viewers ({:.1f} %) |\n",
                   all.size(), rows_total + 2, a.viewers,
                   100.0 * static_cast<double>(all.size()) / std::max<double>(1, double(rows_total + 2) * a.viewers));
  r << fmt::format(
      "| acknowledged append -> keyframe, p50 / p90 / p99 / max | {:.0f} / {:.0f} / {:.0f} / {:.0f} ms |\n",
      Percentile(all, 0.5), Percentile(all, 0.9), Percentile(all, 0.99),
      all.empty() ? NAN : *std::max_element(all.begin(), all.end()));
  r << fmt::format("| worst viewer's p99 | {:.0f} ms |\n",
                   viewer_p99.empty() ? NAN : *std::max_element(viewer_p99.begin(), viewer_p99.end()));
  r << fmt::format("| keyframes / extensions pushed (all viewers) | {} / {} |\n", keyframes, extensions);
  r << fmt::format(
      "| keyframes that reached a viewer before the feeder had its row's acknowledgement (counted as 0 ms) | {} |\n",
      early);
  r << fmt::format("| target: p99 under 500 ms | {} |\n\n", Percentile(all, 0.99) < 500 ? "met" : "NOT met");
  r << "Server memory over the run (resident set), against the data it holds: each row is " << a.channels
    << " float32 values and, per sensor, a float64 time, held once in the copy the scenes read, so the data alone "
       "grows by "
    << fmt::format("{:.1f}", a.channels * 12 / 1024.0)
    << " KiB a row (twice that for a moment while the next copy is made).\n\n";
  r << "| minute | rows | server RSS (MiB) | of which data held (MiB) | RSS less the data (MiB) | RSS less twice the "
       "data (MiB) |\n|---|---|---|---|---|---|\n";
  for (const MemorySample& m : memory) {
    const double data = static_cast<double>(m.rows) * a.channels * 12 / (1024.0 * 1024.0);
    r << fmt::format("| {:.1f} | {} | {:.1f} | {:.1f} | {:.1f} | {:.1f} |\n", m.minute, m.rows, m.rss_kib / 1024.0,
                     data, m.rss_kib / 1024.0 - data, m.rss_kib / 1024.0 - 2 * data);
  }
  if (end_memory.ok()) r << fmt::format("\nPeak resident set (VmHWM): {:.1f} MiB.\n", end_memory->hwm_kib / 1024.0);
  std::cout << r.str();
  if (!a.out.empty()) std::ofstream(a.out) << r.str();
  if (!a.keep) fs::remove_all(tmp);
  return failures == 0 ? 0 : 1;
}

}  // namespace
}  // namespace ts::bench

int main(int argc, char** argv) { return ts::bench::Main(argc, argv); }
