#include "soak_flags.h"

#include <charconv>
#include <cmath>

namespace ts::soak {
namespace {

Result<double> Number(std::string_view flag, std::string_view text, double lo, double hi) {
  double v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v) || v < lo || v > hi) {
    return Status::InvalidArgument(std::string(flag) + ": '" + std::string(text) + "' is not a number from " +
                                   std::to_string(lo) + " to " + std::to_string(hi));
  }
  return v;
}

Status Grid(std::string_view text, SoakFlags& f) {
  int* dims[] = {&f.nx, &f.ny, &f.nz};
  const char* p = text.data();
  const char* end = text.data() + text.size();
  for (int i = 0; i < 3; ++i) {
    const auto r = std::from_chars(p, end, *dims[i]);
    if (r.ec != std::errc() || *dims[i] < 1 || *dims[i] > 1000) break;
    p = r.ptr;
    if (i == 2 && p == end) return Status::Ok();
    if (i < 2 && p != end && *p == 'x') ++p;
  }
  return Status::InvalidArgument("--grid: '" + std::string(text) + "' is not NXxNYxNZ (each 1 to 1000)");
}

}  // namespace

std::string Usage() {
  return "usage: ts_soak [--clients N] [--minutes M | --seconds S] [--sample-s S] [--server HOST:PORT [--experiment "
         "NAME]]\n"
         "                [--grid NXxNYxNZ] [--speed X] [--query-ms MS] [--out FILE.md]\n"
         "  --clients N        clients, each streaming a scene and asking queries (default 8)\n"
         "  --minutes M        how long (default 2); --seconds S for short runs\n"
         "  --sample-s S       a row of the table every S seconds (default 5)\n"
         "  --server HOST:PORT a running server, its memory not reported (default: start tunnelsight-server\n"
         "                     on a fresh database of the sample resampled every second, and report its memory)\n"
         "  --experiment NAME  with --server: the experiment to use (default: the dense sample)\n"
         "  --grid NXxNYxNZ    each client's scene, temperature and CO in float32 (default 100x16x16)\n"
         "  --speed X          its playback speed, looping (default 16)\n"
         "  --query-ms MS      each client's pause between queries: probe, visibility, dose in turn (default 100)\n"
         "  --out FILE.md      also write the report to FILE.md\n"
         "  --server-binary F, --bundle DIR   what to start and import (defaults: the build's and the sample)\n"
         "Exit status: 0 no error, 1 errors seen (all listed), 2 usage.\n";
}

Result<SoakFlags> ParseSoakFlags(std::span<const std::string_view> args) {
  SoakFlags f;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view flag = args[i];
    if (flag == "-h" || flag == "--help") {
      f.help = true;
      return f;
    }
    if (i + 1 >= args.size()) return Status::InvalidArgument(std::string(flag) + " needs a value (or is unknown)");
    const std::string_view value = args[++i];
    if (flag == "--clients") {
      auto n = Number(flag, value, 1, 4096);
      if (!n.ok()) return n.status();
      f.clients = static_cast<int>(*n);
    } else if (flag == "--minutes" || flag == "--seconds") {
      auto n = Number(flag, value, flag == "--minutes" ? 0.05 : 1, flag == "--minutes" ? 1440 : 86400);
      if (!n.ok()) return n.status();
      f.duration = std::chrono::seconds(static_cast<long>(std::lround(*n * (flag == "--minutes" ? 60 : 1))));
    } else if (flag == "--sample-s") {
      auto n = Number(flag, value, 1, 3600);
      if (!n.ok()) return n.status();
      f.sample_every = std::chrono::seconds(static_cast<long>(*n));
    } else if (flag == "--server") {
      f.server = std::string(value);
    } else if (flag == "--experiment") {
      f.experiment = std::string(value);
    } else if (flag == "--grid") {
      TS_RETURN_IF_ERROR(Grid(value, f));
    } else if (flag == "--speed") {
      auto n = Number(flag, value, 0.1, 16);
      if (!n.ok()) return n.status();
      f.speed = *n;
    } else if (flag == "--query-ms") {
      auto n = Number(flag, value, 0, 60000);
      if (!n.ok()) return n.status();
      f.query_every = std::chrono::milliseconds(static_cast<long>(*n));
    } else if (flag == "--out") {
      f.out = std::string(value);
    } else if (flag == "--server-binary") {
      f.server_binary = std::string(value);
    } else if (flag == "--bundle") {
      f.bundle = std::string(value);
    } else {
      return Status::InvalidArgument("unknown flag '" + std::string(flag) + "'");
    }
  }
  if (f.server.empty() && !f.experiment.empty()) {
    return Status::InvalidArgument("--experiment goes with --server");
  }
  return f;
}

}  // namespace ts::soak
