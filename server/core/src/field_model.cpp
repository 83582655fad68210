#include "ts/core/field_model.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "interpolation_input.h"
#include "knot_instants.h"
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

using Group = internal::MeasuredGroup;

std::optional<Group> GroupOf(Field f) {
  switch (f) {
    case Field::kO2: return Group::kO2;
    case Field::kCo: return Group::kCo;
    case Field::kCo2: return Group::kCo2;
    case Field::kOpticalDensity:
    case Field::kExtinction:
    case Field::kVisibility: return Group::kSmoke;
    case Field::kTemperature: return std::nullopt;
  }
  return std::nullopt;
}

std::vector<PointSample> TemperatureSamples(const Experiment& e, double t) {
  return SamplesAt(e.sensors, Quantity::kTemperature, t);
}

// Per point, the distance to the nearest sample with a finite value (infinity when none). Squared
// distances are compared and one root taken: sqrt is monotonic, so the result is the same.
// Not std::hypot: its overflow care costs several times the arithmetic, and positions are metres.
void NearestDistances(std::span<const PointSample> samples, std::span<const Vec3> points, std::vector<float>& out) {
  out.resize(points.size());
  for (std::size_t p = 0; p < points.size(); ++p) {
    double d2 = std::numeric_limits<double>::infinity();
    for (const auto& m : samples) {
      if (!std::isfinite(m.value)) continue;
      const double dx = points[p].x - m.position.x, dy = points[p].y - m.position.y, dz = points[p].z - m.position.z;
      d2 = std::min(d2, dx * dx + dy * dy + dz * dz);
    }
    out[p] = static_cast<float>(std::sqrt(d2));
  }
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

Result<FieldModel> FieldModel::Create(const Experiment& experiment, const FieldModelOptions& options) {
  auto derivation = DerivationParams::FromTable(experiment.info.derivation);
  if (!derivation.ok()) return derivation.status();
  if (!(options.measured_radius_m >= 0) || !std::isfinite(options.measured_radius_m))
    return Status::InvalidArgument("measured_radius_m: must be >= 0");
  return FieldModel(experiment, options, *derivation);
}

FieldModel::FieldModel(const Experiment& e, FieldModelOptions o, DerivationParams d)
    : experiment_(&e), options_(o), derivation_(d), cache_(std::make_shared<InterpolationCache>()) {
  for (const auto& s : e.sensors) knots_s_.insert(knots_s_.end(), s.series.times_s.begin(), s.series.times_s.end());
  std::sort(knots_s_.begin(), knots_s_.end());
  knots_s_.erase(std::unique(knots_s_.begin(), knots_s_.end()), knots_s_.end());
  knot_cache_ = std::make_shared<const internal::KnotInstantCache>(e, knots_s_, o.method, o.interpolation,
                                                                   o.knot_cache_bytes);
}

double FieldModel::radius_m() const {
  return options_.measured_radius_m > 0 ? options_.measured_radius_m
                                        : std::max(experiment_->info.tunnel.height_m, 1e-6);
}

FieldModel::Spreads FieldModel::CollectSpreads(
    double t_s, std::span<const Field> fields,
    const std::function<bool(const std::vector<PointSample>&, Spread&)>& spread) const {
  Spreads out;
  for (Field f : fields) {
    const auto g = GroupOf(f);
    if (!g || out[static_cast<int>(*g)].present) continue;
    const auto samples = internal::MeasuredSamples(*experiment_, *g, t_s);
    Spread& s = out[static_cast<int>(*g)];
    s.present = !samples.empty() && spread(samples, s);
  }
  return out;
}

FieldModel::Spreads FieldModel::MeasuredSpreads(double t_s, std::span<const Field> fields,
                                                std::span<const Vec3> points) const {
  return CollectSpreads(t_s, fields, [&](const std::vector<PointSample>& samples, Spread& s) {
    auto values = InterpolateAt(InterpolationMethod::kIdw, samples, points, internal::ClassicShepard());
    if (!values.ok()) return false;
    s.value.assign(values->begin(), values->end());
    NearestDistances(samples, points, s.nearest_m);
    return true;
  });
}

FieldModel::Spreads FieldModel::MeasuredSpreads(double t_s, std::span<const Field> fields,
                                                const GridSpec& grid) const {
  return CollectSpreads(t_s, fields, [&](const std::vector<PointSample>& samples, Spread& s) {
    auto field = Interpolate(InterpolationMethod::kIdw, samples, grid, internal::ClassicShepard());
    if (!field.ok()) return false;
    s.value = std::move(field->values.values);
    s.nearest_m = std::move(field->nearest_sensor_m.values);
    return true;
  });
}

void FieldModel::DeriveWith(std::span<const Field> fields, std::span<const float> temperature,
                            const Spreads& spread, std::vector<std::span<float>> out) const {
  const std::size_t n = temperature.size();
  const double radius = radius_m();
  const auto& th = experiment_->info.thresholds;
  auto blend = [&](Group g, std::size_t p, double derived) {
    const Spread& s = spread[static_cast<int>(g)];
    if (!s.present) return derived;
    const double w = std::max(0.0, 1.0 - s.nearest_m[p] / radius);
    return w * s.value[p] + (1 - w) * derived;
  };
  for (std::size_t p = 0; p < n; ++p) {
    const DerivedAir air = DeriveFromTemperature(temperature[p], derivation_);
    const double k = std::max(0.0, blend(Group::kSmoke, p, air.extinction_per_m));
    for (std::size_t f = 0; f < fields.size(); ++f) {
      if (out[f].empty()) continue;
      double v = 0;
      switch (fields[f]) {
        case Field::kTemperature: v = temperature[p]; break;
        case Field::kO2: v = std::clamp(blend(Group::kO2, p, air.o2_pct), 0.0, 100.0); break;
        case Field::kCo: v = std::max(0.0, blend(Group::kCo, p, air.co_ppm)); break;
        case Field::kCo2: v = std::clamp(blend(Group::kCo2, p, air.co2_pct), 0.0, 100.0); break;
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
  Derive(t_s, fields, points, t_float, out);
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
  DeriveWith(fields, temperature, MeasuredSpreads(t_s, fields, grid), spans);
  return Status::Ok();
}

Result<FieldModel::Instant> FieldModel::InstantAt(double t_s, std::span<const Field> fields,
                                                  std::span<const Vec3> points) const {
  if (const auto knot = knot_cache_->At(t_s)) return InstantAt(*knot, fields, points);
  auto temperature = InterpolateAt(options_.method, TemperatureSamples(*experiment_, t_s), points,
                                   options_.interpolation, cache_.get());
  if (!temperature.ok()) return temperature.status();
  return Instant{std::move(temperature).value(), MeasuredSpreads(t_s, fields, points)};
}

Result<FieldModel::Instant> FieldModel::InstantAt(const internal::KnotInstant& knot, std::span<const Field> fields,
                                                  std::span<const Vec3> points) const {
  return internal::GuardAllocation([&]() -> Result<Instant> {
    Instant out;
    if (knot.pile) {  // InterpolateAt's pile path, with the interpolator already built
      TS_RETURN_IF_ERROR(internal::CheckPoints(points));
      out.temperature.reserve(points.size());
      for (const Vec3& p : points) out.temperature.push_back(*knot.pile->At(p));
    } else {
      auto temperature = InterpolateAt(options_.method, knot.temperature, points, options_.interpolation, cache_.get());
      if (!temperature.ok()) return temperature.status();
      out.temperature = std::move(temperature).value();
    }
    // As MeasuredSpreads: a group with no sample, or whose spread fails, is left out.
    for (Field f : fields) {
      const auto g = GroupOf(f);
      if (!g) continue;
      Spread& s = out.spreads[static_cast<int>(*g)];
      const auto& measured = knot.measured[static_cast<std::size_t>(*g)];
      if (s.present || measured.samples.empty() || !measured.idw) continue;
      auto values = measured.idw->Evaluate(points);
      if (!values.ok()) continue;
      s.value.assign(values->begin(), values->end());
      NearestDistances(measured.samples, points, s.nearest_m);
      s.present = true;
    }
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
  for (std::size_t m = 0; m < whole.spreads.size(); ++m) {
    tail.spreads[m].present = whole.spreads[m].present;
    split(whole.spreads[m].value, tail.spreads[m].value);
    split(whole.spreads[m].nearest_m, tail.spreads[m].nearest_m);
  }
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
    Spreads& s_a = at_a.spreads;
    const Spreads& s_b = at_b.spreads;
    temperature.resize(group.size());
    for (std::size_t i = 0; i < group.size(); ++i) {
      const double t = times[order[g.begin + i].second];
      const double w = tb > ta ? std::clamp((t - ta) / (tb - ta), 0.0, 1.0) : 0.0;
      temperature[i] = static_cast<float>((1 - w) * t_a[i] + w * t_b[i]);
      for (std::size_t m = 0; m < s_a.size(); ++m) {
        if (!s_a[m].present || !s_b[m].present) continue;  // the live set is the same at both ends
        s_a[m].value[i] = static_cast<float>((1 - w) * s_a[m].value[i] + w * s_b[m].value[i]);
      }
    }
    std::vector<std::vector<float>> buffers(fields.size(), std::vector<float>(group.size()));
    std::vector<std::span<float>> out(buffers.begin(), buffers.end());
    DeriveWith(fields, temperature, s_a, out);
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
