#include "local_commands.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "json_writer.h"
#include "science_commands.h"
#include "ts/import/bundle.h"
#include "ts/import/fds.h"

namespace ts::cli {
namespace {

std::string Fixed(double v, int decimals = 2) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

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

void PrintImported(const core::Experiment& e, const std::string& db, std::ostream& out) {
  double t0 = INFINITY, t1 = -INFINITY;
  std::size_t samples = 0;
  for (const auto& s : e.sensors) {
    if (s.series.times_s.empty()) continue;
    t0 = std::min(t0, s.series.times_s.front());
    t1 = std::max(t1, s.series.times_s.back());
    samples += s.series.values.size();
  }
  out << "imported " << e.info.name << ": " << e.sensors.size() << " sensors, " << samples << " samples, t = "
      << Fixed(std::isfinite(t0) ? t0 : 0, 1) << " .. " << Fixed(std::isfinite(t1) ? t1 : 0, 1) << " s, into " << db
      << "\n";
}

Status Import(const Arguments& args, store::ExperimentStore& store, std::ostream& out) {
  const bool fds = args.flags.count("fds") > 0;
  if (fds != (args.positional.size() == 2))
    return Status::InvalidArgument(fds ? "import --fds needs CASE.fds and CASE_devc.csv"
                                       : "import takes one BUNDLE_DIR (or --fds CASE.fds CASE_devc.csv)");
  if (!fds && (args.options.count("tunnel") || args.options.count("name")))
    return Status::InvalidArgument("--tunnel and --name apply to import --fds only");
  core::Experiment experiment;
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
    for (const auto& note : read->notes) out << "note: " << note << "\n";
    experiment = std::move(read->experiment);
  } else {
    auto read = import::ReadBundle(args.positional[0]);
    if (!read.ok()) return read.status();
    experiment = std::move(*read);
  }
  TS_RETURN_IF_ERROR(store.Import(experiment));
  PrintImported(experiment, *args.db, out);
  return Status::Ok();
}

Status List(const Arguments& args, store::ExperimentStore& store, std::ostream& out) {
  auto list = store.List();
  if (!list.ok()) return list.status();
  if (args.flags.count("json")) {
    JsonWriter w;
    w.BeginObject().Key("experiments").BeginArray();
    for (const auto& e : *list) {
      w.BeginObject();
      w.Key("name").String(e.name).Key("title").String(e.title).Key("scale").String(e.scale);
      w.Key("sensor_count").Int(e.sensor_count).Key("start_time_s").Number(e.start_time_s);
      w.Key("end_time_s").Number(e.end_time_s).Key("imported_at_unix_s").Int(e.imported_at_unix_s);
      w.EndObject();
    }
    w.EndArray().EndObject();
    out << w.str() << "\n";
    return Status::Ok();
  }
  if (list->empty()) {
    out << "no experiments in " << *args.db << "\n";
    return Status::Ok();
  }
  char line[512];
  std::snprintf(line, sizeof line, "%-28s %-6s %8s %10s %10s  %s\n", "NAME", "SCALE", "SENSORS", "START_S", "END_S",
                "TITLE");
  out << line;
  for (const auto& e : *list) {
    std::snprintf(line, sizeof line, "%-28s %-6s %8d %10.1f %10.1f  %s\n", e.name.c_str(), e.scale.c_str(),
                  e.sensor_count, e.start_time_s, e.end_time_s, e.title.c_str());
    out << line;
  }
  return Status::Ok();
}

void WriteInfoJson(const core::Experiment& e, std::ostream& out) {
  const auto& i = e.info;
  JsonWriter w;
  w.BeginObject();
  w.Key("name").String(i.name).Key("title").String(i.title).Key("description").String(i.description);
  w.Key("source").String(i.source).Key("scale").String(i.scale).Key("scale_factor").Number(i.scale_factor);
  w.Key("tunnel").BeginObject().Key("length_m").Number(i.tunnel.length_m).Key("width_m").Number(i.tunnel.width_m);
  w.Key("height_m").Number(i.tunnel.height_m).Key("cross_section").String(i.tunnel.cross_section).EndObject();
  w.Key("fire").BeginObject().Key("base_centre_m").BeginArray().Number(i.fire.base_centre.x);
  w.Number(i.fire.base_centre.y).Number(i.fire.base_centre.z).EndArray();
  w.Key("size_m").BeginArray().Number(i.fire.size_m.x).Number(i.fire.size_m.y).Number(i.fire.size_m.z).EndArray();
  w.Key("peak_hrr_kw");
  i.fire.peak_hrr_kw ? w.Number(*i.fire.peak_hrr_kw) : w.Null();
  w.EndObject();
  w.Key("ventilation").BeginObject().Key("kind").String(i.ventilation.kind).Key("velocity_m_s");
  i.ventilation.velocity_m_s ? w.Number(*i.ventilation.velocity_m_s) : w.Null();
  w.Key("direction").String(i.ventilation.direction).EndObject();
  w.Key("thresholds").BeginObject().Key("fire_temperature_c").Number(i.thresholds.fire_temperature_c);
  w.Key("visibility_factor").Number(i.thresholds.visibility_factor);
  w.Key("max_visibility_m").Number(i.thresholds.max_visibility_m).EndObject();
  w.Key("ranges").BeginObject();
  for (const auto& [k, r] : i.ranges) w.Key(k).BeginArray().Number(r.min).Number(r.max).EndArray();
  w.EndObject().Key("derivation").BeginObject();
  for (const auto& [k, v] : i.derivation) w.Key(k).Number(v);
  w.EndObject();
  w.Key("sensor_count").Int(static_cast<long long>(e.sensors.size()));
  w.Key("sensors").BeginArray();
  for (const auto& s : e.sensors) {
    w.BeginObject().Key("id").String(s.id).Key("kind").String(core::KindName(s.kind));
    w.Key("quantity").String(core::QuantityName(s.quantity)).Key("unit").String(core::UnitOf(s.quantity));
    w.Key("position_m").BeginArray().Number(s.position.x).Number(s.position.y).Number(s.position.z).EndArray();
    w.Key("sample_count").Int(static_cast<long long>(s.series.values.size()));
    std::size_t missing = 0;
    for (float v : s.series.values) missing += std::isnan(v) ? 1 : 0;
    w.Key("missing_count").Int(static_cast<long long>(missing)).EndObject();
  }
  w.EndArray();
  w.Key("signals").BeginArray();
  for (const auto& s : e.signals) w.String(s.name);
  w.EndArray().EndObject();
  out << w.str() << "\n";
}

void WriteInfoText(const core::Experiment& e, std::ostream& out) {
  const auto& i = e.info;
  out << i.name << ": " << i.title << "\n";
  out << "  scale        " << i.scale << (i.scale == "model" ? " 1:" + Fixed(i.scale_factor, 0) : "") << "\n";
  out << "  tunnel       " << Fixed(i.tunnel.length_m) << " x " << Fixed(i.tunnel.width_m) << " x "
      << Fixed(i.tunnel.height_m) << " m (length x width x height)\n";
  out << "  fire         base centre (" << Fixed(i.fire.base_centre.x) << ", " << Fixed(i.fire.base_centre.y) << ", "
      << Fixed(i.fire.base_centre.z) << ") m, size " << Fixed(i.fire.size_m.x) << " x " << Fixed(i.fire.size_m.y)
      << " x " << Fixed(i.fire.size_m.z) << " m";
  if (i.fire.peak_hrr_kw) out << ", peak " << Fixed(*i.fire.peak_hrr_kw / 1000.0, 1) << " MW";
  out << "\n  ventilation  " << i.ventilation.kind << " " << i.ventilation.direction;
  if (i.ventilation.velocity_m_s) out << " " << Fixed(*i.ventilation.velocity_m_s) << " m/s";
  out << "\n  thresholds   fire " << Fixed(i.thresholds.fire_temperature_c, 0) << " C, visibility factor "
      << Fixed(i.thresholds.visibility_factor, 1) << ", max visibility " << Fixed(i.thresholds.max_visibility_m, 0)
      << " m\n";
  std::map<std::string, int> per_kind;
  for (const auto& s : e.sensors) ++per_kind[std::string(core::KindName(s.kind))];
  out << "  sensors      " << e.sensors.size() << " (";
  bool first = true;
  for (const auto& [k, n] : per_kind) {
    out << (first ? "" : ", ") << n << " " << k;
    first = false;
  }
  out << ")\n";
  if (!e.signals.empty()) {
    out << "  signals     ";
    for (const auto& s : e.signals) out << " " << s.name;
    out << "\n";
  }
  char line[256];
  std::snprintf(line, sizeof line, "  %-20s %-18s %-22s %9s %9s %9s %8s\n", "ID", "KIND", "QUANTITY", "X_M", "Y_M",
                "Z_M", "SAMPLES");
  out << line;
  for (const auto& s : e.sensors) {
    std::snprintf(line, sizeof line, "  %-20s %-18s %-22s %9.3f %9.3f %9.3f %8zu\n", s.id.c_str(),
                  std::string(core::KindName(s.kind)).c_str(), std::string(core::QuantityName(s.quantity)).c_str(),
                  s.position.x, s.position.y, s.position.z, s.series.values.size());
    out << line;
  }
}

Status Info(const Arguments& args, store::ExperimentStore& store, std::ostream& out) {
  auto e = store.Load(args.positional[0]);
  if (!e.ok()) return e.status();
  if (args.flags.count("json"))
    WriteInfoJson(*e, out);
  else
    WriteInfoText(*e, out);
  return Status::Ok();
}

Status Delete(const Arguments& args, store::ExperimentStore& store, std::ostream& out) {
  TS_RETURN_IF_ERROR(store.Delete(args.positional[0]));
  out << "deleted " << args.positional[0] << "\n";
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

Status RunLocalCommand(const Arguments& args, store::ExperimentStore& store, std::ostream& out) {
  if (args.command == "import") return Import(args, store, out);
  if (args.command == "list") return List(args, store, out);
  if (args.command == "info") return Info(args, store, out);
  if (args.command == "delete") return Delete(args, store, out);
  if (args.command == "export") return Export(args, store, out);
  if (IsScienceCommand(args.command)) {
    auto experiment = store.Load(args.positional[0]);
    if (!experiment.ok()) return experiment.status();
    return RunScienceCommand(args, *experiment, out);
  }
  return Status::InvalidArgument("unknown command '" + args.command + "'");
}

}  // namespace ts::cli
