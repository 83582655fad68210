#include "analysis_output.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "json_text.h"
#include "text_format.h"
#include "ts/client/analysis_csv.h"
#include "ts/json.h"

namespace ts::cli {
namespace {

// A CSV cell: the shortest text that reads back to the same number; empty for a missing one.
template <typename T>
std::string Cell(T v) {
  return std::isfinite(v) ? fmt::format("{}", v) : std::string();
}
std::string Cell(const std::optional<double>& v) { return v ? Cell(*v) : std::string(); }

Json Point(const std::array<double, 3>& p) { return {{"x_m", p[0]}, {"y_m", p[1]}, {"z_m", p[2]}}; }
Json Optional(const std::optional<double>& v) { return v ? Json(*v) : Json(nullptr); }

}  // namespace

void PrintHistory(const client::HistoryRequest& q, const client::HistoryResult& h, double ignition_s, bool json,
                  std::ostream& out) {
  const std::size_t nt = h.times_s.size();
  if (json) {
    Json points = Json::array(), fields = Json::array(), since = Json::array();
    for (const auto& p : q.points) points.push_back(Point(p));
    for (double t : h.times_s) since.push_back(t - ignition_s);
    for (const auto& f : h.fields) {
      Json per_point = Json::array();
      for (std::size_t p = 0; p < q.points.size(); ++p)
        per_point.push_back(std::vector<float>(f.values.begin() + p * nt, f.values.begin() + (p + 1) * nt));
      fields.push_back({{"name", f.name}, {"unit", f.unit}, {"values", std::move(per_point)}});
    }
    out << JsonText({{"experiment", q.experiment},
                     {"ignition_s", ignition_s},
                     {"points", std::move(points)},
                     {"times_s", h.times_s},
                     {"since_ignition_s", std::move(since)},
                     {"fields", std::move(fields)}})
        << "\n";
    return;
  }
  out << client::HistoryCsv(h, q.points.size(), ignition_s);
}

void PrintLine(const client::ProbeRequest& q, const client::ProbeResult& p, double ignition_s, bool json,
               std::ostream& out) {
  auto distance = [&](std::size_t i) {
    const auto& a = q.points.front();
    const auto& b = q.points[i];
    return std::hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
  };
  if (json) {
    Json units = Json::object(), points = Json::array();
    for (const auto& f : p.fields) units[f.name] = f.unit;
    for (std::size_t i = 0; i < q.points.size(); ++i) {
      Json point = Point(q.points[i]);
      point["distance_m"] = distance(i);
      for (const auto& f : p.fields) point[f.name] = f.values[i];
      points.push_back(std::move(point));
    }
    out << JsonText({{"experiment", q.experiment},
                     {"t_s", q.time_s},
                     {"since_ignition_s", q.time_s - ignition_s},
                     {"units", std::move(units)},
                     {"points", std::move(points)}})
        << "\n";
    return;
  }
  out << client::LineCsv(q, p);
}

void PrintFront(const client::FrontRequest& q, const client::FrontResult& f, double ignition_s, FrontFormat format,
                std::ostream& out) {
  if (format == FrontFormat::kCsv) {
    out << client::FrontCsv(f, ignition_s);
    return;
  }
  if (format == FrontFormat::kArrivalsCsv) {
    out << client::ArrivalsCsv(f, ignition_s);
    return;
  }
  if (format == FrontFormat::kJson) {
    Json fronts = Json::array(), arrivals = Json::array();
    for (const auto& at : f.fronts)
      fronts.push_back({{"time_s", at.time_s},
                        {"upstream_x_m", Optional(at.upstream_x_m)},
                        {"downstream_x_m", Optional(at.downstream_x_m)}});
    for (const auto& a : f.arrivals) arrivals.push_back({{"x_m", a.x_m}, {"first_reached_s", Optional(a.time_s)}});
    out << JsonText({{"experiment", q.experiment},
                     {"field", f.field},
                     {"unit", f.unit},
                     {"level", f.level},
                     {"y_m", f.y_m},
                     {"z_m", f.z_m},
                     {"fire_x_m", f.fire_x_m},
                     {"downstream", f.downstream},
                     {"ignition_s", ignition_s},
                     {"points", f.x_m.size()},
                     {"times", f.times_s.size()},
                     {"upstream_speed_m_s", Optional(f.upstream_speed_m_s)},
                     {"downstream_speed_m_s", Optional(f.downstream_speed_m_s)},
                     {"fronts", std::move(fronts)},
                     {"arrivals", std::move(arrivals)}})
        << "\n";
    return;
  }
  out << fmt::format("{}: {} {:g} {} front along x at y = {} m, z = {} m; {} points x {} times\n", q.experiment,
                     f.field, f.level, f.unit, Fixed(f.y_m, 2), Fixed(f.z_m, 2), f.x_m.size(), f.times_s.size());
  out << fmt::format("fire at x = {} m; downstream is {}; ignition at t = {} s\n", Fixed(f.fire_x_m, 2), f.downstream,
                     Fixed(ignition_s, 1));
  auto side = [&](const char* name, auto member, const std::optional<double>& speed) {
    const client::FrontAtTime* far = nullptr;
    for (const auto& at : f.fronts) {
      if (!(at.*member)) continue;
      if (!far || std::abs(*(at.*member) - f.fire_x_m) > std::abs(*(far->*member) - f.fire_x_m)) far = &at;
    }
    if (!far) {
      out << fmt::format("{}: never reached\n", name);
      return;
    }
    out << fmt::format("{}: farthest x = {} m at t = {} s; speed {}\n", name, Fixed(*(far->*member), 2),
                       Fixed(far->time_s, 1),
                       speed ? Fixed(*speed, 3) + " m/s" : std::string("- (not inside the tunnel at two times)"));
  };
  side("downstream", &client::FrontAtTime::downstream_x_m, f.downstream_speed_m_s);
  side("upstream (back-layering)", &client::FrontAtTime::upstream_x_m, f.upstream_speed_m_s);
  out << fmt::format("  {:>10} {:>10} {:>14} {:>14}\n", "T_S", "SINCE_IGN_S", "UPSTREAM_X_M", "DOWNSTREAM_X_M");
  for (const auto& at : f.fronts) {
    out << fmt::format("  {:>10} {:>10} {:>14} {:>14}\n", Fixed(at.time_s, 1), Fixed(at.time_s - ignition_s, 1),
                       at.upstream_x_m ? Fixed(*at.upstream_x_m, 2) : "-",
                       at.downstream_x_m ? Fixed(*at.downstream_x_m, 2) : "-");
  }
}

void PrintCompare(const client::CompareRequest& q, const client::CompareResult& c, CompareFormat format,
                  std::ostream& out) {
  if (format == CompareFormat::kJson) {
    Json comparisons = Json::array(), summary = Json::array();
    for (const auto& x : c.comparisons) {
      Json o = {{"id", x.id},
                {"quantity", x.quantity},
                {"unit", x.unit},
                {"position_a_m", Point(x.position_a_m)},
                {"position_b_m", Point(x.position_b_m)},
                {"baseline_a", x.baseline_a},
                {"baseline_b", x.baseline_b},
                {"peak_a", x.peak_a},
                {"peak_b", x.peak_b},
                {"peak_a_time_s", x.peak_a_time_s},
                {"peak_b_time_s", x.peak_b_time_s},
                {"relative_difference", Optional(x.relative_difference)},
                {"peak_time_shift_s", x.peak_time_shift_s},
                {"rms_difference", x.rms_difference},
                {"samples", x.samples}};
      comparisons.push_back(std::move(o));
    }
    for (const auto& s : c.summary)
      summary.push_back({{"quantity", s.quantity},
                         {"unit", s.unit},
                         {"comparisons", s.comparisons},
                         {"with_rise", s.with_rise},
                         {"mean_relative_difference", s.mean_relative_difference},
                         {"rms_relative_difference", s.rms_relative_difference},
                         {"mean_time_shift_s", s.mean_time_shift_s},
                         {"mean_rms_difference", s.mean_rms_difference}});
    out << JsonText({{"experiment_a", q.experiment_a},
                     {"experiment_b", q.experiment_b},
                     {"ignition_a_s", c.ignition_a_s},
                     {"ignition_b_s", c.ignition_b_s},
                     {"time_shift_s", q.time_shift_s},
                     {"time_scale", c.time_scale},
                     {"length_scale", c.length_scale},
                     {"comparisons", std::move(comparisons)},
                     {"summary", std::move(summary)}})
        << "\n";
    return;
  }
  if (format == CompareFormat::kCsv) {
    out << "id,quantity,unit,x_m,y_m,z_m,baseline_a,baseline_b,peak_a,peak_b,peak_a_time_s,peak_b_time_s,"
           "relative_difference,peak_time_shift_s,rms_difference,samples\n";
    for (const auto& x : c.comparisons) {
      out << x.id << "," << x.quantity << "," << x.unit << "," << Cell(x.position_a_m[0]) << ","
          << Cell(x.position_a_m[1]) << "," << Cell(x.position_a_m[2]) << "," << Cell(x.baseline_a) << ","
          << Cell(x.baseline_b) << "," << Cell(x.peak_a) << "," << Cell(x.peak_b) << "," << Cell(x.peak_a_time_s) << ","
          << Cell(x.peak_b_time_s) << "," << Cell(x.relative_difference) << "," << Cell(x.peak_time_shift_s) << ","
          << Cell(x.rms_difference) << "," << x.samples << "\n";
    }
    return;
  }
  out << fmt::format(
      "{} (A, measured) against {} (B): on time since ignition (A {} s, B {} s), B later by {} s, "
      "{} B s per A s, {} B m per A m along x\n",
      q.experiment_a, q.experiment_b, Fixed(c.ignition_a_s, 1), Fixed(c.ignition_b_s, 1), Fixed(q.time_shift_s, 1),
      fmt::format("{:g}", c.time_scale), fmt::format("{:g}", c.length_scale));
  out << fmt::format("  {:<14} {:<12} {:>10} {:>10} {:>10} {:>10} {:>9} {:>9} {:>10} {:>6}\n", "ID", "QUANTITY",
                     "PEAK_A", "T_PEAK_A", "PEAK_B", "T_PEAK_B", "REL_DIFF", "SHIFT_S", "RMS", "N");
  for (const auto& x : c.comparisons) {
    out << fmt::format("  {:<14} {:<12} {:>10} {:>10} {:>10} {:>10} {:>9} {:>9} {:>10} {:>6}\n", x.id,
                       x.quantity + " " + x.unit, Fixed(x.peak_a, 2), Fixed(x.peak_a_time_s, 1), Fixed(x.peak_b, 2),
                       Fixed(x.peak_b_time_s, 1),
                       x.relative_difference ? fmt::format("{:+.1f}%", 100 * *x.relative_difference) : "-",
                       fmt::format("{:+.1f}", x.peak_time_shift_s), Fixed(x.rms_difference, 2), x.samples);
  }
  for (const auto& s : c.summary) {
    out << fmt::format(
        "summary {} [{}]: {} comparisons; peaks of the {} that rise 5 % of the largest or more: mean relative "
        "difference {:+.1f} %, RMS {:.1f} %; mean peak time shift {:+.1f} s; mean RMS difference {} {}\n",
        s.quantity, s.unit, s.comparisons, s.with_rise, 100 * s.mean_relative_difference,
        100 * s.rms_relative_difference, s.mean_time_shift_s, Fixed(s.mean_rms_difference, 2), s.unit);
  }
}

}  // namespace ts::cli
