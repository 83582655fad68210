// Purser's fractional effective dose (physics.md section 1): the per-minute rates of the three
// factors (gas: CO with CO2 hyperventilation plus hypoxia; CO2 asphyxia; convected heat) and a
// compensated accumulator. Pure and thread-safe; never returns NaN or infinity for any input
// (inputs are clamped as physics.md 1.6 requires; NaN inputs count as clean air).
#pragma once

#include <string_view>

namespace ts::core {

// seed: the SP report's eqs 1-7, no gating, heat included. fds: FDS's FED (CO coefficient by
// activity, HV = 1 without CO2, hypoxia off at >= 20 % O2, no CO2 or heat factor).
enum class DoseMode { kSeed, kFds };
enum class Activity { kRest, kLight, kHeavy };

struct Exposure {
  double co_ppm = 0;
  double co2_pct = 0.04;
  double o2_pct = 20.9;
  double temperature_c = 20;
};

struct DoseOptions {
  DoseMode mode = DoseMode::kSeed;
  Activity activity = Activity::kLight;
  bool clothed = false;               // heat: 4.1e8 T^-3.61 instead of 5e7 T^-3.4
  bool cap_hyperventilation = false;  // Purser's RMV x VCO2 <= 70 L/min, i.e. HV <= 2.8 (off by default)
};

// Per-minute dose rates of each factor.
struct DoseRates {
  double gas = 0;   // F_IN: F_CO * V_CO2 + F_O2
  double co2 = 0;   // F_ICO2
  double heat = 0;  // F_Iconv
};

DoseRates RatesPerMinute(const Exposure& exposure, const DoseOptions& options);

enum class DoseFactor { kGas, kCo2, kHeat };
std::string_view DoseFactorName(DoseFactor factor);  // "gas", "co2", "heat"

// The accumulated dose of each factor; the dose is the largest.
struct DoseTotals {
  double gas = 0, co2 = 0, heat = 0;
  double fed() const;
  DoseFactor governing() const;
};

// Accumulates the three factors with Neumaier-compensated sums, so that a million tiny steps add
// up to the same total as one large step. Not thread-safe (a value type).
class DoseAccumulator {
 public:
  // Adds the trapezoid of two rates over `dt_min` minutes.
  void AddTrapezoid(const DoseRates& a, const DoseRates& b, double dt_min);
  // Adds `rates` over `dt_min` minutes (the seed's right-endpoint rule when `rates` is the
  // interval's end).
  void AddConstant(const DoseRates& rates, double dt_min);
  DoseTotals totals() const;

 private:
  struct Sum {
    double sum = 0, compensation = 0;
    void Add(double v);
    double value() const { return sum + compensation; }
  };
  Sum gas_, co2_, heat_;
};

}  // namespace ts::core
