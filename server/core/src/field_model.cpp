#include "ts/core/field_model.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "interpolation_input.h"
#include "knot_instants.h"
#include "measured_field.h"
#include "ts/core/pile_interpolation.h"

namespace ts::core {
namespace {

constexpr std::array<std::pair<Field, std::string_view>, 7> kFieldNames{{
    {Field::kTemperature, "temperature"},
    {Field::kOpticalDensity, "optical_density"},
    {Field::kExtinction, "extinction"},
    {Field::kVisibility, "visibility"},
    {Field::kO2, "o2"},
    {Field::kCo, "co"},
    {Field::kCo2, "co2"},
}};

std::vector<PointSample> TemperatureSamples(const Experiment& e, double t) {
  return SamplesAt(e.sensors, Quantity::kTemperature, t);
}

float Clamp(double v) {
  constexpr double kMax = std::numeric_limits<float>::max();
  return static_cast<float>(std::isfinite(v) ? std::clamp(v, -kMax, kMax) : 0.0);
}

}  // namespace

std::string_view FieldName(Field field) {
  for (const auto& [f, name] : kFieldNames)
    if (f == field) return name;
  return "unknown";
}

std::string_view FieldUnit(Field field) {
  switch (field) {
    case Field::kTemperature: return "C";
    case Field::kOpticalDensity:
    case Field::kExtinction: return "1/m";
    case Field::kVisibility: return "m";
    case Field::kO2:
    case Field::kCo2: return "%";
    case Field::kCo: return "ppm";
  }
  return "";
}

Result<Field> ParseField(std::string_view name) {
  for (const auto& [f, n] : kFieldNames)
    if (n == name) return f;
  std::string known;
  for (const auto& [f, n] : kFieldNames) known += (known.empty() ? "" : ", ") + std::string(n);
  return Status::InvalidArgument("unknown field '" + std::string(name) + "' (known: " + known + ")");
}

std::string_view FieldSourceName(FieldSource source) {
  switch (source) {
    case FieldSource::kInterpolated: return "interpolated";
    case FieldSource::kMeasured: return "measured";
    case FieldSource::kCalibratedCorrelation: return "derived-calibrated";
    case FieldSource::kDefaultCorrelation: return "derived-default";
  }
  return "";
}

std::optional<MeasuredQuantity> QuantityOf(Field f) {
  switch (f) {
    case Field::kO2: return MeasuredQuantity::kO2;
    case Field::kCo: return MeasuredQuantity::kCo;
    case Field::kCo2: return MeasuredQuantity::kCo2;
    case Field::kOpticalDensity:
    case Field::kExtinction:
    case Field::kVisibility: return MeasuredQuantity::kSmoke;
    case Field::kTemperature: return std::nullopt;
  }
  return std::nullopt;
}

Result<FieldModel> FieldModel::Create(const Experiment& experiment, const FieldModelOptions& options) {
  auto derivation = DerivationParams::FromTable(experiment.info.derivation);
  if (!derivation.ok()) return derivation.status();
  return internal::GuardAllocation(
      [&]() -> Result<FieldModel> { return FieldModel(experiment, options, *derivation); });
}

FieldModel::FieldModel(const Experiment& e, FieldModelOptions o, DerivationParams d)
    : experiment_(&e), options_(o), derivation_(d), cache_(std::make_shared<InterpolationCache>()) {
  for (const auto& s : e.sensors) knots_s_.insert(knots_s_.end(), s.series.times_s.begin(), s.series.times_s.end());
  std::sort(knots_s_.begin(), knots_s_.end());
  knots_s_.erase(std::unique(knots_s_.begin(), knots_s_.end()), knots_s_.end());
  calibration_ = std::make_shared<const Calibration>(internal::CalibrateExperiment(
      e, derivation_, [this](double t, std::span<const Vec3> points) {
        return InterpolateAt(options_.method, TemperatureSamples(*experiment_, t), points, options_.interpolation,
                             cache_.get());
      }));
  knot_cache_ = std::make_shared<const internal::KnotInstantCache>(
      e, knots_s_, internal::MeasuredContext{o.method, o.interpolation, cache_, calibration_, derivation_},
      o.knot_cache_bytes);
}

FieldSource FieldModel::SourceAt(double t_s, Field field) const {
  const auto q = QuantityOf(field);
  if (!q) return FieldSource::kInterpolated;
  if (!Calibrated(*q)) return FieldSource::kDefaultCorrelation;
  if (std::isfinite(t_s) && internal::LiveSamples(internal::MeasuredSamples(*experiment_, *q, t_s)).ok())
    return FieldSource::kMeasured;
  return FieldSource::kCalibratedCorrelation;
}

bool FieldModel::Calibrated(MeasuredQuantity q) const {
  const QuantityCalibration& c = (*calibration_)[static_cast<std::size_t>(q)];
  return c.has_sensors && c.whole.samples > 0;
}

std::array<bool, kMeasuredQuantities> FieldModel::OwnValues(std::span<const Field> fields) const {
  std::array<bool, kMeasuredQuantities> own{};
  for (Field f : fields)
    if (const auto q = QuantityOf(f)) own[static_cast<std::size_t>(*q)] = Calibrated(*q);
  return own;
}

FieldModel::MeasuredFields FieldModel::MeasuredAt(double t_s, std::span<const Field> fields) const {
  const auto own = OwnValues(fields);
  if (std::none_of(own.begin(), own.end(), [](bool b) { return b; })) return {};
  if (const auto knot = knot_cache_->At(t_s)) return knot->measured;
  return internal::PrepareMeasured(
      *experiment_, t_s, internal::MeasuredContext{options_.method, options_.interpolation, cache_, calibration_, derivation_});
}

namespace {

// Each own quantity's values at n points: its measured field where one is live (`evaluate`), else
// the calibrated correlation of the instant's window on the temperature at x_of(p).
template <typename Evaluate, typename XOf>
Status FillQuantities(const std::array<bool, kMeasuredQuantities>& own,
                      const std::array<std::shared_ptr<const internal::MeasuredField>, kMeasuredQuantities>& measured,
                      const Calibration& calibration, const DerivationParams& derivation, double t_s,
                      std::span<const float> temperature, const Evaluate& evaluate, const XOf& x_of,
                      std::array<std::vector<float>, kMeasuredQuantities>& out) {
  for (std::size_t q = 0; q < kMeasuredQuantities; ++q) {
    out[q].clear();
    if (!own[q]) continue;
    out[q].resize(temperature.size());
    if (measured[q]) {
      TS_RETURN_IF_ERROR(evaluate(*measured[q], out[q]));
      continue;
    }
    const Correlation& c = calibration[q].At(t_s).correlation;  // no live sensor now
    const auto quantity = static_cast<MeasuredQuantity>(q);
    for (std::size_t p = 0; p < temperature.size(); ++p)
      out[q][p] = internal::ToFieldValue(c.Value(CorrelationBasis(quantity, temperature[p], derivation), x_of(p)));
  }
  return Status::Ok();
}

}  // namespace

Status FieldModel::QuantitiesAt(double t_s, std::span<const Field> fields, const MeasuredFields& measured,
                                std::span<const Vec3> points, std::span<const float> temperature,
                                QuantityValues& out) const {
  return FillQuantities(
      OwnValues(fields), measured, *calibration_, derivation_, t_s, temperature,
      [&](const internal::MeasuredField& m, std::span<float> values) { return m.Evaluate(points, temperature, values); },
      [&](std::size_t p) { return points[p].x; }, out);
}

Status FieldModel::QuantitiesOnGrid(double t_s, std::span<const Field> fields, const MeasuredFields& measured,
                                    const GridSpec& grid, std::span<const float> temperature,
                                    QuantityValues& out) const {
  const std::size_t per_section = static_cast<std::size_t>(grid.ny) * grid.nz;  // x outermost
  return FillQuantities(
      OwnValues(fields), measured, *calibration_, derivation_, t_s, temperature,
      [&](const internal::MeasuredField& m, std::span<float> values) { return m.Evaluate(grid, temperature, values); },
      [&](std::size_t p) { return grid.origin.x + static_cast<double>(p / per_section) * grid.spacing.x; }, out);
}

void FieldModel::DeriveWith(std::span<const Field> fields, std::span<const float> temperature,
                            const QuantityValues& quantities, std::vector<std::span<float>> out) const {
  const std::size_t n = temperature.size();
  const auto& th = experiment_->info.thresholds;
  const auto& o2 = quantities[static_cast<std::size_t>(MeasuredQuantity::kO2)];
  const auto& co = quantities[static_cast<std::size_t>(MeasuredQuantity::kCo)];
  const auto& co2 = quantities[static_cast<std::size_t>(MeasuredQuantity::kCo2)];
  const auto& smoke = quantities[static_cast<std::size_t>(MeasuredQuantity::kSmoke)];
  for (std::size_t p = 0; p < n; ++p) {
    const DerivedAir air = DeriveFromTemperature(temperature[p], derivation_);
    const double k = std::max(0.0, smoke.empty() ? air.extinction_per_m : double{smoke[p]});
    for (std::size_t f = 0; f < fields.size(); ++f) {
      if (out[f].empty()) continue;
      double v = 0;
      switch (fields[f]) {
        case Field::kTemperature: v = temperature[p]; break;
        case Field::kO2: v = std::clamp(o2.empty() ? air.o2_pct : double{o2[p]}, 0.0, 100.0); break;
        case Field::kCo: v = std::max(0.0, co.empty() ? air.co_ppm : double{co[p]}); break;
        case Field::kCo2: v = std::clamp(co2.empty() ? air.co2_pct : double{co2[p]}, 0.0, 100.0); break;
        case Field::kExtinction: v = k; break;
        case Field::kOpticalDensity: v = k / std::numbers::ln10; break;
        case Field::kVisibility: v = LocalVisibility(k, th.visibility_factor, th.max_visibility_m); break;
      }
      out[f][p] = Clamp(v);
    }
  }
}

Result<PointValues> FieldModel::At(double t_s, std::span<const Field> fields, std::span<const Vec3> points) const {
  if (!std::isfinite(t_s)) return Status::InvalidArgument("t: must be a finite time");
  auto temperature = InterpolateAt(options_.method, TemperatureSamples(*experiment_, t_s), points,
                                   options_.interpolation, cache_.get());
  if (!temperature.ok()) return temperature.status();
  std::vector<float> t_float(temperature->begin(), temperature->end());
  std::vector<std::vector<float>> buffers(fields.size(), std::vector<float>(points.size()));
  std::vector<std::span<float>> out(buffers.begin(), buffers.end());
  QuantityValues quantities;
  TS_RETURN_IF_ERROR(QuantitiesAt(t_s, fields, MeasuredAt(t_s, fields), points, t_float, quantities));
  DeriveWith(fields, t_float, quantities, out);
  PointValues values(fields.size());
  for (std::size_t f = 0; f < fields.size(); ++f) {
    if (fields[f] == Field::kTemperature)
      values[f] = *temperature;
    else
      values[f].assign(buffers[f].begin(), buffers[f].end());
  }
  return values;
}

Result<GridValues> FieldModel::OnGrid(double t_s, std::span<const Field> fields, const GridSpec& grid,
                                      bool with_nearest_sensor) const {
  GridValues out;
  TS_RETURN_IF_ERROR(OnGridInto(t_s, fields, grid, with_nearest_sensor, out));
  return out;
}

Status FieldModel::OnGridInto(double t_s, std::span<const Field> fields, const GridSpec& grid,
                              bool with_nearest_sensor, GridValues& out) const {
  if (!std::isfinite(t_s)) return Status::InvalidArgument("t: must be a finite time");
  out.nearest_sensor_m.grid = grid;
  out.nearest_sensor_m.values.resize(with_nearest_sensor ? grid.size() : 0);
  out.fields.resize(fields.size());
  std::vector<std::span<float>> spans(fields.size());
  std::span<float> temperature;
  for (std::size_t f = 0; f < fields.size(); ++f) {
    out.fields[f].grid = grid;
    out.fields[f].values.resize(grid.size());
    spans[f] = out.fields[f].values;
    if (fields[f] == Field::kTemperature) temperature = spans[f];
  }
  thread_local std::vector<float> scratch;  // temperature, when only derived fields were asked for
  if (temperature.empty()) {
    scratch.resize(grid.size());
    temperature = scratch;
  }
  TS_RETURN_IF_ERROR(InterpolateInto(options_.method, TemperatureSamples(*experiment_, t_s), grid,
                                     options_.interpolation, temperature, out.nearest_sensor_m.values, cache_.get()));
  const bool derived = std::any_of(fields.begin(), fields.end(), [](Field f) { return f != Field::kTemperature; });
  if (!derived) return Status::Ok();
  thread_local QuantityValues quantities;  // reused across frames, like the frame buffers
  TS_RETURN_IF_ERROR(QuantitiesOnGrid(t_s, fields, MeasuredAt(t_s, fields), grid, temperature, quantities));
  DeriveWith(fields, temperature, quantities, spans);
  return Status::Ok();
}

Result<FieldModel::Instant> FieldModel::InstantAt(double t_s, std::span<const Field> fields,
                                                  std::span<const Vec3> points) const {
  return internal::GuardAllocation([&]() -> Result<Instant> {
    Instant out;
    const auto knot = knot_cache_->At(t_s);
    if (knot && knot->pile) {  // InterpolateAt's pile path, with the interpolator already built
      TS_RETURN_IF_ERROR(internal::CheckPoints(points));
      out.temperature.reserve(points.size());
      for (const Vec3& p : points) out.temperature.push_back(*knot->pile->At(p));
    } else {
      auto temperature = InterpolateAt(options_.method, knot ? knot->temperature : TemperatureSamples(*experiment_, t_s),
                                       points, options_.interpolation, cache_.get());
      if (!temperature.ok()) return temperature.status();
      out.temperature = std::move(temperature).value();
    }
    const std::vector<float> t_float(out.temperature.begin(), out.temperature.end());
    TS_RETURN_IF_ERROR(QuantitiesAt(t_s, fields, knot ? knot->measured : MeasuredAt(t_s, fields), points, t_float,
                                    out.quantities));
    return out;
  });
}

FieldModel::Instant FieldModel::SplitOff(Instant& whole, std::size_t n) {
  Instant tail;
  auto split = [n](auto& from, auto& to) {
    const auto cut = from.begin() + static_cast<std::ptrdiff_t>(std::min(n, from.size()));
    to.assign(cut, from.end());
    from.erase(cut, from.end());
  };
  split(whole.temperature, tail.temperature);
  for (std::size_t q = 0; q < whole.quantities.size(); ++q) split(whole.quantities[q], tail.quantities[q]);
  return tail;
}

Result<PointValues> FieldModel::AtEach(std::span<const double> times, std::span<const Field> fields,
                                       std::span<const Vec3> points) const {
  if (times.size() != points.size()) return Status::InvalidArgument("times and points differ in number");
  for (double t : times)
    if (!std::isfinite(t)) return Status::InvalidArgument("t: must be a finite time");
  PointValues values(fields.size(), std::vector<double>(points.size()));
  if (points.empty()) return values;
  // The data interval of each pair: [knots[k], knots[k+1]], with k = -1 / K-1 before / after the record.
  const auto knots = std::span<const double>(knots_s_);
  std::vector<std::pair<std::ptrdiff_t, std::size_t>> order(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    order[i] = {std::upper_bound(knots.begin(), knots.end(), times[i]) - knots.begin() - 1, i};
  std::sort(order.begin(), order.end());
  const auto last = static_cast<std::ptrdiff_t>(knots.size()) - 1;
  // The walk's groups: points sharing a data interval, in the order of the intervals.
  struct Group {
    std::size_t begin, end;  // into `order`
    double ta, tb;           // the data interval's ends (equal outside the record)
  };
  std::vector<Group> groups;
  for (std::size_t a = 0; a < order.size();) {
    std::size_t b = a;
    while (b < order.size() && order[b].first == order[a].first) ++b;
    const std::ptrdiff_t k = order[a].first;
    // Outside the record every sensor holds its end value: one evaluation suffices.
    const double ta = knots.empty() ? times[order[a].second] : knots[static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(k, 0, last))];
    const double tb = (k >= 0 && k < last) ? knots[static_cast<std::size_t>(k + 1)] : ta;
    groups.push_back({a, b, ta, tb});
    a = b;
  }
  auto points_of = [&](const Group& g, std::vector<Vec3>& out) {
    for (std::size_t i = g.begin; i < g.end; ++i) out.push_back(points[order[i].second]);
  };
  std::vector<Vec3> group, both;
  std::vector<float> temperature;
  std::optional<Instant> carried;  // the next group's values at its start, from its shared knot
  for (std::size_t gi = 0; gi < groups.size(); ++gi) {
    const Group& g = groups[gi];
    const double ta = g.ta, tb = g.tb;
    group.clear();
    points_of(g, group);
    Instant at_a;
    if (carried) {
      at_a = std::move(*carried);
      carried.reset();
    } else {
      auto e = InstantAt(ta, fields, group);
      if (!e.ok()) return e.status();
      at_a = std::move(e).value();
    }
    Instant at_b;
    if (tb == ta) {
      at_b = at_a;
    } else {
      // The knot that ends this interval starts the next one: one evaluation for both groups.
      const bool shared = gi + 1 < groups.size() && groups[gi + 1].ta == tb;
      both = group;
      if (shared) points_of(groups[gi + 1], both);
      auto e = InstantAt(tb, fields, both);
      if (!e.ok()) return e.status();
      at_b = std::move(e).value();
      if (shared) carried = SplitOff(at_b, group.size());
    }
    const std::vector<double>& t_a = at_a.temperature;
    const std::vector<double>& t_b = at_b.temperature;
    QuantityValues& q_a = at_a.quantities;
    const QuantityValues& q_b = at_b.quantities;
    temperature.resize(group.size());
    for (std::size_t i = 0; i < group.size(); ++i) {
      const double t = times[order[g.begin + i].second];
      const double w = tb > ta ? std::clamp((t - ta) / (tb - ta), 0.0, 1.0) : 0.0;
      temperature[i] = static_cast<float>((1 - w) * t_a[i] + w * t_b[i]);
      for (std::size_t q = 0; q < q_a.size(); ++q) {
        if (q_a[q].empty() || q_b[q].size() != q_a[q].size()) continue;
        q_a[q][i] = static_cast<float>((1 - w) * q_a[q][i] + w * q_b[q][i]);
      }
    }
    std::vector<std::vector<float>> buffers(fields.size(), std::vector<float>(group.size()));
    std::vector<std::span<float>> out(buffers.begin(), buffers.end());
    DeriveWith(fields, temperature, q_a, out);
    for (std::size_t f = 0; f < fields.size(); ++f)
      for (std::size_t i = 0; i < group.size(); ++i) {
        const double t = times[order[g.begin + i].second];
        const double w = tb > ta ? std::clamp((t - ta) / (tb - ta), 0.0, 1.0) : 0.0;
        values[f][order[g.begin + i].second] =
            fields[f] == Field::kTemperature ? (1 - w) * t_a[i] + w * t_b[i] : buffers[f][i];
      }
  }
  return values;
}

namespace {
constexpr Field kDoseFields[] = {Field::kTemperature, Field::kO2, Field::kCo, Field::kCo2, Field::kOpticalDensity,
                                 Field::kVisibility};
}  // namespace

Conditions FieldModel::ConditionsAt(double t_s, const Vec3& position) const {
  const TimedPoint one{t_s, position};
  return ConditionsAlong(std::span<const TimedPoint>(&one, 1)).front();
}

std::vector<Conditions> FieldModel::ConditionsAlong(std::span<const TimedPoint> walk) const {
  const Conditions ambient{derivation_.ambient_temperature_c, derivation_.ambient_o2_pct, 0,
                           derivation_.ambient_co2_pct,       0, experiment_->info.thresholds.max_visibility_m};
  std::vector<double> times;
  std::vector<Vec3> points;
  for (const auto& p : walk) {
    times.push_back(p.time_s);
    points.push_back(p.position);
  }
  auto v = AtEach(times, kDoseFields, points);
  std::vector<Conditions> out(walk.size(), ambient);
  if (!v.ok()) return out;
  for (std::size_t i = 0; i < walk.size(); ++i)
    out[i] = {(*v)[0][i], (*v)[1][i], (*v)[2][i], (*v)[3][i], (*v)[4][i], (*v)[5][i]};
  return out;
}

}  // namespace ts::core
