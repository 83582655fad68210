#include "ts/core/field_model.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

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

// The measured groups that can replace derived values.
enum class Group { kO2, kCo, kCo2, kSmoke };
constexpr int kGroups = 4;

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

// Live measured samples of a group at t; smoke is expressed as the extinction coefficient.
std::vector<PointSample> MeasuredSamples(const Experiment& e, Group g, double t) {
  switch (g) {
    case Group::kO2: return SamplesAt(e.sensors, Quantity::kO2, t);
    case Group::kCo: return SamplesAt(e.sensors, Quantity::kCo, t);
    case Group::kCo2: return SamplesAt(e.sensors, Quantity::kCo2, t);
    case Group::kSmoke: {
      auto k = SamplesAt(e.sensors, Quantity::kExtinctionCoefficient, t);
      for (auto s : SamplesAt(e.sensors, Quantity::kOpticalDensity, t)) {
        s.value *= std::numbers::ln10;
        k.push_back(s);
      }
      return k;
    }
  }
  return {};
}

double Distance(const Vec3& a, const Vec3& b) { return std::hypot(a.x - b.x, a.y - b.y, a.z - b.z); }

// A measured group spread over the query points: IDW values and distances to the nearest sensor.
struct Spread {
  bool present = false;
  std::vector<float> value, nearest_m;
};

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

double FieldModel::radius_m() const {
  return options_.measured_radius_m > 0 ? options_.measured_radius_m
                                        : std::max(experiment_->info.tunnel.height_m, 1e-6);
}

void FieldModel::Derive(double t_s, std::span<const Field> fields, std::span<const Vec3> points,
                        std::span<const float> temperature, std::vector<std::span<float>> out) const {
  const std::size_t n = temperature.size();
  std::array<Spread, kGroups> spread;
  for (Field f : fields) {
    const auto g = GroupOf(f);
    if (!g || spread[static_cast<int>(*g)].present) continue;
    auto samples = MeasuredSamples(*experiment_, *g, t_s);
    if (samples.empty()) continue;
    auto values = InterpolateAt(InterpolationMethod::kIdw, samples, points);
    if (!values.ok()) continue;  // no finite measured sample: derived values stand
    Spread& s = spread[static_cast<int>(*g)];
    s.present = true;
    s.value.assign(values->begin(), values->end());
    s.nearest_m.resize(n);
    for (std::size_t p = 0; p < n; ++p) {
      double d = std::numeric_limits<double>::infinity();
      for (const auto& m : samples)
        if (std::isfinite(m.value)) d = std::min(d, Distance(points[p], m.position));
      s.nearest_m[p] = static_cast<float>(d);
    }
  }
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
                                   options_.interpolation);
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

Result<GridValues> FieldModel::OnGrid(double t_s, std::span<const Field> fields, const GridSpec& grid) const {
  if (!std::isfinite(t_s)) return Status::InvalidArgument("t: must be a finite time");
  GridValues out;
  out.nearest_sensor_m = {grid, std::vector<float>(grid.size())};
  std::vector<float> temperature(grid.size());
  TS_RETURN_IF_ERROR(InterpolateInto(options_.method, TemperatureSamples(*experiment_, t_s), grid,
                                     options_.interpolation, temperature, out.nearest_sensor_m.values));
  const bool derived = std::any_of(fields.begin(), fields.end(), [](Field f) { return f != Field::kTemperature; });
  out.fields.resize(fields.size());
  std::vector<std::span<float>> spans(fields.size());
  for (std::size_t f = 0; f < fields.size(); ++f) {
    out.fields[f].grid = grid;
    if (fields[f] == Field::kTemperature) {
      out.fields[f].values = temperature;
    } else {
      out.fields[f].values.resize(grid.size());
      spans[f] = out.fields[f].values;
    }
  }
  if (!derived) return out;
  // The measured spread needs positions; only grids that ask for derived fields build them.
  std::vector<Vec3> points;
  points.reserve(grid.size());
  for (int i = 0; i < grid.nx; ++i)
    for (int j = 0; j < grid.ny; ++j)
      for (int k = 0; k < grid.nz; ++k) points.push_back(grid.Point(i, j, k));
  Derive(t_s, fields, points, temperature, spans);
  return out;
}

Conditions FieldModel::ConditionsAt(double t_s, const Vec3& position) const {
  static constexpr Field kDoseFields[] = {Field::kTemperature, Field::kO2,         Field::kCo,
                                          Field::kCo2,         Field::kOpticalDensity, Field::kVisibility};
  Conditions c{derivation_.ambient_temperature_c, derivation_.ambient_o2_pct, 0, derivation_.ambient_co2_pct, 0,
               experiment_->info.thresholds.max_visibility_m};
  auto v = At(t_s, kDoseFields, std::span<const Vec3>(&position, 1));
  if (!v.ok()) return c;
  return {(*v)[0][0], (*v)[1][0], (*v)[2][0], (*v)[3][0], (*v)[4][0], (*v)[5][0]};
}

}  // namespace ts::core
