#include "science_output.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "json_text.h"
#include "json_values.h"
#include "text_format.h"
#include "ts/json.h"
#include "ts/text_pad.h"

namespace ts::cli {

using core::Field;

namespace {

// `doc` with "live": {"until_s", "rows"} added when the answer was computed on a live experiment.
Json WithLive(Json doc, const std::optional<LiveExtent>& live) {
  if (live) doc["live"] = {{"until_s", live->until_s}, {"rows", live->rows}, {"reaches_s", live->reaches_s}};
  return doc;
}

// The readable outputs' last line on a live experiment.
void LiveLine(const std::optional<LiveExtent>& live, std::ostream& out) {
  if (!live) return;
  out << "live: on the data up to t = " << Fixed(live->until_s, 1) << " s (" << live->rows << " rows so far)\n";
  if (live->reaches_s > live->until_s) {
    // A growing fire: the last data held constant under-states what is still to come.
    out << "warning: the question reaches t = " << Fixed(live->reaches_s, 1)
        << " s, past the data: from t = " << Fixed(live->until_s, 1)
        << " s on the last readings are held, which in a growing fire is on the unsafe side\n";
  }
}

}  // namespace

void PrintProbe(const ProbeQuestion& q, const ProbeAnswer& answer, bool json, std::ostream& out) {
  const core::PointValues& values = answer.values;
  auto source = [&](std::size_t f) { return f < answer.sources.size() ? answer.sources[f] : std::string(); };
  if (json) {
    Json units = Json::object(), sources = Json::object(), points = Json::array();
    for (std::size_t f = 0; f < q.fields.size(); ++f) {
      units[core::FieldName(q.fields[f])] = core::FieldUnit(q.fields[f]);
      sources[core::FieldName(q.fields[f])] = source(f);
    }
    for (std::size_t p = 0; p < q.points.size(); ++p) {
      Json point = {{"x_m", q.points[p].x}, {"y_m", q.points[p].y}, {"z_m", q.points[p].z}};
      for (std::size_t f = 0; f < q.fields.size(); ++f) point[core::FieldName(q.fields[f])] = values[f][p];
      points.push_back(std::move(point));
    }
    out << JsonText(WithLive({{"experiment", q.experiment},
                              {"t_s", q.t_s},
                              {"units", std::move(units)},
                              {"sources", std::move(sources)},
                              {"points", std::move(points)}},
                             answer.live))
        << "\n";
    return;
  }
  out << q.experiment << " at t = " << Fixed(q.t_s, 1) << " s\n";
  out << fmt::format("{:>10} {:>8} {:>8}", "X_M", "Y_M", "Z_M");
  for (Field f : q.fields)
    out << " " << PadLeft(std::string(core::FieldName(f)) + " [" + std::string(core::FieldUnit(f)) + "]", 18);
  out << "\n";
  for (std::size_t p = 0; p < q.points.size(); ++p) {
    out << fmt::format("{:>10.2f} {:>8.2f} {:>8.2f}", q.points[p].x, q.points[p].y, q.points[p].z);
    for (std::size_t f = 0; f < q.fields.size(); ++f) out << fmt::format(" {:>18.4f}", values[f][p]);
    out << "\n";
  }
  out << "sources:";
  for (std::size_t f = 0; f < q.fields.size(); ++f) out << " " << core::FieldName(q.fields[f]) << " " << source(f) << ";";
  out << "\n";
  LiveLine(answer.live, out);
}

void PrintVisibility(const VisibilityQuestion& q, const core::VisibilityAnswer& v,
                     const std::optional<LiveExtent>& live, bool json, std::ostream& out) {
  const core::RayResult& r = v.ray;
  if (json) {
    out << JsonText(WithLive({{"experiment", q.experiment},
                              {"t_s", q.t_s},
                              {"from", PointJson(q.from)},
                              {"distance_m", r.distance_m},
                              {"reason", core::RayEndName(r.reason)},
                              {"end", PointJson(r.end)},
                              {"optical_depth", r.optical_depth},
                              {"full_scale", v.scaled_to_full},
                              {"integrator", q.options.fixed_step_m > 0 ? "fixed-step" : "exact"}},
                             live))
        << "\n";
    return;
  }
  out << "visibility " << Fixed(r.distance_m, 2) << " m" << (v.scaled_to_full ? " (full scale)" : "") << ", ended by "
      << core::RayEndName(r.reason) << " at (" << Fixed(r.end.x, 2) << ", " << Fixed(r.end.y, 2) << ", "
      << Fixed(r.end.z, 2) << "), optical depth " << Fixed(r.optical_depth, 4) << "\n";
  LiveLine(live, out);
}

void PrintDose(const DoseQuestion& q, const core::DoseAnswer& answer, const std::optional<LiveExtent>& live, bool json,
               std::ostream& out) {
  const core::RouteDose& d = answer.dose;
  auto crossing = [](const std::optional<core::DoseCrossing>& c) {
    return c ? std::optional<double>(c->time_s) : std::nullopt;
  };
  if (json) {
    Json band;  // null without a band
    if (answer.band) {
      const core::DoseBand& b = *answer.band;
      band = {{"sigmas", b.sigmas},
              {"fed_low", b.low.fed()},
              {"fed_expected", d.total.fed()},
              {"fed_high", b.high.fed()},
              {"earliest_t_fed_0_3_s", OrNull(crossing(b.earliest_fed_0_3))},
              {"earliest_t_fed_1_s", OrNull(crossing(b.earliest_fed_1))},
              {"latest_t_fed_0_3_s", OrNull(crossing(b.latest_fed_0_3))},
              {"latest_t_fed_1_s", OrNull(crossing(b.latest_fed_1))}};
    }
    Json steps = Json::array();
    for (const auto& s : d.steps) {
      const auto& c = s.conditions;
      steps.push_back({{"t_s", s.at.time_s},
                       {"x_m", s.at.position.x},
                       {"y_m", s.at.position.y},
                       {"z_m", s.at.position.z},
                       {"temperature_c", c.temperature_c},
                       {"o2_pct", c.o2_pct},
                       {"co_ppm", c.co_ppm},
                       {"co2_pct", c.co2_pct},
                       {"optical_density_per_m", c.optical_density_per_m},
                       {"visibility_m", c.visibility_m},
                       {"fed_gas", s.dose.gas},
                       {"fed_co2", s.dose.co2},
                       {"fed_heat", s.dose.heat},
                       {"fed", s.dose.fed()}});
    }
    out << JsonText(WithLive({{"experiment", q.experiment},
                              {"fed", d.total.fed()},
                              {"fed_gas", d.total.gas},
                              {"fed_co2", d.total.co2},
                              {"fed_heat", d.total.heat},
                              {"governing", core::DoseFactorName(d.total.governing())},
                              {"t_fed_0_3_s", OrNull(crossing(d.fed_0_3))},
                              {"t_fed_1_s", OrNull(crossing(d.fed_1))},
                              {"mode", core::ChoiceName(core::kDoseModeNames, q.dose.mode)},
                              {"full_scale_time", answer.full_scale_time},
                              {"band", std::move(band)},
                              {"steps", std::move(steps)}},
                             live))
        << "\n";
    return;
  }
  out << q.experiment << ": FED " << Fixed(d.total.fed(), 4) << " (gas " << Fixed(d.total.gas, 4) << ", co2 "
      << Fixed(d.total.co2, 4) << ", heat " << Fixed(d.total.heat, 4) << "), governed by "
      << core::DoseFactorName(d.total.governing()) << "; mode " << core::ChoiceName(core::kDoseModeNames, q.dose.mode)
      << (answer.full_scale_time ? "" : ", full-scale time") << "\n";
  auto level = [&](const char* name, const std::optional<core::DoseCrossing>& c) {
    out << "  FED " << name << ": ";
    if (c)
      out << "t = " << Fixed(c->time_s, 1) << " s at (" << Fixed(c->position.x, 1) << ", " << Fixed(c->position.y, 1)
          << ", " << Fixed(c->position.z, 1) << ")\n";
    else
      out << "not reached\n";
  };
  level("0.3", d.fed_0_3);
  level("1.0", d.fed_1);
  if (answer.band) {
    const core::DoseBand& b = *answer.band;
    auto when = [](const std::optional<core::DoseCrossing>& c) {
      return c ? "t = " + Fixed(c->time_s, 1) + " s" : std::string("not reached");
    };
    out << "  band (inputs moved by " << Fixed(b.sigmas, 1) << " error estimate" << (b.sigmas == 1 ? "" : "s")
        << "): FED low " << Fixed(b.low.fed(), 4) << ", expected " << Fixed(d.total.fed(), 4) << ", high "
        << Fixed(b.high.fed(), 4) << "\n";
    out << "  earliest FED 0.3: " << when(b.earliest_fed_0_3) << "; earliest FED 1.0: " << when(b.earliest_fed_1)
        << "\n";
  }
  out << fmt::format("  {:>9} {:>8} {:>6} {:>6} {:>8} {:>6} {:>8} {:>6} {:>8} {:>8}\n", "T_S", "X_M", "Y_M", "Z_M",
                     "TEMP_C", "O2_%", "CO_PPM", "CO2_%", "VIS_M", "FED");
  // A readable table: about 25 rows spread over the walk, and the last step (--json has every step).
  const std::size_t every = std::max<std::size_t>(1, d.steps.size() / 25);
  for (std::size_t i = 0; i < d.steps.size(); ++i) {
    if (i % every != 0 && i + 1 != d.steps.size()) continue;
    const auto& s = d.steps[i];
    const auto& c = s.conditions;
    out << fmt::format("  {:>9.1f} {:>8.2f} {:>6.2f} {:>6.2f} {:>8.1f} {:>6.2f} {:>8.1f} {:>6.2f} {:>8.2f} {:>8.4f}\n",
                       s.at.time_s, s.at.position.x, s.at.position.y, s.at.position.z, c.temperature_c, c.o2_pct,
                       c.co_ppm, c.co2_pct, c.visibility_m, s.dose.fed());
  }
  LiveLine(live, out);
}

void PrintSweep(const SweepQuestion& q, const core::SweepAnswer& sweep, const std::optional<LiveExtent>& live,
                bool json, std::ostream& out) {
  const std::string_view mode = core::ChoiceName(core::kDoseModeNames, q.walk.dose.mode);
  if (json) {
    Json departures = Json::array();
    for (const auto& d : sweep.departures) {
      departures.push_back({{"start_s", d.start_s},
                            {"t_fed_0_3_s", OrNull(d.t_fed_0_3_s)},
                            {"t_fed_1_s", OrNull(d.t_fed_1_s)},
                            {"earliest_t_fed_0_3_s", OrNull(d.earliest_t_fed_0_3_s)},
                            {"earliest_t_fed_1_s", OrNull(d.earliest_t_fed_1_s)},
                            {"latest_safe_start_s", OrNull(sweep.latest_safe_start_s)}});
    }
    out << JsonText(WithLive({{"experiment", q.walk.experiment},
                              {"mode", mode},
                              {"full_scale_time", sweep.full_scale_time},
                              {"latest_safe_start_s", OrNull(sweep.latest_safe_start_s)},
                              {"band", sweep.band},
                              {"latest_safe_start_high_s", OrNull(sweep.latest_safe_start_high_s)},
                              {"departures", std::move(departures)}},
                             live))
        << "\n";
    return;
  }
  out << q.walk.experiment << ": latest safe departure "
      << (sweep.latest_safe_start_s ? "t = " + Fixed(*sweep.latest_safe_start_s, 1) + " s" : std::string("none"))
      << " (FED stays below 0.3; mode " << mode << ")\n";
  if (sweep.band)
    out << "  with every input at its error estimate's unsafe side: latest safe departure "
        << (sweep.latest_safe_start_high_s ? "t = " + Fixed(*sweep.latest_safe_start_high_s, 1) + " s"
                                           : std::string("none"))
        << "\n";
  out << fmt::format("  {:>10} {:>14} {:>14} {:>16} {:>16}\n", "START_S", "T_FED_0_3_S", "T_FED_1_S",
                     "EARLIEST_0_3_S", "EARLIEST_1_S");
  auto cell = [](const std::optional<double>& v) { return v ? Fixed(*v, 1) : std::string("-"); };
  for (const auto& d : sweep.departures) {
    out << fmt::format("  {:>10.1f} {:>14} {:>14} {:>16} {:>16}\n", d.start_s, cell(d.t_fed_0_3_s),
                       cell(d.t_fed_1_s), cell(d.earliest_t_fed_0_3_s), cell(d.earliest_t_fed_1_s));
  }
  LiveLine(live, out);
}

void PrintSeries(const SeriesQuestion& q, const core::Sensor& s, bool json, std::ostream& out) {
  const std::size_t missing = static_cast<std::size_t>(
      std::count_if(s.series.values.begin(), s.series.values.end(), [](float v) { return std::isnan(v); }));
  if (json) {
    out << JsonText({{"experiment", q.experiment},
                     {"id", s.id},
                     {"kind", core::KindName(s.kind)},
                     {"quantity", core::QuantityName(s.quantity)},
                     {"unit", core::UnitOf(s.quantity)},
                     {"position_m", PointJson(s.position)},
                     {"times_s", s.series.times_s},
                     {"values", s.series.values}})  // a missing sample (NaN) is null
        << "\n";
    return;
  }
  out << q.experiment << " " << s.id << ": " << core::KindName(s.kind) << ", " << core::QuantityName(s.quantity) << " ["
      << core::UnitOf(s.quantity) << "] at (" << Fixed(s.position.x, 2) << ", " << Fixed(s.position.y, 2) << ", "
      << Fixed(s.position.z, 2) << "), " << s.series.values.size() << " samples (" << missing << " missing)\n";
  out << fmt::format("  {:>10} {:>14}\n", "T_S", "VALUE");
  for (std::size_t i = 0; i < s.series.times_s.size() && i < s.series.values.size(); ++i) {
    out << fmt::format("  {:>10.2f} {:>14}\n", s.series.times_s[i], Fixed(s.series.values[i], 4));
  }
}

}  // namespace ts::cli
