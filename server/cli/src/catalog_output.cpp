#include "catalog_output.h"

#include <cstdio>
#include <map>

#include "json_writer.h"
#include "text_format.h"

namespace ts::cli {
namespace {

void WriteInfoJson(const ExperimentDescription& d, std::ostream& out) {
  const auto& i = d.info;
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
  w.Key("sensor_count").Int(static_cast<long long>(d.sensors.size()));
  w.Key("sensors").BeginArray();
  for (const auto& s : d.sensors) {
    w.BeginObject().Key("id").String(s.id).Key("kind").String(s.kind);
    w.Key("quantity").String(s.quantity).Key("unit").String(s.unit);
    w.Key("position_m").BeginArray().Number(s.position.x).Number(s.position.y).Number(s.position.z).EndArray();
    w.Key("sample_count").Int(static_cast<long long>(s.sample_count));
    w.Key("missing_count").Int(static_cast<long long>(s.missing_count)).EndObject();
  }
  w.EndArray();
  w.Key("signals").BeginArray();
  for (const auto& s : d.signals) w.String(s);
  w.EndArray().EndObject();
  out << w.str() << "\n";
}

void WriteInfoText(const ExperimentDescription& d, std::ostream& out) {
  const auto& i = d.info;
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
  for (const auto& s : d.sensors) ++per_kind[s.kind];
  out << "  sensors      " << d.sensors.size() << " (";
  bool first = true;
  for (const auto& [k, n] : per_kind) {
    out << (first ? "" : ", ") << n << " " << k;
    first = false;
  }
  out << ")\n";
  if (!d.signals.empty()) {
    out << "  signals     ";
    for (const auto& s : d.signals) out << " " << s;
    out << "\n";
  }
  char line[256];
  std::snprintf(line, sizeof line, "  %-20s %-18s %-22s %9s %9s %9s %8s\n", "ID", "KIND", "QUANTITY", "X_M", "Y_M",
                "Z_M", "SAMPLES");
  out << line;
  for (const auto& s : d.sensors) {
    std::snprintf(line, sizeof line, "  %-20s %-18s %-22s %9.3f %9.3f %9.3f %8zu\n", s.id.c_str(), s.kind.c_str(),
                  s.quantity.c_str(), s.position.x, s.position.y, s.position.z, s.sample_count);
    out << line;
  }
}

}  // namespace

void PrintList(const std::vector<store::ExperimentSummary>& list, const std::string& where, bool json,
               std::ostream& out) {
  if (json) {
    JsonWriter w;
    w.BeginObject().Key("experiments").BeginArray();
    for (const auto& e : list) {
      w.BeginObject();
      w.Key("name").String(e.name).Key("title").String(e.title).Key("scale").String(e.scale);
      w.Key("sensor_count").Int(e.sensor_count).Key("start_time_s").Number(e.start_time_s);
      w.Key("end_time_s").Number(e.end_time_s).Key("imported_at_unix_s").Int(e.imported_at_unix_s);
      w.EndObject();
    }
    w.EndArray().EndObject();
    out << w.str() << "\n";
    return;
  }
  if (list.empty()) {
    out << "no experiments " << where << "\n";
    return;
  }
  char line[512];
  std::snprintf(line, sizeof line, "%-28s %-6s %8s %10s %10s  %s\n", "NAME", "SCALE", "SENSORS", "START_S", "END_S",
                "TITLE");
  out << line;
  for (const auto& e : list) {
    std::snprintf(line, sizeof line, "%-28s %-6s %8d %10.1f %10.1f  %s\n", e.name.c_str(), e.scale.c_str(),
                  e.sensor_count, e.start_time_s, e.end_time_s, e.title.c_str());
    out << line;
  }
}

void PrintInfo(const ExperimentDescription& description, bool json, std::ostream& out) {
  if (json)
    WriteInfoJson(description, out);
  else
    WriteInfoText(description, out);
}

}  // namespace ts::cli
