// Memory of an import (issue 15, finding 5): the real `tunnelsight import` CLI, as a child process,
// imports a bundle of about 200 MB generated here (deterministic: every cell is a function of its
// row and column), and its peak resident set must stay under 3 x the bundle's size + 64 MiB, the
// issue's target, and in fact under half the bundle: the import holds a batch of rows, not the
// bundle (docs/store.md, "Imports in bounded memory"). Then what was stored is read back through
// the store (which checks every series' CRC-32) and compared, sample by sample where it was picked,
// with what the generator wrote. Prints its figures with the prefix "[import-memory]".
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <thread>

#include "ts/store/experiment_store.h"
#include "ts/testing/child_process.h"
#include "ts/testing/temp_dir.h"

namespace ts::testing {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

constexpr std::uint64_t kMiB = 1u << 20;
constexpr std::uint64_t kTargetBytes = 200'000'000;  // the bundle: about 200 MB
constexpr std::size_t kSensors = 300;
constexpr double kStepS = 0.25;
constexpr double kTunnelLengthM = 1000;

// The text of readings.csv's cell for sensor `s` at row `r`: a number with one decimal (some
// negative), every 97th cell empty and every 89th "NaN" (missing samples both).
std::string Cell(std::size_t s, std::size_t r) {
  if ((r + s) % 97 == 0) return "";
  if ((r + 3 * s) % 89 == 0) return "NaN";
  const long tenths = static_cast<long>((r * 37 + s * 101) % 20000) - 500;
  const long whole = std::labs(tenths) / 10;
  return (tenths < 0 ? "-" : "") + std::to_string(whole) + "." + std::to_string(std::labs(tenths) % 10);
}
std::string SensorId(std::size_t s) { return (s % 4 == 3 ? "CO_" : "TC_") + std::to_string(1000 + s); }
std::string Time(std::size_t r) {
  char buf[32];
  auto end = std::to_chars(buf, buf + sizeof buf, static_cast<double>(r) * kStepS).ptr;
  return std::string(buf, end);
}
std::string Hrr(std::size_t r) { return std::to_string((r * 7919) % 100000) + ".5"; }

// What the importer makes of a cell's text: NaN for a missing sample, else the float it spells.
float Parsed(const std::string& text) {
  if (text.empty() || text == "NaN") return std::nanf("");
  float v = 0;
  std::from_chars(text.data(), text.data() + text.size(), v);
  return v;
}

// Writes `text` to `out` through a buffer of about a MiB; Flush() writes the rest.
class Writer {
 public:
  explicit Writer(const fs::path& file) : out_(file, std::ios::binary) {}
  void Add(std::string_view text) {
    buffer_ += text;
    if (buffer_.size() >= kMiB) Flush();
  }
  void Flush() {
    out_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
    written_ += buffer_.size();
    buffer_.clear();
  }
  std::uint64_t written() const { return written_ + buffer_.size(); }
  bool ok() const { return static_cast<bool>(out_); }

