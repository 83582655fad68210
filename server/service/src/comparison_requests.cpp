// CompareRequest and DifferenceRequest: experiment A against B (analysis_requests.h).
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

#include "analysis_checks.h"
#include "request_fields.h"
#include "ts/core/analysis.h"
#include "ts/proto/envelope.h"
#include "ts/service/analysis_requests.h"
#include "ts/service/convert_queries.h"
#include "ts/service/metadata.h"
#include "ts/service/query_handlers.h"

namespace ts::service {
namespace {

namespace v1 = ::tunnelsight::v1;

v1::Envelope Refuse(const Status& status) { return proto::MakeErrorReply(0, status); }

core::Vec3 ClampInto(const core::Tunnel& t, const core::Vec3& p) {
  return {std::clamp(p.x, 0.0, t.length_m), std::clamp(p.y, -t.width_m / 2, t.width_m / 2),
          std::clamp(p.z, 0.0, t.height_m)};
}

// The sensor quantities a comparison can be of, and the field of B that answers each.
std::optional<core::Field> FieldOfQuantity(core::Quantity q) {
  switch (q) {
    case core::Quantity::kTemperature:
      return core::Field::kTemperature;
    case core::Quantity::kO2:
      return core::Field::kO2;
    case core::Quantity::kCo2:
      return core::Field::kCo2;
    case core::Quantity::kCo:
      return core::Field::kCo;
    case core::Quantity::kOpticalDensity:
      return core::Field::kOpticalDensity;
    case core::Quantity::kExtinctionCoefficient:
      return core::Field::kExtinction;
    default:
      return std::nullopt;
  }
}

// One field at one point over a list of times, evaluated with many others (EvaluateAll).
struct Evaluation {
  core::Field field;
  core::Vec3 point;
  const std::vector<double>* times;
  std::vector<double>* values;  // filled, one per time
};

// Every evaluation, one AtEach per field and block of about a million pairs: a model prepares each
// data knot once per call, so one call per place (an FDS lattice's 3,808 devices) took minutes.
Status EvaluateAll(const core::FieldModel& model, std::vector<Evaluation>& all) {
  constexpr std::size_t kPairsPerCall = std::size_t{1} << 20;
  std::stable_sort(all.begin(), all.end(), [](const Evaluation& x, const Evaluation& y) { return x.field < y.field; });
  for (std::size_t begin = 0; begin < all.size();) {
    std::size_t end = begin, pairs = 0;
    while (end < all.size() && all[end].field == all[begin].field &&
           (end == begin || pairs + all[end].times->size() <= kPairsPerCall))
      pairs += all[end++].times->size();
    std::vector<double> times;
    std::vector<core::Vec3> points;
    times.reserve(pairs);
    points.reserve(pairs);
    for (std::size_t e = begin; e < end; ++e) {
      times.insert(times.end(), all[e].times->begin(), all[e].times->end());
      points.insert(points.end(), all[e].times->size(), all[e].point);
    }
    const core::Field fields[] = {all[begin].field};
    auto values = model.AtEach(times, fields, points);
    if (!values.ok()) return values.status();
    for (std::size_t e = begin, at = 0; e < end; ++e) {
      const std::size_t n = all[e].times->size();
      all[e].values->assign((*values)[0].begin() + static_cast<std::ptrdiff_t>(at),
                            (*values)[0].begin() + static_cast<std::ptrdiff_t>(at + n));
      at += n;
    }
    begin = end;
  }
  return Status::Ok();
}

// One comparison to make: a place of A, its quantity, and A's curve on A's since-ignition times.
struct Place {
  std::string id;
  core::Quantity quantity;
  core::Field field;
  core::Vec3 position_a;
  std::vector<double> since_ignition_s;
  std::vector<float> values_a;
};

// The quantities asked for, or (none asked) those A's and B's sensors both measure.
Result<std::vector<core::Quantity>> Quantities(const v1::CompareRequest& request, const core::Experiment& a,
                                               const core::Experiment& b, bool at_points) {
  std::vector<core::Quantity> out;
  for (const std::string& name : request.quantities()) {
    auto q = core::ParseQuantity(name);
    if (!q || !FieldOfQuantity(*q)) {
      return Status::InvalidArgument(
          "unknown quantity '" + name + "' (known: temperature, o2, co, co2, optical_density, extinction)",
          "quantities");
    }
    if (std::find(out.begin(), out.end(), *q) == out.end()) out.push_back(*q);
  }
  if (!out.empty()) return out;
  if (at_points) return std::vector<core::Quantity>{core::Quantity::kTemperature};
  auto measures = [](const core::Experiment& e, core::Quantity q) {
    return std::any_of(e.sensors.begin(), e.sensors.end(), [q](const core::Sensor& s) { return s.quantity == q; });
  };
  for (const core::Sensor& s : a.sensors) {
    if (FieldOfQuantity(s.quantity) && measures(b, s.quantity) &&
        std::find(out.begin(), out.end(), s.quantity) == out.end())
      out.push_back(s.quantity);
  }
  if (out.empty())
    return Status::InvalidArgument("experiments '" + a.info.name + "' and '" + b.info.name +
                                       "' measure no quantity in common (name one with quantities)",
                                   "quantities");
  return out;
}

Result<std::vector<Place>> SensorPlaces(const v1::CompareRequest& request, const core::Experiment& a,
                                        const std::vector<core::Quantity>& quantities, double ignition_a) {
  for (const std::string& id : request.sensor_ids()) {
    if (std::none_of(a.sensors.begin(), a.sensors.end(), [&](const core::Sensor& s) { return s.id == id; }))
      return Status::NotFound("experiment '" + a.info.name + "' has no sensor '" + id + "'", "sensor_ids");
  }
  std::vector<Place> out;
  for (const core::Sensor& s : a.sensors) {
    if (std::find(quantities.begin(), quantities.end(), s.quantity) == quantities.end()) continue;
    if (!request.sensor_ids().empty() &&
        std::find(request.sensor_ids().begin(), request.sensor_ids().end(), s.id) == request.sensor_ids().end())
      continue;
    Place p{s.id, s.quantity, *FieldOfQuantity(s.quantity), s.position, {}, {}};
    for (std::size_t i = 0; i < s.series.times_s.size(); ++i) {
      if (s.series.times_s[i] < ignition_a) continue;  // the baseline is the value at ignition
      p.since_ignition_s.push_back(s.series.times_s[i] - ignition_a);
      p.values_a.push_back(s.series.values[i]);
    }
    out.push_back(std::move(p));
  }
  if (out.empty())
    return Status::InvalidArgument("no sensor of '" + a.info.name + "' is of the quantities asked", "sensor_ids");
  return out;
}

Result<std::vector<Place>> PointPlaces(const v1::CompareRequest& request, const core::FieldModel& model_a,
                                       const std::vector<core::Quantity>& quantities, double ignition_a) {
  const core::Experiment& a = model_a.experiment();
  auto points = AnalysisPoints(request.points(), a.info.tunnel, "points");
  if (!points.ok()) return points.status();
  // The span is on time since ignition; SpanTimes works in experiment time, so it moves by A's
  // ignition: every_s 0 (the default) is then A's own sample times after its ignition, the times at
  // which A is exact, as B's peak is taken on B's own.
  v1::TimeSpan span = request.times();
  span.set_from_s(ignition_a + (span.has_from_s() ? span.from_s() : 0.0));
  if (span.has_to_s()) span.set_to_s(ignition_a + span.to_s());
  auto times_a = SpanTimes(span, a, kMaxAnalysisTimes);
  if (!times_a.ok()) return times_a.status();
  if (points->size() * quantities.size() * times_a->size() > kMaxAnalysisValues)
    return TooMany(points->size() * quantities.size() * times_a->size(), kMaxAnalysisValues,
                   "values (points x quantities x times)", "times.every_s");
  std::vector<double> since;
  for (double t : *times_a) since.push_back(t - ignition_a);
  std::vector<Place> out;
  for (std::size_t i = 0; i < points->size(); ++i)
    for (core::Quantity q : quantities)
      out.push_back({"P" + std::to_string(i + 1), q, *FieldOfQuantity(q), (*points)[i], since, {}});
  std::vector<std::vector<double>> values(out.size());
  std::vector<Evaluation> all;
  for (std::size_t k = 0; k < out.size(); ++k) all.push_back({out[k].field, out[k].position_a, &*times_a, &values[k]});
  TS_RETURN_IF_ERROR(EvaluateAll(model_a, all).WithField("points"));
  for (std::size_t k = 0; k < out.size(); ++k)
    for (double v : values[k]) out[k].values_a.push_back(static_cast<float>(v));
  return out;
}

}  // namespace

v1::Envelope AnswerCompare(const v1::CompareRequest& request, const ModelLookup& lookup) {
  auto models = ModelsOf(lookup, request);
  if (!models.ok()) return Refuse(models.status());
  const core::FieldModel& model_a = models->a->model;
  const core::FieldModel& model_b = models->b->model;
  const core::Experiment& a = model_a.experiment();
  const core::Experiment& b = model_b.experiment();
  if (!std::isfinite(request.time_shift_s()))
    return Refuse(Status::InvalidArgument("time_shift_s must be a finite number of seconds", "time_shift_s"));
  const core::ExperimentMapping map = core::MappingBetween(a, b, request.froude(), request.time_shift_s());
  const bool at_points = request.points_size() > 0;
  if (at_points && request.sensor_ids_size() > 0)
    return Refuse(Status::InvalidArgument("give sensor_ids or points, not both", "points"));
  auto quantities = Quantities(request, a, b, at_points);
  if (!quantities.ok()) return Refuse(quantities.status());
  auto places = at_points ? PointPlaces(request, model_a, *quantities, map.ignition_a_s)
                          : SensorPlaces(request, a, *quantities, map.ignition_a_s);
  if (!places.ok()) return Refuse(places.status());

  const core::Range record_b = core::RecordSpan(b);
  const std::vector<double> keyframes_b = KeyframeTimes(b);
  v1::Envelope reply;
  v1::CompareReply* out = reply.mutable_compare_reply();
  std::vector<core::Quantity> order;
  std::map<core::Quantity, std::vector<core::CurveComparison>> by_quantity;
  // B at each place: on A's times where B's record reaches (beyond it no value: B's last sample is
  // never held), and on B's own sample times in the span, for B's peak (one between A's samples is
  // not missed). All evaluated together (EvaluateAll).
  struct AtB {
    core::Vec3 point;
    std::vector<double> times, own_times, own_since, values, own_values;
    std::vector<std::size_t> index;  // of each of `times` in the place's since-ignition times
  };
  std::vector<AtB> at(places->size());
  std::vector<Evaluation> all;
  for (std::size_t k = 0; k < places->size(); ++k) {
    const Place& place = (*places)[k];
    AtB& b_here = at[k];
    b_here.point = ClampInto(b.info.tunnel, map.PositionInB(place.position_a));
    for (std::size_t t = 0; t < place.since_ignition_s.size(); ++t) {
      const double tb = map.TimeInB(place.since_ignition_s[t]);
      if (tb < record_b.min || tb > record_b.max) continue;
      b_here.times.push_back(tb);
      b_here.index.push_back(t);
    }
    if (b_here.times.empty()) continue;
    const double from = std::max(record_b.min, map.TimeInB(place.since_ignition_s.front()));
    const double to = std::min(record_b.max, map.TimeInB(place.since_ignition_s.back()));
    for (double tb : keyframes_b) {
      if (tb < from || tb > to) continue;
      b_here.own_times.push_back(tb);
      b_here.own_since.push_back(map.SinceIgnitionInA(tb));
    }
    all.push_back({place.field, b_here.point, &b_here.times, &b_here.values});
    all.push_back({place.field, b_here.point, &b_here.own_times, &b_here.own_values});
  }
  if (Status st = EvaluateAll(model_b, all); !st.ok()) return Refuse(FromCoreError(st, "experiment_b"));
  for (std::size_t k = 0; k < places->size(); ++k) {
    const Place& place = (*places)[k];
    const AtB& b_here = at[k];
    const core::Vec3& at_b = b_here.point;
    std::vector<float> values_b(place.since_ignition_s.size(), std::numeric_limits<float>::quiet_NaN());
    for (std::size_t j = 0; j < b_here.index.size(); ++j)
      values_b[b_here.index[j]] = static_cast<float>(b_here.values[j]);
    std::vector<float> own_b(b_here.own_values.begin(), b_here.own_values.end());
    const std::vector<double>& own_since = b_here.own_since;
    auto c = core::CompareCurves(place.since_ignition_s, place.values_a, values_b, place.field == core::Field::kO2,
                                 own_since, own_b);
    if (!c.ok()) continue;  // no time where both have a value: nothing to compare at this place
    if (by_quantity.find(place.quantity) == by_quantity.end()) order.push_back(place.quantity);
    by_quantity[place.quantity].push_back(*c);
    v1::Comparison* o = out->add_comparisons();
    o->set_id(place.id);
    o->set_quantity(std::string(core::QuantityName(place.quantity)));
    o->set_unit(std::string(core::FieldUnit(place.field)));
    ToVec(place.position_a, o->mutable_position_a_m());
    ToVec(at_b, o->mutable_position_b_m());
    o->set_baseline_a(c->baseline_a);
    o->set_baseline_b(c->baseline_b);
    o->set_peak_a(c->peak_a);
    o->set_peak_b(c->peak_b);
    o->set_peak_a_time_s(c->peak_a_time_s);
    o->set_peak_b_time_s(c->peak_b_time_s);
    if (c->relative_difference) o->set_relative_difference(*c->relative_difference);
    o->set_peak_time_shift_s(c->peak_b_time_s - c->peak_a_time_s);
    o->set_rms_difference(c->rms_difference);
    o->set_samples(c->samples);
    if (request.include_series()) {
      o->mutable_times_s()->Assign(place.since_ignition_s.begin(), place.since_ignition_s.end());
      o->mutable_values_a()->Assign(place.values_a.begin(), place.values_a.end());
      o->mutable_values_b()->Assign(values_b.begin(), values_b.end());
    }
  }
  if (out->comparisons().empty()) {
    return Refuse(Status::InvalidArgument("no time of '" + a.info.name +
                                              "' after its ignition falls within the record of '" + b.info.name +
                                              "' (check time_shift_s)",
                                          "time_shift_s"));
  }
  for (core::Quantity q : order) {
    const core::ComparisonSummary s = core::Summarize(by_quantity[q]);
    v1::CompareSummary* summary = out->add_summary();
    summary->set_quantity(std::string(core::QuantityName(q)));
    summary->set_unit(std::string(core::FieldUnit(*FieldOfQuantity(q))));
    summary->set_comparisons(s.comparisons);
    summary->set_with_rise(s.with_rise);
    summary->set_mean_relative_difference(s.mean_relative_difference);
    summary->set_rms_relative_difference(s.rms_relative_difference);
    summary->set_mean_time_shift_s(s.mean_time_shift_s);
    summary->set_mean_rms_difference(s.mean_rms_difference);
  }
  out->set_ignition_a_s(map.ignition_a_s);
  out->set_ignition_b_s(map.ignition_b_s);
  out->set_time_scale(map.time_scale);
  out->set_length_scale(map.length_scale.x);
  return reply;
}

v1::Envelope AnswerDifference(const v1::DifferenceRequest& request, const ModelLookup& lookup) {
  auto models = ModelsOf(lookup, request);
  if (!models.ok()) return Refuse(models.status());
  const core::FieldModel& model_a = models->a->model;
  const core::FieldModel& model_b = models->b->model;
  const core::Experiment& a = model_a.experiment();
  const core::Experiment& b = model_b.experiment();
  auto field = core::ParseAnalysisField(request.field(), "field");
  if (!field.ok()) return Refuse(field.status());
  if (field->fed()) return Refuse(Status::InvalidArgument("a difference section is of a field, not of fed", "field"));
  if (Status st = core::CheckTime(request.since_ignition_s(), "since_ignition_s"); !st.ok()) return Refuse(st);
  if (!std::isfinite(request.time_shift_s()))
    return Refuse(Status::InvalidArgument("time_shift_s must be a finite number of seconds", "time_shift_s"));
  const core::Tunnel& t = a.info.tunnel;
  const int axis = request.plane().axis() - v1::AXIS_X;  // 0 x, 1 y, 2 z
  if (axis < 0 || axis > 2)
    return Refuse(Status::InvalidArgument("plane.axis must be AXIS_X, AXIS_Y or AXIS_Z", "plane"));
  const double lo[3] = {0, -t.width_m / 2, 0};
  const double hi[3] = {t.length_m, t.width_m / 2, t.height_m};
  const double pos = request.plane().position_m();
  if (!(pos >= lo[axis] && pos <= hi[axis]))
    return Refuse(Status::InvalidArgument("plane.position_m " + Short(pos) + " is outside the tunnel's extent " +
                                              Short(lo[axis]) + " .. " + Short(hi[axis]) + " m along its axis",
                                          "plane"));
  for (auto [n, name] : {std::pair{request.nu(), "nu"}, std::pair{request.nv(), "nv"}}) {
    if (n < 2 || static_cast<std::size_t>(n) > kMaxDifferenceSide)
      return Refuse(Status::InvalidArgument(
          std::string(name) + " must be 2 .. " + std::to_string(kMaxDifferenceSide) + " grid points", name));
  }
  // The plane's free axes in order (x before y before z) carry nu then nv points.
  int counts[3] = {1, 1, 1};
  const int u = axis == 0 ? 1 : 0;
  const int v = axis == 2 ? 1 : 2;
  counts[u] = request.nu();
  counts[v] = request.nv();
  double origin[3], spacing[3];
  for (int d = 0; d < 3; ++d) {
    origin[d] = d == axis ? pos : lo[d];
    spacing[d] = counts[d] > 1 ? (hi[d] - lo[d]) / (counts[d] - 1) : 0;
  }
  std::vector<core::Vec3> points_a, points_b;
  const core::ExperimentMapping map = core::MappingBetween(a, b, request.froude(), request.time_shift_s());
  for (int i = 0; i < counts[0]; ++i)
    for (int j = 0; j < counts[1]; ++j)
      for (int k = 0; k < counts[2]; ++k) {
        const core::Vec3 p{origin[0] + i * spacing[0], origin[1] + j * spacing[1], origin[2] + k * spacing[2]};
        points_a.push_back(p);
        points_b.push_back(ClampInto(b.info.tunnel, map.PositionInB(p)));
      }
  const double time_a = map.ignition_a_s + request.since_ignition_s();
  const double time_b = map.TimeInB(request.since_ignition_s());
  const core::Field fields[] = {*field->field};
  auto values_a = model_a.At(time_a, fields, points_a);
  if (!values_a.ok()) return Refuse(FromCoreError(values_a.status(), "experiment_a"));
  auto values_b = model_b.At(time_b, fields, points_b);
  if (!values_b.ok()) return Refuse(FromCoreError(values_b.status(), "experiment_b"));
  v1::Envelope reply;
  v1::DifferenceReply* out = reply.mutable_difference_reply();
  out->set_field(std::string(field->name()));
  out->set_unit(std::string(field->unit()));
  v1::Grid* grid = out->mutable_grid();
  ToVec({origin[0], origin[1], origin[2]}, grid->mutable_origin_m());
  ToVec({spacing[0], spacing[1], spacing[2]}, grid->mutable_spacing_m());
  grid->set_nx(counts[0]);
  grid->set_ny(counts[1]);
  grid->set_nz(counts[2]);
  out->set_time_a_s(time_a);
  out->set_time_b_s(time_b);
  double worst = 0;
  for (std::size_t n = 0; n < points_a.size(); ++n) {
    const double va = (*values_a)[0][n], vb = (*values_b)[0][n];
    out->add_a(static_cast<float>(va));
    out->add_b(static_cast<float>(vb));
    out->add_difference(static_cast<float>(va - vb));
    if (std::isfinite(va - vb)) worst = std::max(worst, std::abs(va - vb));
  }
  out->set_max_abs_difference(worst);
  return reply;
}

}  // namespace ts::service
