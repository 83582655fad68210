#include "local_source.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ts::cli {
namespace {

// Points may sit on the tunnel's faces up to rounding; the server allows the same slack.
constexpr double kInsideToleranceM = 1e-6;

std::string Show(const core::Vec3& p) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "(%g, %g, %g)", p.x, p.y, p.z);
  return buf;
}

// The server's wording, so that both modes refuse a point alike.
Status CheckInside(const core::Tunnel& tunnel, const core::Vec3& p, const std::string& what) {
  if (!tunnel.Contains(p, kInsideToleranceM))
    return Status::InvalidArgument(what + " " + Show(p) + " is outside the tunnel");
  return Status::Ok();
}

// The experiment and its field model by `method`; the model borrows the experiment.
struct Loaded {
  core::Experiment experiment;
  std::optional<core::FieldModel> model;
};

Result<std::unique_ptr<Loaded>> Load(const store::ExperimentStore& store, const std::string& name,
                                     core::InterpolationMethod method) {
  auto experiment = store.Load(name);
  if (!experiment.ok()) return experiment.status();
  auto loaded = std::make_unique<Loaded>();
  loaded->experiment = std::move(experiment).value();
  core::FieldModelOptions options;
  options.method = method;
  auto model = core::FieldModel::Create(loaded->experiment, options);
  if (!model.ok()) return model.status();
  loaded->model.emplace(std::move(model).value());
  return loaded;
}

Result<core::DoseQuery> DoseQueryFor(const DoseQuestion& q, const core::Experiment& e) {
  for (std::size_t i = 0; i < q.route.size(); ++i)
    TS_RETURN_IF_ERROR(CheckInside(e.info.tunnel, q.route[i].position, "waypoint " + std::to_string(i + 1)));
  core::DoseQuery query;
  query.route = q.route;
  query.speed_m_s = q.speed_m_s;
  query.start_time_s = q.start_time_s ? *q.start_time_s : core::RecordSpan(e).min;
  query.dose = q.dose;
  query.rule = q.rule;
  query.band = q.band_sigmas.has_value();
  query.band_sigmas = q.band_sigmas.value_or(1.0);
  return query;
}

}  // namespace

ExperimentDescription Describe(const core::Experiment& e) {
  ExperimentDescription d;
  d.info = e.info;
  for (const auto& s : e.sensors) {
    const auto missing = static_cast<std::size_t>(
        std::count_if(s.series.values.begin(), s.series.values.end(), [](float v) { return std::isnan(v); }));
    d.sensors.push_back({s.id, std::string(core::KindName(s.kind)), std::string(core::QuantityName(s.quantity)),
                         std::string(core::UnitOf(s.quantity)), s.position, s.series.values.size(), missing});
  }
  for (const auto& s : e.signals) d.signals.push_back(s.name);
  return d;
}

Result<std::vector<store::ExperimentSummary>> LocalSource::List() { return store_.List(); }

Result<ExperimentDescription> LocalSource::Describe(const std::string& experiment) {
  // The server's metadata: the experiment, and the calibration of the default method's model
  // (none when its [derivation] table is bad: info still describes it).
  auto e = store_.Load(experiment);
  if (!e.ok()) return e.status();
  ExperimentDescription d = cli::Describe(*e);
  if (auto model = core::FieldModel::Create(*e); model.ok()) {
    const core::Calibration& c = model->calibration();
    d.calibration.assign(c.begin(), c.end());
  }
  return d;
}

Result<ProbeAnswer> LocalSource::Probe(const ProbeQuestion& q) {
  auto loaded = Load(store_, q.experiment, q.method);
  if (!loaded.ok()) return loaded.status();
  const core::Experiment& e = (*loaded)->experiment;
  for (std::size_t i = 0; i < q.points.size(); ++i)
    TS_RETURN_IF_ERROR(CheckInside(e.info.tunnel, q.points[i], "point " + std::to_string(i + 1)));
  auto values = (*loaded)->model->At(q.t_s, q.fields, q.points);
  if (!values.ok()) return values.status();
  ProbeAnswer answer{std::move(values).value(), {}};
  for (core::Field f : q.fields)
    answer.sources.emplace_back(core::FieldSourceName((*loaded)->model->SourceAt(q.t_s, f)));
  return answer;
}

Result<core::VisibilityAnswer> LocalSource::Visibility(const VisibilityQuestion& q) {
  auto loaded = Load(store_, q.experiment, q.method);
  if (!loaded.ok()) return loaded.status();
  // The server's checks and wording; the core's own tolerance for the eye.
  if (!(*loaded)->experiment.info.tunnel.Contains(q.from, 1e-9))
    return Status::InvalidArgument("from point " + Show(q.from) + " is outside the tunnel");
  const core::Vec3& d = q.direction;
  if (d.x == 0 && d.y == 0 && d.z == 0) return Status::InvalidArgument("direction must be a finite, non-zero vector");
  return core::QueryVisibility(*(*loaded)->model, q.t_s, q.from, q.direction, q.options);
}

Result<core::DoseAnswer> LocalSource::Dose(const DoseQuestion& q) {
  auto loaded = Load(store_, q.experiment, q.method);
  if (!loaded.ok()) return loaded.status();
  auto query = DoseQueryFor(q, (*loaded)->experiment);
  if (!query.ok()) return query.status();
  return core::QueryRouteDose(*(*loaded)->model, *query);
}

Result<core::SweepAnswer> LocalSource::Sweep(const SweepQuestion& q) {
  auto loaded = Load(store_, q.walk.experiment, q.walk.method);
  if (!loaded.ok()) return loaded.status();
  auto query = DoseQueryFor(q.walk, (*loaded)->experiment);
  if (!query.ok()) return query.status();
  return core::QuerySweep(*(*loaded)->model, *query, q.from_s, q.to_s, q.every_s);
}

Result<core::Sensor> LocalSource::Series(const SeriesQuestion& q) {
  auto e = store_.Load(q.experiment);
  if (!e.ok()) return e.status();
  for (auto& s : e->sensors)
    if (s.id == q.sensor_id) return std::move(s);
  return Status::NotFound("experiment '" + q.experiment + "' has no sensor '" + q.sensor_id + "'");
}

}  // namespace ts::cli