 private:
  std::ofstream out_;
  std::string buffer_;
  std::uint64_t written_ = 0;
};

struct Bundle {
  std::uint64_t bytes = 0;
  std::size_t rows = 0;
};

// The bundle "memory-200mb" in `dir`: kSensors sensors, rows at kStepS until the files reach
// kTargetBytes, and a signal on the readings' times.
Bundle MakeBundle(const fs::path& dir) {
  fs::create_directories(dir);
  Writer toml(dir / "experiment.toml");
  toml.Add(
      "format = \"tunnelsight-bundle/1\"\nname = \"memory-200mb\"\ntitle = \"Generated bundle of about 200 MB\"\n"
      "description = \"tests/reliability/import_memory_test.cpp\"\nsource = \"generated\"\nscale = \"full\"\n"
      "scale_factor = 1.0\n\n[tunnel]\nlength_m = 1000.0\nwidth_m = 10.0\nheight_m = 8.0\n"
      "cross_section = \"rectangular\"\n\n[fire]\nx_m = 500.0\ny_m = 0.0\nz_m = 0.0\nsize_m = [4.0, 4.0, 1.0]\n\n"
      "[ventilation]\nkind = \"longitudinal\"\nvelocity_m_s = 2.0\n");
  toml.Flush();
  Writer sensors(dir / "sensors.csv");
  sensors.Add("id,kind,quantity,unit,x_m,y_m,z_m\n");
  for (std::size_t s = 0; s < kSensors; ++s) {
    const bool co = s % 4 == 3;
    sensors.Add(SensorId(s) + (co ? ",gas_analyser,co,ppm," : ",thermocouple,temperature,C,") +
                std::to_string(kTunnelLengthM * static_cast<double>(s) / kSensors) + ",0.0," +
                std::to_string(0.5 + static_cast<double>(s % 7)) + "\n");
  }
  sensors.Flush();
  Writer readings(dir / "readings.csv");
  Writer signals(dir / "signals.csv");
  readings.Add("time_s");
  for (std::size_t s = 0; s < kSensors; ++s) readings.Add("," + SensorId(s));
  readings.Add("\n");
  signals.Add("time_s,hrr_kw\n");
  Bundle bundle;
  const std::uint64_t fixed = toml.written() + sensors.written();
  std::string row;
  for (std::size_t r = 0; fixed + readings.written() + signals.written() < kTargetBytes; ++r) {
    row = Time(r);
    for (std::size_t s = 0; s < kSensors; ++s) row += "," + Cell(s, r);
    row += "\n";
    readings.Add(row);
    signals.Add(Time(r) + "," + Hrr(r) + "\n");
    bundle.rows = r + 1;
  }
  readings.Flush();
  signals.Flush();
  EXPECT_TRUE(toml.ok() && sensors.ok() && readings.ok() && signals.ok());
  bundle.bytes = fixed + readings.written() + signals.written();
  return bundle;
}

// VmHWM of running process `pid` in KiB (0 when unreadable, as for a zombie).
std::uint64_t VmHwmKiB(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::stoull(line.substr(6));
  return 0;
}

// Waits for child `pid` to exit, without reaping it (ChildProcess::Wait does that), and returns
// its peak resident set in KiB: the kernel's waitid hands out the exited child's rusage (ru_maxrss,
// its high-water mark) even with WNOWAIT, which glibc's waitid wrapper cannot pass on.
// `seen_kib` gets the highest VmHWM polled while it ran. 0 on timeout.
std::uint64_t PeakRssKiB(pid_t pid, std::chrono::seconds timeout, std::uint64_t& seen_kib) {
  const auto deadline = Clock::now() + timeout;
  while (Clock::now() < deadline) {
    siginfo_t info{};
    struct rusage usage {};
    if (::syscall(SYS_waitid, P_PID, pid, &info, WEXITED | WNOHANG | WNOWAIT, &usage) == 0 && info.si_pid == pid)
      return static_cast<std::uint64_t>(usage.ru_maxrss);
    seen_kib = std::max(seen_kib, VmHwmKiB(pid));
    std::this_thread::sleep_for(20ms);
  }
  return 0;
}

TEST(ImportMemoryTest, ImportingA200MbBundleHoldsABatchNotTheBundle) {
  TempDir dir("import-memory");
  const fs::path bundle_dir = dir.path() / "memory-200mb";
  const fs::path db = dir.path() / "memory.db";
  const auto generating = Clock::now();
  const Bundle bundle = MakeBundle(bundle_dir);
  ASSERT_FALSE(::testing::Test::HasFailure());
  const double generate_s = std::chrono::duration<double>(Clock::now() - generating).count();

  const auto importing = Clock::now();
  auto child = ChildProcess::Start({TS_CLI_BIN, "--db", db.string(), "import", bundle_dir.string()});
  ASSERT_TRUE(child.ok()) << child.status().ToString();
  std::uint64_t seen_kib = 0;
  const std::uint64_t peak_kib = PeakRssKiB((*child)->pid(), 300s, seen_kib);
  const double import_s = std::chrono::duration<double>(Clock::now() - importing).count();
  auto code = (*child)->Wait(10s);
  ASSERT_TRUE(code.ok()) << code.status().ToString();
  ASSERT_EQ(*code, 0) << (*child)->output();
  ASSERT_GT(peak_kib, 0u) << "the import did not end within 300 s";

  const std::uint64_t peak = std::max(peak_kib, seen_kib) * 1024;
  const std::uint64_t limit = 3 * bundle.bytes + 64 * kMiB;
  std::printf(
      "[import-memory] bundle %llu bytes (%zu rows x %zu sensors, one signal; generated in %.1f s); import %.2f s; "
      "peak RSS %.1f MiB (ru_maxrss %.1f MiB, VmHWM last polled %.1f MiB) = %.3f x the bundle; limit 3 x bundle + 64 MiB = "
      "%.1f MiB\n",
      static_cast<unsigned long long>(bundle.bytes), bundle.rows, kSensors, generate_s, import_s,
      static_cast<double>(peak) / kMiB, static_cast<double>(peak_kib) / 1024, static_cast<double>(seen_kib) / 1024, static_cast<double>(peak) / static_cast<double>(bundle.bytes),
      static_cast<double>(limit) / kMiB);
  std::fflush(stdout);
  EXPECT_GT(bundle.bytes, 190'000'000u);
  EXPECT_LT(peak, limit);
  EXPECT_LT(peak, bundle.bytes / 2) << "an import holds a batch of rows, not a copy of the bundle";

  // Read back through the store: Load checks every series' CRC-32 on the way.
  auto store = store::ExperimentStore::Open(db);
  ASSERT_TRUE(store.ok()) << store.status().ToString();
  auto list = (*store)->List();
  ASSERT_TRUE(list.ok()) << list.status().ToString();
  ASSERT_EQ(list->size(), 1u);
  EXPECT_EQ(list->front().sensor_count, static_cast<int>(kSensors));
  EXPECT_EQ(list->front().start_time_s, 0.0);
  EXPECT_EQ(list->front().end_time_s, static_cast<double>(bundle.rows - 1) * kStepS);
  auto e = (*store)->Load("memory-200mb");
  ASSERT_TRUE(e.ok()) << e.status().ToString();
  ASSERT_EQ(e->sensors.size(), kSensors);
  ASSERT_EQ(e->signals.size(), 1u);
  const std::size_t rows = bundle.rows;
  for (std::size_t s : {std::size_t{0}, std::size_t{3}, std::size_t{151}, kSensors - 1}) {
    const core::Sensor& sensor = e->sensors[s];
    EXPECT_EQ(sensor.id, SensorId(s));
    ASSERT_EQ(sensor.series.values.size(), rows) << sensor.id;
    ASSERT_EQ(sensor.series.times_s.size(), rows) << sensor.id;
    for (std::size_t r : {std::size_t{0}, std::size_t{1}, rows / 3, rows / 2 + 7, rows - 2, rows - 1}) {
      const float expected = Parsed(Cell(s, r));
      const float stored = sensor.series.values[r];
      if (std::isnan(expected)) {
        EXPECT_TRUE(std::isnan(stored)) << sensor.id << " row " << r << ": " << stored;
      } else {
        EXPECT_EQ(stored, expected) << sensor.id << " row " << r << " ('" << Cell(s, r) << "')";
      }
      EXPECT_EQ(sensor.series.times_s[r], static_cast<double>(r) * kStepS) << sensor.id << " row " << r;
    }
  }
  // A missing sample stays missing: the first cell of sensor 0 is empty, the generator says.
  EXPECT_TRUE(std::isnan(e->sensors[0].series.values[0]));
  const core::Signal& hrr = e->signals.front();
  ASSERT_EQ(hrr.series.values.size(), rows);
  EXPECT_EQ(hrr.series.values[rows - 1], Parsed(Hrr(rows - 1)));
  EXPECT_EQ(hrr.series.times_s[rows / 2], static_cast<double>(rows / 2) * kStepS);
}

}  // namespace
}  // namespace ts::testing
