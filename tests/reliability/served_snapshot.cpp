#include "served_snapshot.h"

#include <fmt/format.h>

#include <set>
#include <sstream>

namespace ts::testing {
namespace {

std::string Num(double v) { return fmt::format("{:.17g}", v); }

void WriteMetadata(const client::ExperimentMetadata& m, std::ostringstream& out) {
  const std::string p = "info " + m.name + " ";
  out << p << "title " << m.title << "\n" << p << "scale " << m.scale << " " << Num(m.scale_factor) << "\n";
  out << p << "tunnel " << Num(m.tunnel_size_m[0]) << " " << Num(m.tunnel_size_m[1]) << " " << Num(m.tunnel_size_m[2])
      << "\n";
  out << p << "fire " << Num(m.fire_base_centre_m[0]) << " " << Num(m.fire_size_m[0]) << "\n";
  out << p << "time " << Num(m.start_time_s) << " " << Num(m.end_time_s) << " keyframes " << m.keyframe_times_s.size()
      << "\n";
  for (const auto& s : m.sensors) {
    out << p << "sensor " << s.id << " " << s.quantity << " " << Num(s.position_m[0]) << " " << Num(s.position_m[1])
        << " " << Num(s.position_m[2]) << " samples " << s.sample_count << " missing " << s.missing_count << "\n";
  }
  for (const auto& s : m.signals) out << p << "signal " << s << "\n";
}

Status WriteProbe(client::Client& c, const client::ExperimentMetadata& m, std::ostringstream& out) {
  client::ProbeRequest request;
  request.experiment = m.name;
  request.time_s = 0.5 * (m.start_time_s + m.end_time_s);
  request.fields = {"temperature", "co"};
  for (double f : {0.1, 0.5, 0.72, 0.9}) {
    request.points.push_back({f * m.tunnel_size_m[0], 0.0, 0.6 * m.tunnel_size_m[2]});
  }
  auto probe = c.Probe(request);
  if (!probe.ok()) return probe.status();
  for (const auto& field : probe->fields) {
    out << "probe " << m.name << " " << field.name << " " << field.unit;
    for (double v : field.values) out << " " << Num(v);
    out << "\n";
  }
  return Status::Ok();
}

}  // namespace

Result<std::string> ServedSnapshot(client::Client& c) {
  auto list = c.ListExperiments();
  if (!list.ok()) return list.status();
  std::ostringstream out;
  for (const auto& e : *list) {
    out << "list " << e.name << " " << e.title << " " << e.scale << " sensors " << e.sensor_count << " "
        << Num(e.start_time_s) << " " << Num(e.end_time_s) << "\n";
  }
  for (const auto& e : *list) {
    auto m = c.GetMetadata(e.name);
    if (!m.ok()) return m.status();
    WriteMetadata(*m, out);
    TS_RETURN_IF_ERROR(WriteProbe(c, *m, out));
  }
  return out.str();
}

std::string MissingLines(const std::string& before, const std::string& after, int at_most) {
  std::set<std::string> have;
  std::istringstream a(after);
  for (std::string line; std::getline(a, line);) have.insert(line);
  std::ostringstream out;
  std::istringstream b(before);
  int n = 0;
  for (std::string line; std::getline(b, line);) {
    if (have.count(line)) continue;
    if (n++ < at_most) out << "  " << line << "\n";
  }
  if (n > at_most) out << "  ... and " << (n - at_most) << " more\n";
  return out.str();
}

}  // namespace ts::testing
