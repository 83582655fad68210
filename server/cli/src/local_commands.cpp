#include "local_commands.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>

#include "text_format.h"
#include "write_output.h"
#include "ts/import/bundle.h"
#include "ts/import/fds.h"

namespace ts::cli {
namespace {

// "L,W,H" in metres, each positive.
Result<core::Tunnel> ParseTunnel(const std::string& text) {
  double v[3];
  const char* p = text.data();
  const char* end = text.data() + text.size();
  for (int i = 0; i < 3; ++i) {
    auto r = std::from_chars(p, end, v[i]);
    if (r.ec != std::errc() || !(v[i] > 0) || !std::isfinite(v[i]))
      return Status::InvalidArgument("--tunnel: expected L,W,H in metres (positive numbers), got '" + text + "'");
    p = r.ptr;
    if (i < 2) {
      if (p == end || *p != ',')
        return Status::InvalidArgument("--tunnel: expected L,W,H in metres, got '" + text + "'");
      ++p;
    }
  }
  if (p != end) return Status::InvalidArgument("--tunnel: expected L,W,H in metres, got '" + text + "'");
  return core::Tunnel{v[0], v[1], v[2], "rectangular"};
}

void PrintImportedLocally(const core::Experiment& e, const std::string& db, std::ostream& out) {
  double t0 = INFINITY, t1 = -INFINITY;
  std::size_t samples = 0;
  for (const auto& s : e.sensors) {
    if (s.series.times_s.empty()) continue;
    t0 = std::min(t0, s.series.times_s.front());
    t1 = std::max(t1, s.series.times_s.back());
    samples += s.series.values.size();
  }
  out << "imported " << e.info.name << ": " << e.sensors.size() << " sensors, " << samples
      << " samples, t = " << Fixed(std::isfinite(t0) ? t0 : 0, 1) << " .. " << Fixed(std::isfinite(t1) ? t1 : 0, 1)
      << " s, into " << db << "\n";
}

Status Import(const Arguments& args, store::ExperimentStore& store, std::ostream& out) {
  const bool fds = args.flags.count("fds") > 0;
  if (fds != (args.positional.size() == 2))
    return Status::InvalidArgument(fds ? "import --fds needs CASE.fds and CASE_devc.csv"
                                       : "import takes one BUNDLE_DIR (or --fds CASE.fds CASE_devc.csv)");
  if (!fds && (args.options.count("tunnel") || args.options.count("name")))
    return Status::InvalidArgument("--tunnel and --name apply to import --fds only");
  core::Experiment experiment;
  std::vector<std::string> notes;
  if (fds) {
    import::FdsOptions options;
    if (auto it = args.options.find("tunnel"); it != args.options.end()) {
      auto tunnel = ParseTunnel(it->second);
      if (!tunnel.ok()) return tunnel.status();
      options.tunnel = *tunnel;
    }
    if (auto it = args.options.find("name"); it != args.options.end()) options.name = it->second;
    auto read = import::ReadFds(args.positional[0], args.positional[1], options);
    if (!read.ok()) return read.status();
    notes = std::move(read->notes);
    experiment = std::move(read->experiment);
  } else {
    auto read = import::ReadBundle(args.positional[0]);
    if (!read.ok()) return read.status();
    experiment = std::move(*read);
  }
  TS_RETURN_IF_ERROR(store.Import(experiment));
  if (args.flags.count("json")) {
    auto list = store.List();
    if (!list.ok()) return list.status();
    for (const auto& summary : *list) {
      if (summary.name == experiment.info.name) PrintImported(summary, notes, "into " + *args.db, true, out);
    }
    return Status::Ok();
  }
  for (const auto& note : notes) out << "note: " << note << "\n";
  PrintImportedLocally(experiment, *args.db, out);
  return Status::Ok();
}

Status Delete(const Arguments& args, store::ExperimentStore& store, std::ostream& out) {
  TS_RETURN_IF_ERROR(store.Delete(args.positional[0]));
  PrintDeleted(args.positional[0], args.flags.count("json") > 0, out);
  return Status::Ok();
}

Status Export(const Arguments& args, store::ExperimentStore& store, std::ostream& out) {
  auto e = store.Load(args.positional[0]);
  if (!e.ok()) return e.status();
  TS_RETURN_IF_ERROR(import::WriteBundle(*e, args.positional[1]));
  out << "exported " << e->info.name << " to " << args.positional[1] << "\n";
  return Status::Ok();
}

}  // namespace

bool IsStoreCommand(std::string_view c) { return c == "import" || c == "delete" || c == "export"; }

Status RunStoreCommand(const Arguments& args, store::ExperimentStore& store, std::ostream& out) {
  if (args.command == "import") return Import(args, store, out);
  if (args.command == "delete") return Delete(args, store, out);
  if (args.command == "export") return Export(args, store, out);
  return Status::InvalidArgument("unknown command '" + args.command + "'");
}

}  // namespace ts::cli
