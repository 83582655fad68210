#include "science_commands.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "json_writer.h"
#include "ts/core/field_model.h"
#include "ts/core/queries.h"
#include "ts/import/route.h"

namespace ts::cli {
namespace {

using core::Field;
using core::Vec3;

const std::string* Option(const Arguments& a, const std::string& name) {
  auto it = a.options.find(name);
  return it == a.options.end() ? nullptr : &it->second;
}

Result<double> Number(const std::string& flag, std::string_view text) {
  double v = 0;
  while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
  while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
  auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size() || !std::isfinite(v))
    return Status::InvalidArgument("--" + flag + ": '" + std::string(text) + "' is not a number");
  return v;
}

Result<double> RequiredNumber(const Arguments& a, const std::string& name) {
  const std::string* v = Option(a, name);
  if (!v) return Status::InvalidArgument("--" + name + " is required");
  return Number(name, *v);
}

Result<Vec3> ParseVec3(const std::string& flag, std::string_view text) {
  double c[3];
  for (int i = 0; i < 3; ++i) {
    const auto comma = text.find(',');
    if ((i < 2) != (comma != std::string_view::npos))
      return Status::InvalidArgument("--" + flag + ": expected x,y,z, got '" + std::string(text) + "'");
    auto v = Number(flag, text.substr(0, comma));
    if (!v.ok()) return v.status();
    c[i] = *v;
    text = i < 2 ? text.substr(comma + 1) : std::string_view();
  }
  return Vec3{c[0], c[1], c[2]};
}

Result<Vec3> RequiredVec3(const Arguments& a, const std::string& name) {
  const std::string* v = Option(a, name);
  if (!v) return Status::InvalidArgument("--" + name + " is required");
  return ParseVec3(name, *v);
}

Result<core::FieldModel> Model(const Arguments& a, const core::Experiment& e) {
  core::FieldModelOptions options;
  if (const std::string* m = Option(a, "method")) {
    auto method = core::ParseInterpolationMethod(*m);
    if (!method.ok()) return method.status();
    options.method = *method;
  }
  return core::FieldModel::Create(e, options);
}

std::string Fixed(double v, int decimals) {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

void Point(JsonWriter& w, const Vec3& p) { w.BeginArray().Number(p.x).Number(p.y).Number(p.z).EndArray(); }
void OptionalNumber(JsonWriter& w, const std::optional<double>& v) { v ? w.Number(*v) : w.Null(); }

// ---- probe
Status Probe(const Arguments& a, const core::Experiment& e, std::ostream& out) {
  auto t = RequiredNumber(a, "t");
  if (!t.ok()) return t.status();
  const std::string* at = Option(a, "at");
  if (!at) return Status::InvalidArgument("--at is required");
  std::vector<Vec3> points;
  for (std::size_t start = 0; start <= at->size();) {
    const std::size_t end = std::min(at->find(';', start), at->size());
    auto p = ParseVec3("at", std::string_view(*at).substr(start, end - start));
    if (!p.ok()) return p.status();
    if (!e.info.tunnel.Contains(*p, 1e-6))
      return Status::InvalidArgument("--at: point " + std::to_string(points.size() + 1) + " is outside the tunnel");
    points.push_back(*p);
    start = end + 1;
  }
  std::vector<Field> fields;
  const std::string names = Option(a, "fields") ? *Option(a, "fields") : "temperature";
  for (std::size_t start = 0; start <= names.size();) {
    const std::size_t end = std::min(names.find(',', start), names.size());
    auto f = core::ParseField(std::string_view(names).substr(start, end - start));
    if (!f.ok()) return Status::InvalidArgument("--fields: " + f.status().message());
    fields.push_back(*f);
    start = end + 1;
  }
  auto model = Model(a, e);
  if (!model.ok()) return model.status();
  auto values = model->At(*t, fields, points);
  if (!values.ok()) return values.status();
  if (a.flags.count("json")) {
    JsonWriter w;
    w.BeginObject().Key("experiment").String(e.info.name).Key("t_s").Number(*t);
    w.Key("units").BeginObject();
    for (Field f : fields) w.Key(core::FieldName(f)).String(core::FieldUnit(f));
    w.EndObject().Key("points").BeginArray();
    for (std::size_t p = 0; p < points.size(); ++p) {
      w.BeginObject().Key("x_m").Number(points[p].x).Key("y_m").Number(points[p].y).Key("z_m").Number(points[p].z);
      for (std::size_t f = 0; f < fields.size(); ++f) w.Key(core::FieldName(fields[f])).Number((*values)[f][p]);
      w.EndObject();
    }
    w.EndArray().EndObject();
    out << w.str() << "\n";
    return Status::Ok();
  }
  out << e.info.name << " at t = " << Fixed(*t, 1) << " s\n";
  char cell[64];
  std::snprintf(cell, sizeof cell, "%10s %8s %8s", "X_M", "Y_M", "Z_M");
  out << cell;
  for (Field f : fields) {
    std::snprintf(cell, sizeof cell, " %18s", (std::string(core::FieldName(f)) + " [" + std::string(core::FieldUnit(f)) + "]").c_str());
    out << cell;
  }
  out << "\n";
  for (std::size_t p = 0; p < points.size(); ++p) {
    std::snprintf(cell, sizeof cell, "%10.2f %8.2f %8.2f", points[p].x, points[p].y, points[p].z);
    out << cell;
    for (std::size_t f = 0; f < fields.size(); ++f) {
      std::snprintf(cell, sizeof cell, " %18.4f", (*values)[f][p]);
      out << cell;
    }
    out << "\n";
  }
  return Status::Ok();
}

// ---- visibility
Status Visibility(const Arguments& a, const core::Experiment& e, std::ostream& out) {
  auto t = RequiredNumber(a, "t");
  if (!t.ok()) return t.status();
  auto from = RequiredVec3(a, "from");
  if (!from.ok()) return from.status();
  auto dir = RequiredVec3(a, "dir");
  if (!dir.ok()) return dir.status();
  core::VisibilityOptions options;
  if (const std::string* s = Option(a, "step")) {
    auto step = Number("step", *s);
    if (!step.ok()) return step.status();
    if (!(*step > 0)) return Status::InvalidArgument("--step: must be positive");
    options.fixed_step_m = *step;
  }
  auto model = Model(a, e);
  if (!model.ok()) return model.status();
  auto v = core::QueryVisibility(*model, *t, *from, *dir, options);
  if (!v.ok()) return v.status();
  const core::RayResult& r = v->ray;
  if (a.flags.count("json")) {
    JsonWriter w;
    w.BeginObject().Key("experiment").String(e.info.name).Key("t_s").Number(*t);
    w.Key("from").Call([&](JsonWriter& j) { Point(j, *from); });
    w.Key("distance_m").Number(r.distance_m).Key("reason").String(core::RayEndName(r.reason));
    w.Key("end").Call([&](JsonWriter& j) { Point(j, r.end); });
    w.Key("optical_depth").Number(r.optical_depth).Key("full_scale").Bool(v->scaled_to_full);
    w.Key("integrator").String(options.fixed_step_m > 0 ? "fixed-step" : "exact").EndObject();
    out << w.str() << "\n";
    return Status::Ok();
  }
  out << "visibility " << Fixed(r.distance_m, 2) << " m" << (v->scaled_to_full ? " (full scale)" : "") << ", ended by "
      << core::RayEndName(r.reason) << " at (" << Fixed(r.end.x, 2) << ", " << Fixed(r.end.y, 2) << ", "
      << Fixed(r.end.z, 2) << "), optical depth " << Fixed(r.optical_depth, 4) << "\n";
  return Status::Ok();
}

// ---- dose and sweep
Result<core::DoseQuery> DoseQueryFrom(const Arguments& a, const core::Experiment& e) {
  core::DoseQuery q;
  const std::string* route = Option(a, "route");
  if (Option(a, "at") && a.command == "dose") {
    // A person standing at one point over a time range: a route of two timed waypoints.
    if (route || Option(a, "speed")) return Status::InvalidArgument("--at excludes --route and --speed");
    auto at = RequiredVec3(a, "at");
    if (!at.ok()) return at.status();
    auto from = RequiredNumber(a, "from");
    if (!from.ok()) return from.status();
    auto to = RequiredNumber(a, "to");
    if (!to.ok()) return to.status();
    if (*to < *from) return Status::InvalidArgument("--to: must not be before --from");
    q.route = {{*at, *from}, {*at, *to}};
  } else {
    if (!route) return Status::InvalidArgument("--route FILE (or --at x,y,z --from T0 --to T1) is required");
    auto waypoints = import::ReadRoute(*route);
    if (!waypoints.ok()) return waypoints.status();
    q.route = std::move(*waypoints);
  }
  if (const std::string* s = Option(a, "speed")) {
    auto speed = Number("speed", *s);
    if (!speed.ok()) return speed.status();
    q.speed_m_s = *speed;
  }
  q.start_time_s = 0;
  for (const auto& s : e.sensors)
    if (!s.series.times_s.empty()) q.start_time_s = std::min(q.start_time_s, s.series.times_s.front());
  if (const std::string* s = Option(a, "start")) {
    auto start = Number("start", *s);
    if (!start.ok()) return start.status();
    q.start_time_s = *start;
  }
  if (const std::string* m = Option(a, "mode")) {
    if (*m == "seed") q.dose.mode = core::DoseMode::kSeed;
    else if (*m == "fds") q.dose.mode = core::DoseMode::kFds;
    else return Status::InvalidArgument("--mode: '" + *m + "' is not seed or fds");
  }
  if (const std::string* m = Option(a, "activity")) {
    if (*m == "rest") q.dose.activity = core::Activity::kRest;
    else if (*m == "light") q.dose.activity = core::Activity::kLight;
    else if (*m == "heavy") q.dose.activity = core::Activity::kHeavy;
    else return Status::InvalidArgument("--activity: '" + *m + "' is not rest, light or heavy");
  }
  if (const std::string* m = Option(a, "rule")) {
    if (*m == "trapezoid") q.rule = core::DoseRule::kTrapezoid;
    else if (*m == "seed-samples") q.rule = core::DoseRule::kSeedSamples;
    else return Status::InvalidArgument("--rule: '" + *m + "' is not trapezoid or seed-samples");
  }
  return q;
}

std::string_view ModeName(core::DoseMode m) { return m == core::DoseMode::kFds ? "fds" : "seed"; }

Status Dose(const Arguments& a, const core::Experiment& e, std::ostream& out) {
  auto q = DoseQueryFrom(a, e);
  if (!q.ok()) return q.status();
  auto model = Model(a, e);
  if (!model.ok()) return model.status();
  auto answer = core::QueryRouteDose(*model, *q);
  if (!answer.ok()) return answer.status();
  const core::RouteDose& d = answer->dose;
  auto crossing = [](const std::optional<core::DoseCrossing>& c) {
    return c ? std::optional<double>(c->time_s) : std::nullopt;
  };
  if (a.flags.count("json")) {
    JsonWriter w;
    w.BeginObject().Key("experiment").String(e.info.name);
    w.Key("fed").Number(d.total.fed()).Key("fed_gas").Number(d.total.gas).Key("fed_co2").Number(d.total.co2);
    w.Key("fed_heat").Number(d.total.heat).Key("governing").String(core::DoseFactorName(d.total.governing()));
    w.Key("t_fed_0_3_s").Call([&](JsonWriter& j) { OptionalNumber(j, crossing(d.fed_0_3)); });
    w.Key("t_fed_1_s").Call([&](JsonWriter& j) { OptionalNumber(j, crossing(d.fed_1)); });
    w.Key("mode").String(ModeName(q->dose.mode)).Key("full_scale_time").Bool(answer->full_scale_time);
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
    return Status::Ok();
  }
  out << e.info.name << ": FED " << Fixed(d.total.fed(), 4) << " (gas " << Fixed(d.total.gas, 4) << ", co2 "
      << Fixed(d.total.co2, 4) << ", heat " << Fixed(d.total.heat, 4) << "), governed by "
      << core::DoseFactorName(d.total.governing()) << "; mode " << ModeName(q->dose.mode)
      << (answer->full_scale_time ? "" : ", full-scale time") << "\n";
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
  return Status::Ok();
}

Status Sweep(const Arguments& a, const core::Experiment& e, std::ostream& out) {
  auto q = DoseQueryFrom(a, e);
  if (!q.ok()) return q.status();
  if (!q->speed_m_s) return Status::InvalidArgument("--speed is required for sweep");
  auto from = RequiredNumber(a, "from");
  if (!from.ok()) return from.status();
  auto to = RequiredNumber(a, "to");
  if (!to.ok()) return to.status();
  auto every = RequiredNumber(a, "every");
  if (!every.ok()) return every.status();
  auto model = Model(a, e);
  if (!model.ok()) return model.status();
  auto sweep = core::QuerySweep(*model, *q, *from, *to, *every);
  if (!sweep.ok()) return sweep.status();
  if (a.flags.count("json")) {
    JsonWriter w;
    w.BeginObject().Key("experiment").String(e.info.name).Key("mode").String(ModeName(q->dose.mode));
    w.Key("full_scale_time").Bool(sweep->full_scale_time);
    w.Key("latest_safe_start_s").Call([&](JsonWriter& j) { OptionalNumber(j, sweep->latest_safe_start_s); });
    w.Key("departures").BeginArray();
    for (const auto& d : sweep->departures) {
      w.BeginObject().Key("start_s").Number(d.start_s);
      w.Key("t_fed_0_3_s").Call([&](JsonWriter& j) { OptionalNumber(j, d.t_fed_0_3_s); });
      w.Key("t_fed_1_s").Call([&](JsonWriter& j) { OptionalNumber(j, d.t_fed_1_s); });
      w.Key("latest_safe_start_s").Call([&](JsonWriter& j) { OptionalNumber(j, sweep->latest_safe_start_s); });
      w.EndObject();
    }
    w.EndArray().EndObject();
    out << w.str() << "\n";
    return Status::Ok();
  }
  out << e.info.name << ": latest safe departure "
      << (sweep->latest_safe_start_s ? "t = " + Fixed(*sweep->latest_safe_start_s, 1) + " s" : std::string("none"))
      << " (FED stays below 0.3; mode " << ModeName(q->dose.mode) << ")\n";
  char row[128];
  std::snprintf(row, sizeof row, "  %10s %14s %14s\n", "START_S", "T_FED_0_3_S", "T_FED_1_S");
  out << row;
  for (const auto& d : sweep->departures) {
    std::snprintf(row, sizeof row, "  %10.1f %14s %14s\n", d.start_s,
                  d.t_fed_0_3_s ? Fixed(*d.t_fed_0_3_s, 1).c_str() : "-", d.t_fed_1_s ? Fixed(*d.t_fed_1_s, 1).c_str() : "-");
    out << row;
  }
  return Status::Ok();
}

}  // namespace

bool IsScienceCommand(std::string_view c) { return c == "probe" || c == "visibility" || c == "dose" || c == "sweep"; }

Status RunScienceCommand(const Arguments& args, const core::Experiment& e, std::ostream& out) {
  if (args.command == "probe") return Probe(args, e, out);
  if (args.command == "visibility") return Visibility(args, e, out);
  if (args.command == "dose") return Dose(args, e, out);
  return Sweep(args, e, out);
}

}  // namespace ts::cli
