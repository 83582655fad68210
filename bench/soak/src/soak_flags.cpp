#include "soak_flags.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cmath>

#include "ts/cmdline/values.h"

namespace ts::soak {
namespace {

std::string From(double lo, double hi) { return fmt::format("a number from {:g} to {:g}", lo, hi); }

// A number from `lo` to `hi`, kept as `convert` makes it (the flags keep whole units).
template <typename T, typename Convert>
void AddNumber(CLI::App& app, const std::string& flag, const std::string& metavar, T& into, double lo, double hi,
               Convert convert, const std::string& description) {
  cmdline::AddOption(
      app, flag, metavar,
      [&into, lo, hi, convert](std::string_view text) {
        auto n = cmdline::Number(From(lo, hi), lo, hi)(text);
        if (!n.ok()) return n.status();
        into = convert(*n);
        return Status::Ok();
      },
      description);
}

void Declare(CLI::App& app, SoakFlags& f) {
  using cmdline::AddOption;
  using std::chrono::seconds;
  app.name("ts_soak");
  app.description("N clients streaming and querying a tunnelsight-server for a given time (bench/soak/README.md).");
  AddNumber(app, "--clients", "N", f.clients, 1, 4096, [](double n) { return static_cast<int>(n); },
            "clients, each streaming a scene and asking queries (default 8)");
  AddNumber(app, "--minutes", "M", f.duration, 0.05, 1440, [](double n) { return seconds(std::lround(n * 60)); },
            "how long (default 2)");
  AddNumber(app, "--seconds", "S", f.duration, 1, 86400, [](double n) { return seconds(std::lround(n)); },
            "how long, for short runs");
  AddNumber(app, "--sample-s", "S", f.sample_every, 1, 3600, [](double n) { return seconds(static_cast<long>(n)); },
            "a row of the table every S seconds (default 5)");
  AddOption(app, "--server", "HOST:PORT", f.server, cmdline::Verbatim(),
            "a running server, its memory not reported (default: start tunnelsight-server\n"
            "on a fresh database of the sample resampled every second, and report its memory)");
  AddOption(app, "--experiment", "NAME", f.experiment, cmdline::Verbatim(),
            "with --server: the experiment to use (default: the dense sample)");
  AddOption(
      app, "--grid", "NXxNYxNZ",
      [&f](std::string_view text) {
        auto n = cmdline::Dimensions("NXxNYxNZ (each 1 to 1000)", 3, 1, 1000)(text);
        if (!n.ok()) return n.status();
        f.nx = (*n)[0];
        f.ny = (*n)[1];
        f.nz = (*n)[2];
        return Status::Ok();
      },
      "each client's scene, temperature and CO in float32 (default 100x16x16)");
  AddNumber(app, "--speed", "X", f.speed, 0.1, 16, [](double n) { return n; }, "its playback speed, looping (default 16)");
  AddNumber(app, "--query-ms", "MS", f.query_every, 0, 60000,
            [](double n) { return std::chrono::milliseconds(static_cast<long>(n)); },
            "each client's pause between queries: probe, visibility, dose in turn (default 100)");
  AddOption(app, "--out", "FILE.md", f.out, cmdline::Verbatim(), "also write the report to FILE.md");
  AddOption(app, "--server-binary", "F", f.server_binary, cmdline::Verbatim(),
            "the tunnelsight-server to start (default: the build's)");
  AddOption(app, "--bundle", "DIR", f.bundle, cmdline::Verbatim(), "the sample to import (default: Memorial 615B)");
  app.footer("Exit status: 0 no error, 1 errors seen (all listed), 2 usage.");
}

}  // namespace

std::string Usage() {
  SoakFlags unused;
  return cmdline::Help([&unused](CLI::App& app) { Declare(app, unused); });
}

Result<SoakFlags> ParseSoakFlags(std::span<const std::string_view> args, cmdline::Refusal* refusal) {
  SoakFlags f;
  auto parsed = cmdline::Parse([&f](CLI::App& app) { Declare(app, f); }, args, refusal);
  if (!parsed.ok()) return parsed.status();
  if (*parsed == cmdline::Parsed::kHelp) {
    f.help = true;
    return f;
  }
  if (f.server.empty() && !f.experiment.empty()) {
    if (refusal) *refusal = cmdline::Refusal::kUsage;
    return Status::InvalidArgument("--experiment goes with --server");
  }
  return f;
}

}  // namespace ts::soak
