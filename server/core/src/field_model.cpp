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
#include "ts/checkpoint.h"
#include "ts/core/pile_interpolation.h"

namespace ts::core {
namespace {

constexpr std::array<std::pair<Field, std::string_view>, 14> kFieldNames{{
    {Field::kTemperature, "temperature"},
    {Field::kOpticalDensity, "optical_density"},
    {Field::kExtinction, "extinction"},
    {Field::kVisibility, "visibility"},
    {Field::kO2, "o2"},
    {Field::kCo, "co"},
    {Field::kCo2, "co2"},
    {Field::kTemperatureError, "temperature_error"},
    {Field::kOpticalDensityError, "optical_density_error"},
    {Field::kExtinctionError, "extinction_error"},
    {Field::kVisibilityError, "visibility_error"},
    {Field::kO2Error, "o2_error"},
    {Field::kCoError, "co_error"},
    {Field::kCo2Error, "co2_error"},
}};
// Each field and its error estimate, at the same distance in the enumeration.
constexpr int kErrorOffset = static_cast<int>(Field::kTemperatureError) - static_cast<int>(Field::kTemperature);
// Where nothing calibrates a quantity, its estimate is this share of its rise over clean air (the
// [derivation] constants are engineering choices; physics.md 3.3) plus the temperature's error
// carried through the default slope.
constexpr double kDerivedRelativeError = 0.5;
constexpr double kCelsiusToKelvin = 273.15;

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

bool IsErrorField(Field field) { return static_cast<int>(field) >= static_cast<int>(Field::kTemperatureError); }

Field EstimatedField(Field field) {
  return IsErrorField(field) ? static_cast<Field>(static_cast<int>(field) - kErrorOffset) : field;
}

Field ErrorFieldOf(Field field) {
  return IsErrorField(field) ? field : static_cast<Field>(static_cast<int>(field) + kErrorOffset);
}

std::string_view FieldUnit(Field field) {
  switch (EstimatedField(field)) {
    case Field::kTemperature: return "C";
    case Field::kOpticalDensity:
    case Field::kExtinction: return "1/m";
    case Field::kVisibility: return "m";
    case Field::kO2:
    case Field::kCo2: return "%";
    case Field::kCo: return "ppm";
    default: break;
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
  switch (EstimatedField(f)) {
    case Field::kO2: return MeasuredQuantity::kO2;
    case Field::kCo: return MeasuredQuantity::kCo;
    case Field::kCo2: return MeasuredQuantity::kCo2;
    case Field::kOpticalDensity:
    case Field::kExtinction:
    case Field::kVisibility: return MeasuredQuantity::kSmoke;
    default: return std::nullopt;
  }
}

Result<FieldModel> FieldModel::Create(const Experiment& experiment, const FieldModelOptions& options) {
  auto derivation = DerivationParams::FromTable(experiment.info.derivation);
  if (!derivation.ok()) return derivation.status();
  // The trend method's scene (fire, ventilation, tunnel) from the experiment, unless the caller gave one.
  FieldModelOptions o = options;
  if (!o.interpolation.trend.scene.known)
    o.interpolation.trend.scene =
        SceneOf(experiment.info, derivation->ambient_temperature_c, derivation->heat_of_combustion_kj_kg);
  return internal::GuardAllocation([&]() -> Result<FieldModel> { return FieldModel(experiment, o, *derivation); });
}

FieldModel::FieldModel(const Experiment& e, FieldModelOptions o, DerivationParams d)
    : experiment_(&e), options_(o), derivation_(d), cache_(std::make_shared<InterpolationCache>()) {
  // Sensors logged together share their times: each distinct run of equal columns is merged once.
  const std::vector<double>* last = nullptr;
  for (const auto& s : e.sensors) {
    if (last != nullptr && *last == s.series.times_s) continue;
    last = &s.series.times_s;
    knots_s_.insert(knots_s_.end(), s.series.times_s.begin(), s.series.times_s.end());
  }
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
  // Between knots: only the quantities these fields need.
  return internal::PrepareMeasured(
      *experiment_, t_s, internal::MeasuredContext{options_.method, options_.interpolation, cache_, calibration_, derivation_},
      own);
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

FieldModel::ErrorBasis FieldModel::ErrorBasisAt(double t_s, const MeasuredFields& measured) const {
  // The rates of the data knot at or before t (the first after it before the record), kept by the
  // knot cache: a frame loop between two knots leaves sensors out once, not once a frame. The
  // live sites change only at knots (dropouts are bridged), so the knot's are t's.
  const auto after = std::upper_bound(knots_s_.begin(), knots_s_.end(), t_s);
  const auto knot =
      knots_s_.empty() ? nullptr : knot_cache_->At(after == knots_s_.begin() ? *after : *std::prev(after));
  ErrorBasis basis;
  if (knot && knot->temperature_error_rate) {
    basis.temperature_sites = knot->temperature_sites;
    basis.temperature_rate = knot->temperature_error_rate->Get();
  } else if (auto live = internal::LiveSamples(TemperatureSamples(*experiment_, t_s)); live.ok()) {
    basis.temperature_rate = internal::TemperatureErrorRate(options_.method, *live, options_.interpolation,
                                                            experiment_->info.tunnel.height_m);
    basis.temperature_sites = std::move(live).value();
  }
  for (std::size_t q = 0; q < kMeasuredQuantities; ++q) {
    if (!measured[q]) continue;
    const auto& at_knot = knot ? knot->measured[q] : nullptr;
    basis.quantity_rates[q] = (at_knot ? at_knot : measured[q])->error_rate();
  }
  return basis;
}

namespace {

// The derivative of a quantity's basis with respect to temperature (1 for the gases' dT).
double BasisSlope(MeasuredQuantity q, double temperature_c, const DerivationParams& p) {
  if (q != MeasuredQuantity::kSmoke) return 1.0;
  const double t_k = std::max(temperature_c + kCelsiusToKelvin, 1.0);
  return (p.ambient_temperature_c + kCelsiusToKelvin) / (t_k * t_k);
}

// The error estimates shared by points and grids: rate * distance for the temperature and each
// measured field, the calibrated correlation's residual plus the temperature's error through its
// slope where an own quantity has no live sensor now. `distances(sites, out)` fills distances.
template <typename Distances>
void FillErrors(const std::array<bool, kMeasuredQuantities>& own,
                const std::array<std::shared_ptr<const internal::MeasuredField>, kMeasuredQuantities>& measured,
                const Calibration& calibration, const DerivationParams& derivation, double t_s,
                const std::vector<PointSample>& temperature_sites, double temperature_rate,
                const std::array<double, kMeasuredQuantities>& quantity_rates,
                std::span<const float> temperature, const Distances& distances,
                std::vector<float>& temperature_error, std::array<std::vector<float>, kMeasuredQuantities>& out) {
  const std::size_t n = temperature.size();
  temperature_error.resize(n);
  distances(std::span<const PointSample>(temperature_sites), std::span<float>(temperature_error));
  for (float& e : temperature_error) e = internal::ToFieldValue(temperature_rate * e);
  for (std::size_t q = 0; q < kMeasuredQuantities; ++q) {
    out[q].clear();
    if (!own[q]) continue;
    out[q].resize(n);
    if (measured[q]) {
      distances(std::span<const PointSample>(measured[q]->live()), std::span<float>(out[q]));
      for (float& e : out[q]) e = internal::ToFieldValue(quantity_rates[q] * e);
      continue;
    }
    const CorrelationFit& fit = calibration[q].At(t_s);
    const auto quantity = static_cast<MeasuredQuantity>(q);
    for (std::size_t p = 0; p < n; ++p)
      out[q][p] = internal::ToFieldValue(fit.rms_residual + std::abs(fit.correlation.slope) *
                                                                BasisSlope(quantity, temperature[p], derivation) *
                                                                temperature_error[p]);
  }
}

}  // namespace

void FieldModel::ErrorsAt(double t_s, std::span<const Field> fields, const MeasuredFields& measured,
                          std::span<const Vec3> points, std::span<const float> temperature, ErrorValues& out) const {
  const ErrorBasis basis = ErrorBasisAt(t_s, measured);
  FillErrors(OwnValues(fields), measured, *calibration_, derivation_, t_s, basis.temperature_sites,
             basis.temperature_rate, basis.quantity_rates, temperature,
             [&](std::span<const PointSample> sites, std::span<float> d) { internal::NearestDistances(sites, points, d); },
             out.temperature, out.quantities);
}

void FieldModel::ErrorsOnGrid(double t_s, std::span<const Field> fields, const MeasuredFields& measured,
                              const GridSpec& grid, std::span<const float> temperature, ErrorValues& out) const {
  const ErrorBasis basis = ErrorBasisAt(t_s, measured);
  FillErrors(OwnValues(fields), measured, *calibration_, derivation_, t_s, basis.temperature_sites,
             basis.temperature_rate, basis.quantity_rates, temperature,
             [&](std::span<const PointSample> sites, std::span<float> d) { internal::NearestDistances(sites, grid, d); },
             out.temperature, out.quantities);
}

void FieldModel::DeriveWith(std::span<const Field> fields, std::span<const float> temperature,
                            const QuantityValues& quantities, const ErrorValues* errors,
                            std::vector<std::span<float>> out) const {
  const std::size_t n = temperature.size();
  const auto& th = experiment_->info.thresholds;
  const auto index = [](MeasuredQuantity q) { return static_cast<std::size_t>(q); };
  const auto& o2 = quantities[index(MeasuredQuantity::kO2)];
  const auto& co = quantities[index(MeasuredQuantity::kCo)];
  const auto& co2 = quantities[index(MeasuredQuantity::kCo2)];
  const auto& smoke = quantities[index(MeasuredQuantity::kSmoke)];
  const bool any_error = errors && std::any_of(fields.begin(), fields.end(), IsErrorField);
  // The values (the frame loop's hot path, kept free of the estimates' work).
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
        default: continue;  // an error estimate: the pass below
      }
      out[f][p] = Clamp(v);
    }
  }
  if (!any_error) return;
  // The estimates: an own quantity's from ErrorsAt, the others' from the default derivation.
  const Calibration& cal = *calibration_;
  for (std::size_t p = 0; p < n; ++p) {
    const DerivedAir air = DeriveFromTemperature(temperature[p], derivation_);
    const double k = std::max(0.0, smoke.empty() ? air.extinction_per_m : double{smoke[p]});
    const double e_t = errors->temperature.empty() ? 0.0 : double{errors->temperature[p]};
    auto own_or_derived = [&](MeasuredQuantity q, double rise) {
      const auto& own = errors->quantities[index(q)];
      if (!own.empty()) return double{own[p]};
      return kDerivedRelativeError * std::abs(rise) +
             std::abs(cal[index(q)].default_correlation.slope) * BasisSlope(q, temperature[p], derivation_) * e_t;
    };
    const double e_k = own_or_derived(MeasuredQuantity::kSmoke, air.extinction_per_m);
    for (std::size_t f = 0; f < fields.size(); ++f) {
      if (out[f].empty() || !IsErrorField(fields[f])) continue;
      double v = 0;
      switch (fields[f]) {
        case Field::kTemperatureError: v = e_t; break;
        case Field::kO2Error: v = own_or_derived(MeasuredQuantity::kO2, derivation_.ambient_o2_pct - air.o2_pct); break;
        case Field::kCoError: v = own_or_derived(MeasuredQuantity::kCo, air.co_ppm); break;
        case Field::kCo2Error: v = own_or_derived(MeasuredQuantity::kCo2, air.co2_pct - derivation_.ambient_co2_pct); break;
        case Field::kExtinctionError: v = e_k; break;
        case Field::kOpticalDensityError: v = e_k / std::numbers::ln10; break;
        case Field::kVisibilityError: {
          // S = C / max(K, C / S_max): dS/dK = -C / K^2 where K sets it; no more than the cap.
          const double floor_k = th.visibility_factor / th.max_visibility_m;
          const double kk = std::max(k, floor_k);
          v = std::min(th.max_visibility_m, th.visibility_factor * e_k / (kk * kk));
          break;
        }
        default: break;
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
  const MeasuredFields measured = MeasuredAt(t_s, fields);
  TS_RETURN_IF_ERROR(QuantitiesAt(t_s, fields, measured, points, t_float, quantities));
  ErrorValues errors;
  if (std::any_of(fields.begin(), fields.end(), IsErrorField)) ErrorsAt(t_s, fields, measured, points, t_float, errors);
  DeriveWith(fields, t_float, quantities, &errors, out);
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
  thread_local ErrorValues errors;
  const MeasuredFields measured = MeasuredAt(t_s, fields);
  TS_RETURN_IF_ERROR(QuantitiesOnGrid(t_s, fields, measured, grid, temperature, quantities));
  const bool estimates = std::any_of(fields.begin(), fields.end(), IsErrorField);
  if (estimates) ErrorsOnGrid(t_s, fields, measured, grid, temperature, errors);
  DeriveWith(fields, temperature, quantities, estimates ? &errors : nullptr, spans);
  return Status::Ok();
}

Result<FieldModel::Instant> FieldModel::InstantAt(double t_s, std::span<const Field> fields,
                                                  std::span<const Vec3> points) const {
  return internal::GuardAllocation([&]() -> Result<Instant> {
    Instant out;
    const auto knot = knot_cache_->At(t_s);
    if (knot && knot->pile) {  // InterpolateAt's pile (and trend over pile) path, already prepared
      TS_RETURN_IF_ERROR(internal::CheckPoints(points));
      out.temperature.reserve(points.size());
      for (const Vec3& p : points) out.temperature.push_back(*knot->pile->At(p));
      if (knot->flame) knot->flame->Apply(points, out.temperature);
    } else {
      auto temperature = InterpolateAt(options_.method, knot ? knot->temperature : TemperatureSamples(*experiment_, t_s),
                                       points, options_.interpolation, cache_.get());
      if (!temperature.ok()) return temperature.status();
      out.temperature = std::move(temperature).value();
    }
    const std::vector<float> t_float(out.temperature.begin(), out.temperature.end());
    const MeasuredFields measured = knot ? knot->measured : MeasuredAt(t_s, fields);
    TS_RETURN_IF_ERROR(QuantitiesAt(t_s, fields, measured, points, t_float, out.quantities));
    if (std::any_of(fields.begin(), fields.end(), IsErrorField))
      ErrorsAt(t_s, fields, measured, points, t_float, out.errors);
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
  split(whole.errors.temperature, tail.errors.temperature);
  for (std::size_t q = 0; q < whole.quantities.size(); ++q) {
    split(whole.quantities[q], tail.quantities[q]);
    split(whole.errors.quantities[q], tail.errors.quantities[q]);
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
    // A long walk runs in pieces: another client's request may go first, a cancelled one stops.
    if (!Checkpoint()) return Cancelled();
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
      auto blend = [&](std::vector<float>& a, const std::vector<float>& b) {
        if (!a.empty() && b.size() == a.size()) a[i] = static_cast<float>((1 - w) * a[i] + w * b[i]);
      };
      for (std::size_t q = 0; q < q_a.size(); ++q) {
        blend(q_a[q], q_b[q]);
        blend(at_a.errors.quantities[q], at_b.errors.quantities[q]);
      }
      blend(at_a.errors.temperature, at_b.errors.temperature);
    }
    std::vector<std::vector<float>> buffers(fields.size(), std::vector<float>(group.size()));
    std::vector<std::span<float>> out(buffers.begin(), buffers.end());
    DeriveWith(fields, temperature, q_a, &at_a.errors, out);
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

Conditions FieldModel::Ambient() const {
  return {derivation_.ambient_temperature_c, derivation_.ambient_o2_pct, 0, derivation_.ambient_co2_pct, 0,
          experiment_->info.thresholds.max_visibility_m};
}

Result<PointValues> FieldModel::AlongWalk(std::span<const TimedPoint> walk, std::span<const Field> fields) const {
  std::vector<double> times;
  std::vector<Vec3> points;
  for (const auto& p : walk) {
    times.push_back(p.time_s);
    points.push_back(p.position);
  }
  return AtEach(times, fields, points);
}

std::vector<Conditions> FieldModel::ConditionsAlong(std::span<const TimedPoint> walk) const {
  std::vector<Conditions> out(walk.size(), Ambient());
  auto v = AlongWalk(walk, kDoseFields);
  if (!v.ok()) return out;
  for (std::size_t i = 0; i < walk.size(); ++i)
    out[i] = {(*v)[0][i], (*v)[1][i], (*v)[2][i], (*v)[3][i], (*v)[4][i], (*v)[5][i]};
  return out;
}

FieldModel::ConditionsBand FieldModel::BandAlong(std::span<const TimedPoint> walk, double sigmas) const {
  // The dose fields (kDoseFields' order), then their error estimates in the same order.
  constexpr Field kBandFields[] = {Field::kTemperature,      Field::kO2,      Field::kCo,      Field::kCo2,
                                   Field::kOpticalDensity,   Field::kVisibility, Field::kTemperatureError,
                                   Field::kO2Error,          Field::kCoError, Field::kCo2Error,
                                   Field::kOpticalDensityError, Field::kVisibilityError};
  const std::vector<Conditions> ambient(walk.size(), Ambient());
  ConditionsBand band{ambient, ambient, ambient};
  auto v = AlongWalk(walk, kBandFields);
  if (!v.ok()) return band;
  const double k = std::isfinite(sigmas) ? std::max(0.0, sigmas) : 1.0;
  const double max_visibility = experiment_->info.thresholds.max_visibility_m;
  for (std::size_t i = 0; i < walk.size(); ++i) {
    const auto at = [&](std::size_t f) { return (*v)[f][i]; };
    band.expected[i] = {at(0), at(1), at(2), at(3), at(4), at(5)};
    // Each input moved by k of its errors, towards more harm (high) and less (low), kept physical.
    for (const double side : {1.0, -1.0}) {
      Conditions& c = side > 0 ? band.high[i] : band.low[i];
      c.temperature_c = at(0) + side * k * at(6);
      c.o2_pct = std::clamp(at(1) - side * k * at(7), 0.0, std::max(at(1), derivation_.ambient_o2_pct));
      c.co_ppm = std::max(0.0, at(2) + side * k * at(8));
      c.co2_pct = std::clamp(at(3) + side * k * at(9), std::min(at(3), derivation_.ambient_co2_pct), 100.0);
      c.optical_density_per_m = std::max(0.0, at(4) + side * k * at(10));
      c.visibility_m = std::clamp(at(5) - side * k * at(11), 0.0, max_visibility);
    }
  }
  return band;
}

}  // namespace ts::core
