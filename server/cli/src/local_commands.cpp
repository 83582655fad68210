#include "local_commands.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "text_format.h"
#include "write_output.h"
#include "ts/import/bundle.h"
#include "ts/import/bundle_source.h"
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

// What the CLI says of an in-memory import (FDS): the figures the store reports of a streamed one.
store::ImportedExperiment Figures(const core::Experiment& e) {
  store::ImportedExperiment out;
  out.name = e.info.name;
  out.sensor_count = e.sensors.size();
  double t0 = INFINITY, t1 = -INFINITY;
  for (const auto& s : e.sensors) {
    if (s.series.times_s.empty()) continue;
    t0 = std::min(t0, s.series.times_s.front());
    t1 = std::max(t1, s.series.times_s.back());
    out.sample_count += s.series.values.size();
  }
  out.start_time_s = std::isfinite(t0) ? t0 : 0;
  out.end_time_s = std::isfinite(t1) ? t1 : 0;
  return out;
}

void PrintImportedLocally(const store::ImportedExperiment& e, const std::string& db, std::ostream& out) {
  out << "imported " << e.name << ": " << e.sensor_count << " sensors, " << e.sample_count
      << " samples, t = " << Fixed(e.start_time_s, 1) << " .. " << Fixed(e.end_time_s, 1) << " s, into " << db
      << "\n";
}

// A bundle is streamed into the store (BundleSource): the import holds a batch of rows, not the bundle.
Result<store::ImportedExperiment> ImportBundle(const std::string& dir, store::ExperimentStore& store) {
  auto source = import::BundleSource::Open(dir);
  if (!source.ok()) return source.status();
  return store.ImportFrom(**source, store::IfExists::kRefuse);
}

Result<store::ImportedExperiment> ImportFds(const Arguments& args, store::ExperimentStore& store,
                                            std::vector<std::string>& notes) {
  import::FdsOptions options;
  if (auto it = args.options.find("tunnel"); it != args.options.end()) {
    auto tunnel = ParseTunnel(it->second);
    if (!tunnel.ok()) return tunnel.status();
    options.tunnel = *tunnel;
  }
  if (auto it = args.options.find("name"); it != args.options.end()) options.name = it->second;
  if (auto it = args.options.find("scale"); it != args.options.end()) options.scale = it->second;
  if (auto it = args.options.find("scale-factor"); it != args.options.end()) {
    auto factor = NumberArgument("scale-factor", it->second);
    if (!factor.ok()) return factor.status();
    options.scale_factor = *factor;
  }
  auto read = import::ReadFds(args.positional[0], args.positional[1], options);
  if (!read.ok()) return read.status();
  notes = std::move(read->notes);
  TS_RETURN_IF_ERROR(store.Import(read->experiment));
  return Figures(read->experiment);
}

Status Import(const Arguments& args, store::ExperimentStore& store, std::ostream& out) {
  const bool fds = args.flags.count("fds") > 0;
  if (fds != (args.positional.size() == 2))
    return Status::InvalidArgument(fds ? "import --fds needs CASE.fds and CASE_devc.csv"
                                       : "import takes one BUNDLE_DIR (or --fds CASE.fds CASE_devc.csv)");
  if (!fds && (args.options.count("tunnel") || args.options.count("name") || args.options.count("scale") ||
               args.options.count("scale-factor")))
    return Status::InvalidArgument("--tunnel, --name, --scale and --scale-factor apply to import --fds only");
  std::vector<std::string> notes;
  auto imported = fds ? ImportFds(args, store, notes) : ImportBundle(args.positional[0], store);
  if (!imported.ok()) return imported.status();
  if (args.flags.count("json")) {
    auto list = store.List();
    if (!list.ok()) return list.status();
    for (const auto& summary : *list) {
      if (summary.name == imported->name) PrintImported(summary, notes, "into " + *args.db, true, out);
    }
    return Status::Ok();
  }
  for (const auto& note : notes) out << "note: " << note << "\n";
  PrintImportedLocally(*imported, *args.db, out);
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
