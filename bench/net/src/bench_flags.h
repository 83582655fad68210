// The flags both server benchmarks (ts_bench_server, ts_bench_fairness) take, declared once for
// ts::cmdline. Thread-safe (no state).
#pragma once

#include <filesystem>
#include <string>

namespace CLI {
class App;
}  // namespace CLI

namespace ts::bench {

// --out FILE, --commit TEXT, --server BINARY, --bundle DIR, --keep, --measure-s S.
struct CommonFlags {
  std::filesystem::path out, server = TS_BENCH_SERVER_BINARY, bundle = TS_BENCH_MEMORIAL_BUNDLE;
  std::string commit = "unknown";
  bool keep = false;  // the temporary folder (database, server log) is left behind
};

// Declares the common flags on `app`; --measure-s (above 0, at most 600 s) goes into `measure_s`.
void DeclareCommonFlags(CLI::App& app, CommonFlags& flags, double& measure_s);

}  // namespace ts::bench
