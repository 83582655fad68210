// The experiment model: what an imported experiment is, independent of any file format, database
// or wire encoding. Plain values: copyable, no I/O, no shared state (safe to read from many threads).
//
// Conventions (architecture.md): x along the tunnel from the upstream portal, y across from the
// centreline, z up from the road, metres; temperature in degC, O2/CO2 in %, CO in ppm, optical
// density and extinction coefficient in 1/m, time in seconds from the start of the record.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ts::core {

struct Vec3 {
  double x = 0, y = 0, z = 0;
  friend bool operator==(const Vec3&, const Vec3&) = default;
};

enum class SensorKind {
  kThermocouple,
  kGasAnalyser,
  kSmokeMeter,
  kVelocityProbe,
  kHeatFluxGauge,
  kPlateThermometer,
};

enum class Quantity {
  kTemperature,            // degC
  kO2,                     // %
  kCo2,                    // %
  kCo,                     // ppm
  kOpticalDensity,         // 1/m
  kExtinctionCoefficient,  // 1/m
  kVelocity,               // m/s
  kHeatFlux,               // kW/m2
};

// The names used in bundles, SQL, the wire and the CLI ("thermocouple", "co2", ...).
std::string_view KindName(SensorKind kind);
std::string_view QuantityName(Quantity quantity);
// The one unit FORMAT.md allows for a quantity ("C", "%", "ppm", "1/m", "m/s", "kW/m2").
std::string_view UnitOf(Quantity quantity);
std::optional<SensorKind> ParseKind(std::string_view name);
std::optional<Quantity> ParseQuantity(std::string_view name);
// Whether a kind of instrument can measure a quantity (a thermocouple measures temperature ...).
bool KindMeasures(SensorKind kind, Quantity quantity);

struct Tunnel {
  double length_m = 0;
  double width_m = 0;
  double height_m = 0;
  std::string cross_section = "rectangular";
  // 0 <= x <= L, -W/2 <= y <= W/2, 0 <= z <= H, with `tolerance_m` of slack.
  bool Contains(const Vec3& p, double tolerance_m = 1e-9) const;
};

struct FireSource {
  Vec3 base_centre;               // centre of the box's base, m
  Vec3 size_m;                    // extent along x, y, z, m
  std::optional<double> peak_hrr_kw;
  // Experiment time of ignition ([fire] ignition_s); absent: the record's first sample (IgnitionTime).
  std::optional<double> ignition_s = std::nullopt;
};

struct Ventilation {
  std::string kind = "none";      // longitudinal, transverse, natural, none
  std::optional<double> velocity_m_s;  // + means towards +x
  std::string direction = "+x";   // "+x" or "-x"
};

// The defaults an experiment.toml without [thresholds] gets (physics.md: C = 3 for light-reflecting
// signs, sight capped at 30 m).
inline constexpr double kDefaultVisibilityFactor = 3.0;
inline constexpr double kDefaultMaxVisibilityM = 30.0;

struct Thresholds {
  double fire_temperature_c = 400.0;                   // above: drawn as flame
  double visibility_factor = kDefaultVisibilityFactor;  // C in S = C/K
  double max_visibility_m = kDefaultMaxVisibilityM;
};

struct Range {
  double min = 0, max = 0;
  friend bool operator==(const Range&, const Range&) = default;
};

// Everything about an experiment except its time series.
struct ExperimentInfo {
  std::string name;         // unique key: [a-z0-9_-]+
  std::string title;
  std::string description;
  std::string source;
  std::string scale = "full";  // "full" or "model"
  double scale_factor = 1.0;   // model scale 1:N stores N
  Tunnel tunnel;
  FireSource fire;
  Ventilation ventilation;
  Thresholds thresholds;
  std::map<std::string, Range> ranges;      // e.g. "temperature_c" -> [0, 1000]
  std::map<std::string, double> derivation; // e.g. "ambient_temperature_c" -> 20
};

// A sampled time series. times_s strictly increasing; values[i] belongs to times_s[i]; a missing
// sample (dropout) is NaN, never zero.
struct Series {
  std::vector<double> times_s;
  std::vector<float> values;
};

struct Sensor {
  std::string id;
  SensorKind kind = SensorKind::kThermocouple;
  Quantity quantity = Quantity::kTemperature;
  Vec3 position;
  Series series;
};

// A quantity of the whole experiment (signals.csv), e.g. "hrr_kw".
struct Signal {
  std::string name;
  Series series;
};

struct Experiment {
  ExperimentInfo info;
  std::vector<Sensor> sensors;
  std::vector<Signal> signals;
};

// The record's time span: the first and last sample time of any sensor (signals are not sensors);
// {0, 0} when no sensor has a sample. What the store keeps as start/end, the metadata reports and
// the default departure of a dose is.
Range RecordSpan(const Experiment& experiment);

// When the fire was lit, in experiment time: [fire] ignition_s, else the record's first sample.
// Analyses line experiments up on the time since it (issue 18).
double IgnitionTime(const Experiment& experiment);

}  // namespace ts::core
