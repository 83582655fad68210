#include "science_output.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "json_writer.h"
#include "text_format.h"

namespace ts::cli {
namespace {

using core::Field;
using core::Vec3;

void Point(JsonWriter& w, const Vec3& p) { w.BeginArray().Number(p.x).Number(p.y).Number(p.z).EndArray(); }
void OptionalNumber(JsonWriter& w, const std::optional<double>& v) { v ? w.Number(*v) : w.Null(); }

}  // namespace

void PrintProbe(const ProbeQuestion& q, const ProbeAnswer& answer, bool json, std::ostream& out) {
  const core::PointValues& values = answer.values;
  auto source = [&](std::size_t f) { return f < answer.sources.size() ? answer.sources[f] : std::string(); };
  if (json) {
    JsonWriter w;
    w.BeginObject().Key("experiment").String(q.experiment).Key("t_s").Number(q.t_s);
    w.Key("units").BeginObject();
    for (Field f : q.fields) w.Key(core::FieldName(f)).String(core::FieldUnit(f));
    w.EndObject().Key("sources").BeginObject();
    for (std::size_t f = 0; f < q.fields.size(); ++f) w.Key(core::FieldName(q.fields[f])).String(source(f));
    w.EndObject().Key("points").BeginArray();
    for (std::size_t p = 0; p < q.points.size(); ++p) {
      w.BeginObject()
          .Key("x_m")
          .Number(q.points[p].x)
          .Key("y_m")
          .Number(q.points[p].y)
          .Key("z_m")
          .Number(q.points[p].z);
      for (std::size_t f = 0; f < q.fields.size(); ++f) w.Key(core::FieldName(q.fields[f])).Number(values[f][p]);
      w.EndObject();
    }
    w.EndArray().EndObject();
    out << w.str() << "\n";
    return;
  }
  out << q.experiment << " at t = " << Fixed(q.t_s, 1) << " s\n";
  char cell[64];
  std::snprintf(cell, sizeof cell, "%10s %8s %8s", "X_M", "Y_M", "Z_M");
  out << cell;
  for (Field f : q.fields) {
    const std::string head = std::string(core::FieldName(f)) + " [" + std::string(core::FieldUnit(f)) + "]";
    std::snprintf(cell, sizeof cell, " %18s", head.c_str());
    out << cell;
  }
  out << "\n";
  for (std::size_t p = 0; p < q.points.size(); ++p) {
    std::snprintf(cell, sizeof cell, "%10.2f %8.2f %8.2f", q.points[p].x, q.points[p].y, q.points[p].z);
    out << cell;
    for (std::size_t f = 0; f < q.fields.size(); ++f) {
      std::snprintf(cell, sizeof cell, " %18.4f", values[f][p]);
      out << cell;
    }
    out << "\n";
  }
  out << "sources:";
  for (std::size_t f = 0; f < q.fields.size(); ++f) out << " " << core::FieldName(q.fields[f]) << " " << source(f) << ";";
  out << "\n";
}

void PrintVisibility(const VisibilityQuestion& q, const core::VisibilityAnswer& v, bool json, std::ostream& out) {
  const core::RayResult& r = v.ray;
  if (json) {
    JsonWriter w;
    w.BeginObject().Key("experiment").String(q.experiment).Key("t_s").Number(q.t_s);
    w.Key("from").Call([&](JsonWriter& j) { Point(j, q.from); });
    w.Key("distance_m").Number(r.distance_m).Key("reason").String(core::RayEndName(r.reason));
    w.Key("end").Call([&](JsonWriter& j) { Point(j, r.end); });
    w.Key("optical_depth").Number(r.optical_depth).Key("full_scale").Bool(v.scaled_to_full);
    w.Key("integrator").String(q.options.fixed_step_m > 0 ? "fixed-step" : "exact").EndObject();
    out << w.str() << "\n";
    return;
  }
  out << "visibility " << Fixed(r.distance_m, 2) << " m" << (v.scaled_to_full ? " (full scale)" : "") << ", ended by "
      << core::RayEndName(r.reason) << " at (" << Fixed(r.end.x, 2) << ", " << Fixed(r.end.y, 2) << ", "
      << Fixed(r.end.z, 2) << "), optical depth " << Fixed(r.optical_depth, 4) << "\n";
}

void PrintDose(const DoseQuestion& q, const core::DoseAnswer& answer, bool json, std::ostream& out) {
  const core::RouteDose& d = answer.dose;
  auto crossing = [](const std::optional<core::DoseCrossing>& c) {
    return c ? std::optional<double>(c->time_s) : std::nullopt;
  };
  if (json) {
    JsonWriter w;
    w.BeginObject().Key("experiment").String(q.experiment);
    w.Key("fed").Number(d.total.fed()).Key("fed_gas").Number(d.total.gas).Key("fed_co2").Number(d.total.co2);
    w.Key("fed_heat").Number(d.total.heat).Key("governing").String(core::DoseFactorName(d.total.governing()));
    w.Key("t_fed_0_3_s").Call([&](JsonWriter& j) { OptionalNumber(j, crossing(d.fed_0_3)); });
    w.Key("t_fed_1_s").Call([&](JsonWriter& j) { OptionalNumber(j, crossing(d.fed_1)); });
    w.Key("mode").String(ModeName(q.dose.mode)).Key("full_scale_time").Bool(answer.full_scale_time);
    w.Key("band");
    if (answer.band) {
      const core::DoseBand& b = *answer.band;
      w.BeginObject().Key("sigmas").Number(b.sigmas).Key("fed_low").Number(b.low.fed());
      w.Key("fed_expected").Number(d.total.fed()).Key("fed_high").Number(b.high.fed());
      w.Key("earliest_t_fed_0_3_s").Call([&](JsonWriter& j) { OptionalNumber(j, crossing(b.earliest_fed_0_3)); });
      w.Key("earliest_t_fed_1_s").Call([&](JsonWriter& j) { OptionalNumber(j, crossing(b.earliest_fed_1)); });
      w.Key("latest_t_fed_0_3_s").Call([&](JsonWriter& j) { OptionalNumber(j, crossing(b.latest_fed_0_3)); });
      w.Key("latest_t_fed_1_s").Call([&](JsonWriter& j) { OptionalNumber(j, crossing(b.latest_fed_1)); });
      w.EndObject();
    } else {
      w.Null();
    }
    w.Key("steps").BeginArray();
    for (const auto& s : d.steps) {
      const auto& c = s.conditions;
      w.BeginObject().Key("t_s").Number(s.at.time_s).Key("x_m").Number(s.at.position.x);
      w.Key("y_m").Number(s.at.position.y).Key("z_m").Number(s.at.position.z);
      w.Key("temperature_c").Number(c.temperature_c).Key("o2_pct").Number(c.o2_pct).Key("co_ppm").Number(c.co_ppm);
      w.Key("co2_pct").Number(c.co2_pct).Key("optical_density_per_m").Number(c.optical_density_per_m);
      w.Key("visibility_m").Number(c.visibility_m).Key("fed_gas").Number(s.dose.gas).Key("fed_co2").Number(s.dose.co2);
      w.Key("fed_heat").Number(s.dose.heat).Key("fed").Number(s.dose.fed()).EndObject();
    }
    w.EndArray().EndObject();
    out << w.str() << "\n";
    return;
  }
  out << q.experiment << ": FED " << Fixed(d.total.fed(), 4) << " (gas " << Fixed(d.total.gas, 4) << ", co2 "
      << Fixed(d.total.co2, 4) << ", heat " << Fixed(d.total.heat, 4) << "), governed by "
      << core::DoseFactorName(d.total.governing()) << "; mode " << ModeName(q.dose.mode)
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
  char row[256];
  std::snprintf(row, sizeof row, "  %9s %8s %6s %6s %8s %6s %8s %6s %8s %8s\n", "T_S", "X_M", "Y_M", "Z_M", "TEMP_C",
                "O2_%", "CO_PPM", "CO2_%", "VIS_M", "FED");
  out << row;
  // A readable table: about 25 rows spread over the walk, and the last step (--json has every step).
  const std::size_t every = std::max<std::size_t>(1, d.steps.size() / 25);
  for (std::size_t i = 0; i < d.steps.size(); ++i) {
    if (i % every != 0 && i + 1 != d.steps.size()) continue;
    const auto& s = d.steps[i];
    const auto& c = s.conditions;
    std::snprintf(row, sizeof row, "  %9.1f %8.2f %6.2f %6.2f %8.1f %6.2f %8.1f %6.2f %8.2f %8.4f\n", s.at.time_s,
                  s.at.position.x, s.at.position.y, s.at.position.z, c.temperature_c, c.o2_pct, c.co_ppm, c.co2_pct,
                  c.visibility_m, s.dose.fed());
    out << row;
  }
}

void PrintSweep(const SweepQuestion& q, const core::SweepAnswer& sweep, bool json, std::ostream& out) {
  const std::string_view mode = ModeName(q.walk.dose.mode);
  if (json) {
    JsonWriter w;
    w.BeginObject().Key("experiment").String(q.walk.experiment).Key("mode").String(mode);
    w.Key("full_scale_time").Bool(sweep.full_scale_time);
    w.Key("latest_safe_start_s").Call([&](JsonWriter& j) { OptionalNumber(j, sweep.latest_safe_start_s); });
    w.Key("band").Bool(sweep.band);
    w.Key("latest_safe_start_high_s").Call([&](JsonWriter& j) { OptionalNumber(j, sweep.latest_safe_start_high_s); });
    w.Key("departures").BeginArray();
    for (const auto& d : sweep.departures) {
      w.BeginObject().Key("start_s").Number(d.start_s);
      w.Key("t_fed_0_3_s").Call([&](JsonWriter& j) { OptionalNumber(j, d.t_fed_0_3_s); });
      w.Key("t_fed_1_s").Call([&](JsonWriter& j) { OptionalNumber(j, d.t_fed_1_s); });
      w.Key("earliest_t_fed_0_3_s").Call([&](JsonWriter& j) { OptionalNumber(j, d.earliest_t_fed_0_3_s); });
      w.Key("earliest_t_fed_1_s").Call([&](JsonWriter& j) { OptionalNumber(j, d.earliest_t_fed_1_s); });
      w.Key("latest_safe_start_s").Call([&](JsonWriter& j) { OptionalNumber(j, sweep.latest_safe_start_s); });
      w.EndObject();
    }
    w.EndArray().EndObject();
    out << w.str() << "\n";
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
  char row[160];
  std::snprintf(row, sizeof row, "  %10s %14s %14s %16s %16s\n", "START_S", "T_FED_0_3_S", "T_FED_1_S",
                "EARLIEST_0_3_S", "EARLIEST_1_S");
  out << row;
  auto cell = [](const std::optional<double>& v) { return v ? Fixed(*v, 1) : std::string("-"); };
  for (const auto& d : sweep.departures) {
    std::snprintf(row, sizeof row, "  %10.1f %14s %14s %16s %16s\n", d.start_s, cell(d.t_fed_0_3_s).c_str(),
                  cell(d.t_fed_1_s).c_str(), cell(d.earliest_t_fed_0_3_s).c_str(), cell(d.earliest_t_fed_1_s).c_str());
    out << row;
  }
}

void PrintSeries(const SeriesQuestion& q, const core::Sensor& s, bool json, std::ostream& out) {
  const std::size_t missing = static_cast<std::size_t>(
      std::count_if(s.series.values.begin(), s.series.values.end(), [](float v) { return std::isnan(v); }));
  if (json) {
    JsonWriter w;
    w.BeginObject().Key("experiment").String(q.experiment).Key("id").String(s.id);
    w.Key("kind").String(core::KindName(s.kind)).Key("quantity").String(core::QuantityName(s.quantity));
    w.Key("unit").String(core::UnitOf(s.quantity));
    w.Key("position_m").Call([&](JsonWriter& j) { Point(j, s.position); });
    w.Key("times_s").BeginArray();
    for (double t : s.series.times_s) w.Number(t);
    w.EndArray().Key("values").BeginArray();
    for (float v : s.series.values) w.Number(v);  // a missing sample is null
    w.EndArray().EndObject();
    out << w.str() << "\n";
    return;
  }
  out << q.experiment << " " << s.id << ": " << core::KindName(s.kind) << ", " << core::QuantityName(s.quantity) << " ["
      << core::UnitOf(s.quantity) << "] at (" << Fixed(s.position.x, 2) << ", " << Fixed(s.position.y, 2) << ", "
      << Fixed(s.position.z, 2) << "), " << s.series.values.size() << " samples (" << missing << " missing)\n";
  char row[96];
  std::snprintf(row, sizeof row, "  %10s %14s\n", "T_S", "VALUE");
  out << row;
  for (std::size_t i = 0; i < s.series.times_s.size() && i < s.series.values.size(); ++i) {
    std::snprintf(row, sizeof row, "  %10.2f %14s\n", s.series.times_s[i], Fixed(s.series.values[i], 4).c_str());
    out << row;
  }
}

}  // namespace ts::cli
