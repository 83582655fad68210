#include "ts/core/experiment.h"

#include <algorithm>
#include <array>
#include <limits>
#include <utility>

namespace ts::core {
namespace {

constexpr std::array<std::pair<SensorKind, std::string_view>, 6> kKindNames{{
    {SensorKind::kThermocouple, "thermocouple"},
    {SensorKind::kGasAnalyser, "gas_analyser"},
    {SensorKind::kSmokeMeter, "smoke_meter"},
    {SensorKind::kVelocityProbe, "velocity_probe"},
    {SensorKind::kHeatFluxGauge, "heat_flux_gauge"},
    {SensorKind::kPlateThermometer, "plate_thermometer"},
}};

struct QuantityEntry {
  Quantity quantity;
  std::string_view name;
  std::string_view unit;
};
constexpr std::array<QuantityEntry, 8> kQuantities{{
    {Quantity::kTemperature, "temperature", "C"},
    {Quantity::kO2, "o2", "%"},
    {Quantity::kCo2, "co2", "%"},
    {Quantity::kCo, "co", "ppm"},
    {Quantity::kOpticalDensity, "optical_density", "1/m"},
    {Quantity::kExtinctionCoefficient, "extinction_coefficient", "1/m"},
    {Quantity::kVelocity, "velocity", "m/s"},
    {Quantity::kHeatFlux, "heat_flux", "kW/m2"},
}};

}  // namespace

std::string_view KindName(SensorKind kind) {
  for (const auto& [k, name] : kKindNames)
    if (k == kind) return name;
  return "unknown";
}

std::string_view QuantityName(Quantity quantity) {
  for (const auto& e : kQuantities)
    if (e.quantity == quantity) return e.name;
  return "unknown";
}

std::string_view UnitOf(Quantity quantity) {
  for (const auto& e : kQuantities)
    if (e.quantity == quantity) return e.unit;
  return "";
}

std::optional<SensorKind> ParseKind(std::string_view name) {
  for (const auto& [k, n] : kKindNames)
    if (n == name) return k;
  return std::nullopt;
}

std::optional<Quantity> ParseQuantity(std::string_view name) {
  for (const auto& e : kQuantities)
    if (e.name == name) return e.quantity;
  return std::nullopt;
}

bool KindMeasures(SensorKind kind, Quantity q) {
  switch (kind) {
    case SensorKind::kThermocouple:
    case SensorKind::kPlateThermometer:
      return q == Quantity::kTemperature;
    case SensorKind::kGasAnalyser:
      return q == Quantity::kO2 || q == Quantity::kCo2 || q == Quantity::kCo;
    case SensorKind::kSmokeMeter:
      return q == Quantity::kOpticalDensity || q == Quantity::kExtinctionCoefficient;
    case SensorKind::kVelocityProbe:
      return q == Quantity::kVelocity;
    case SensorKind::kHeatFluxGauge:
      return q == Quantity::kHeatFlux;
  }
  return false;
}

bool Tunnel::Contains(const Vec3& p, double tol) const {
  return p.x >= -tol && p.x <= length_m + tol && p.y >= -width_m / 2 - tol && p.y <= width_m / 2 + tol &&
         p.z >= -tol && p.z <= height_m + tol;
}

Range RecordSpan(const Experiment& experiment) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  for (const Sensor& s : experiment.sensors) {
    if (s.series.times_s.empty()) continue;
    lo = std::min(lo, s.series.times_s.front());
    hi = std::max(hi, s.series.times_s.back());
  }
  if (lo > hi) return {0, 0};
  return {lo, hi};
}

double IgnitionTime(const Experiment& experiment) {
  return experiment.info.fire.ignition_s.value_or(RecordSpan(experiment).min);
}

}  // namespace ts::core
