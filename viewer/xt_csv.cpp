#include "xt_csv.h"

#include <fmt/format.h>

#include <cmath>
#include <optional>

namespace ts::viewer {
namespace {

std::string Cell(const std::optional<double>& v) { return v && std::isfinite(*v) ? fmt::format("{}", *v) : ""; }
std::string Cell(float v) { return std::isfinite(v) ? fmt::format("{}", v) : ""; }

}  // namespace

std::string FrontCsv(const client::FrontResult& front) {
  std::string out = "time_s,upstream_x_m,downstream_x_m\n";
  for (const auto& at : front.fronts) {
    out += fmt::format("{},{},{}\n", at.time_s, Cell(at.upstream_x_m), Cell(at.downstream_x_m));
  }
  return out;
}

std::string ArrivalsCsv(const client::FrontResult& front) {
  std::string out = "x_m,arrival_time_s\n";
  for (const auto& a : front.arrivals) out += fmt::format("{},{}\n", a.x_m, Cell(a.time_s));
  return out;
}

std::string HistoryColumn(const client::HistoryField& field) {
  std::string unit;
  for (char c : field.unit) {
    if (c == '/')
      unit += "per_";
    else if (c == '%')
      unit += "pct";
    else if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_')
      unit += c;
  }
  if (unit.rfind("1per_", 0) == 0) unit = unit.substr(1);  // "1/m": per_m
  return unit.empty() ? field.name : field.name + "_" + unit;
}

std::string HistoryCsv(const client::HistoryResult& result, std::size_t point) {
  std::string out = "time_s";
  for (const auto& f : result.fields) out += "," + HistoryColumn(f);
  out += "\n";
  const std::size_t nt = result.times_s.size();
  for (std::size_t t = 0; t < nt; ++t) {
    out += fmt::format("{}", result.times_s[t]);
    for (const auto& f : result.fields) {
      const std::size_t i = point * nt + t;
      out += "," + (i < f.values.size() ? Cell(f.values[i]) : std::string());
    }
    out += "\n";
  }
  return out;
}

}  // namespace ts::viewer
