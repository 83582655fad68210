#include "ts/client/analysis_csv.h"

#include <fmt/format.h>

#include <cmath>
#include <optional>

namespace ts::client {
namespace {

std::string Cell(const std::optional<double>& v) { return v && std::isfinite(*v) ? fmt::format("{}", *v) : ""; }
std::string Cell(double v) { return Cell(std::optional<double>(v)); }
std::string Cell(float v) { return std::isfinite(v) ? fmt::format("{}", v) : ""; }  // the field's precision

std::optional<double> Since(const std::optional<double>& t, double ignition_s) {
  return t ? std::optional<double>(*t - ignition_s) : std::nullopt;
}

// The rows of `history` for the points [first, last), each column prefixed when `prefixed`.
std::string History(const HistoryResult& history, std::size_t first, std::size_t last, bool prefixed,
                    double ignition_s) {
  std::string out = "time_s,since_ignition_s";
  for (std::size_t p = first; p < last; ++p)
    for (const auto& f : history.fields)
      out += "," + (prefixed ? "P" + std::to_string(p + 1) + "_" : std::string()) + CsvColumn(f.name, f.unit);
  out += "\n";
  const std::size_t nt = history.times_s.size();
  for (std::size_t t = 0; t < nt; ++t) {
    out += Cell(history.times_s[t]) + "," + Cell(history.times_s[t] - ignition_s);
    for (std::size_t p = first; p < last; ++p) {
      for (const auto& f : history.fields) {
        const std::size_t i = p * nt + t;
        out += "," + (i < f.values.size() ? Cell(f.values[i]) : std::string());
      }
    }
    out += "\n";
  }
  return out;
}

}  // namespace

std::string CsvColumn(const std::string& name, const std::string& unit) {
  std::string u;
  for (char c : unit) {
    if (c == '/')
      u += "per_";
    else if (c == '%')
      u += "pct";
    else if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_')
      u += c;
  }
  if (u.rfind("1per_", 0) == 0) u = u.substr(1);  // "1/m": per_m
  return u.empty() ? name : name + "_" + u;
}

std::string FrontCsv(const FrontResult& front, double ignition_s) {
  std::string out = "time_s,since_ignition_s,upstream_x_m,downstream_x_m\n";
  for (const auto& at : front.fronts)
    out += fmt::format("{},{},{},{}\n", Cell(at.time_s), Cell(at.time_s - ignition_s), Cell(at.upstream_x_m),
                       Cell(at.downstream_x_m));
  return out;
}

std::string ArrivalsCsv(const FrontResult& front, double ignition_s) {
  std::string out = "x_m,first_reached_s,since_ignition_s\n";
  for (const auto& a : front.arrivals)
    out += fmt::format("{},{},{}\n", Cell(a.x_m), Cell(a.time_s), Cell(Since(a.time_s, ignition_s)));
  return out;
}

std::string HistoryCsv(const HistoryResult& history, std::size_t points, double ignition_s) {
  return History(history, 0, points, points > 1, ignition_s);
}

std::string HistoryCsvOfPoint(const HistoryResult& history, std::size_t point, double ignition_s) {
  return History(history, point, point + 1, false, ignition_s);
}

std::string LineCsv(const ProbeRequest& line, const ProbeResult& values) {
  std::string out = "distance_m,x_m,y_m,z_m";
  for (const auto& f : values.fields) out += "," + CsvColumn(f.name, f.unit);
  out += "\n";
  for (std::size_t i = 0; i < line.points.size(); ++i) {
    const auto& a = line.points.front();
    const auto& p = line.points[i];
    out += Cell(std::hypot(p[0] - a[0], p[1] - a[1], p[2] - a[2])) + "," + Cell(p[0]) + "," + Cell(p[1]) + "," +
           Cell(p[2]);
    for (const auto& f : values.fields) out += "," + (i < f.values.size() ? Cell(static_cast<float>(f.values[i])) : "");
    out += "\n";
  }
  return out;
}

}  // namespace ts::client
