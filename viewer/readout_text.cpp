#include "readout_text.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "calibration_text.h"
#include "ts/render/hatching.h"

namespace ts::viewer {
namespace {

constexpr double kProbeInsetM = 0.05;

std::string UnitLabel(std::string_view unit) { return unit == "C" ? "°C" : std::string(unit); }

std::string Seconds(double t_s) { return fmt::format("{:.0f} s", t_s); }

std::string Fed(double fed) { return fmt::format("{:.2f}", fed); }

}  // namespace

std::vector<std::string> ClickProbeFields(bool with_errors) {
  std::vector<std::string> fields;
  for (const char* f : {"temperature", "visibility", "o2", "co", "co2"}) {
    fields.emplace_back(f);
    if (with_errors) fields.push_back(std::string(f) + "_error");
  }
  return fields;
}

std::string SourceLabel(std::string_view source) {
  if (source == "derived-calibrated") return "derived (calibrated)";
  if (source == "derived-default") return "derived (default constants)";
  return std::string(source);
}

std::vector<std::string> ProbeLines(const client::ProbeResult& probe, bool with_errors) {
  std::vector<std::string> lines;
  for (const client::ProbeField& f : probe.fields) {
    if (f.name.ends_with("_error") || f.values.empty()) continue;
    std::string line = QuantityLabel(f.name) + " " + ShortNumber(f.values[0]) + " " + UnitLabel(f.unit);
    if (with_errors) {
      for (const client::ProbeField& e : probe.fields) {
        if (e.name == f.name + "_error" && !e.values.empty()) line += " ± " + ShortNumber(e.values[0]);
      }
    }
    if (!f.source.empty()) line += " (" + SourceLabel(f.source) + ")";
    lines.push_back(std::move(line));
  }
  return lines;
}

std::vector<std::string> DoseLines(const DoseView& d) {
  std::vector<std::string> lines;
  std::string first = "walk FED " + Fed(d.totals.fed);
  if (d.band) first += " (" + Fed(d.band->low.fed) + "-" + Fed(d.band->high.fed) + ")";
  first += ", governing " + d.totals.governing + ", " + std::to_string(d.waypoints) + " waypoints";
  lines.push_back(std::move(first));
  lines.push_back("  gas " + Fed(d.totals.gas) + "  CO2 " + Fed(d.totals.co2) + "  heat " + Fed(d.totals.heat));
  const std::string expected = d.fed_1 ? "expected " + Seconds(d.fed_1->time_s) : "expected: not reached";
  if (!d.band) {
    lines.push_back("  FED 1.0: " + expected);
  } else if (d.band->earliest_fed_1) {
    lines.push_back("  FED 1.0 may be reached from t = " + Seconds(d.band->earliest_fed_1->time_s) + " (" + expected +
                    ")");
  } else {
    lines.push_back("  FED 1.0 not reached, even with the error estimates against");
  }
  return lines;
}

std::string HatchLegend(const render::CrossSectionSpec& spec) {
  if (!spec.hatching) return "";
  const double t = spec.hatching->threshold;
  return "hatched: estimated error > " + ShortNumber(t) + " " + spec.scale.unit + "; grey: > " +
         ShortNumber(render::kHeavyHatchRatio * t) + " " + spec.scale.unit;
}

std::array<double, 3> ClickProbePoint(const std::array<double, 3>& from, const std::array<double, 3>& direction,
                                      const std::array<double, 3>& end, const std::optional<SectionPlane>& plane) {
  double length = 0;
  for (int i = 0; i < 3; ++i) length += direction[i] * direction[i];
  length = std::sqrt(length);
  std::array<double, 3> unit{};
  for (int i = 0; i < 3; ++i) unit[i] = length > 0 ? direction[i] / length : 0;
  double reach = 0;  // how far along `unit` the sight line ended
  for (int i = 0; i < 3; ++i) reach += (end[i] - from[i]) * unit[i];
  if (plane && plane->axis >= 0 && plane->axis < 3 && unit[plane->axis] != 0) {
    const double s = (plane->position_m - from[plane->axis]) / unit[plane->axis];
    if (s > 0 && s < reach) return {from[0] + s * unit[0], from[1] + s * unit[1], from[2] + s * unit[2]};
  }
  const double s = std::max(0.0, reach - kProbeInsetM);
  return {from[0] + s * unit[0], from[1] + s * unit[1], from[2] + s * unit[2]};
}

}  // namespace ts::viewer
