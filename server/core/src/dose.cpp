#include "ts/core/dose.h"

#include <algorithm>
#include <cmath>

namespace ts::core {
namespace {

// CO coefficient per minute and ppm^1.036: 3.317e-5 * RMV / D (Purser), with the seed's rounded
// light-work value 2.764e-5 and FDS's own constants.
double CoCoefficient(const DoseOptions& o) {
  if (o.mode == DoseMode::kFds) {
    switch (o.activity) {
      case Activity::kRest: return 0.70486250e-5;
      case Activity::kLight: return 2.7641667e-5;
      case Activity::kHeavy: return 8.2925e-5;
    }
  }
  switch (o.activity) {
    case Activity::kRest: return 3.317e-5 * 8.5 / 40.0;
    case Activity::kLight: return 2.764e-5;
    case Activity::kHeavy: return 3.317e-5 * 50.0 / 20.0;
  }
  return 2.764e-5;
}

double Finite(double v, double fallback) { return std::isfinite(v) ? v : fallback; }

}  // namespace

DoseRates RatesPerMinute(const Exposure& e, const DoseOptions& o) {
  // physics.md 1.6: clamp CO >= 0, CO2 >= 0, O2 to [0, 20.9]; NaN reads as clean air.
  const double co = std::max(Finite(e.co_ppm, 0.0), 0.0);
  const double co2 = std::max(Finite(e.co2_pct, 0.0), 0.0);
  const double o2 = std::clamp(Finite(e.o2_pct, 20.9), 0.0, 20.9);
  const double t = Finite(e.temperature_c, 20.0);

  double hv = std::exp(0.1903 * co2 + 2.0004) / 7.1;
  if (o.mode == DoseMode::kFds && co2 <= 0) hv = 1.0;
  if (o.cap_hyperventilation) hv = std::min(hv, 2.8);
  const double f_co = CoCoefficient(o) * std::pow(co, 1.036);
  double f_o2 = 1.0 / std::exp(8.13 - 0.54 * (20.9 - o2));
  if (o.mode == DoseMode::kFds && o2 >= 20.0) f_o2 = 0;

  DoseRates r;
  r.gas = f_co * hv + f_o2;
  if (o.mode == DoseMode::kSeed) {
    r.co2 = 1.0 / std::exp(6.1623 - 0.5189 * co2);
    // Rate 0 at or below 0 degC, where T^-3.4 is infinite or undefined (physics.md 1.6 item 3).
    if (t > 0) r.heat = o.clothed ? std::pow(t, 3.61) / 4.1e8 : std::pow(t, 3.4) / 5e7;
  }
  // exp overflow at absurd CO2 is the only way to leave the finite range.
  auto finite = [](double v) { return std::isfinite(v) ? v : 1e300; };
  return {finite(r.gas), finite(r.co2), finite(r.heat)};
}

std::string_view DoseFactorName(DoseFactor f) {
  switch (f) {
    case DoseFactor::kGas: return "gas";
    case DoseFactor::kCo2: return "co2";
    case DoseFactor::kHeat: return "heat";
  }
  return "gas";
}

double DoseTotals::fed() const { return std::max({gas, co2, heat}); }

DoseFactor DoseTotals::governing() const {
  if (gas >= co2 && gas >= heat) return DoseFactor::kGas;
  return co2 >= heat ? DoseFactor::kCo2 : DoseFactor::kHeat;
}

void DoseAccumulator::Sum::Add(double v) {
  const double t = sum + v;
  compensation += std::abs(sum) >= std::abs(v) ? (sum - t) + v : (v - t) + sum;
  sum = t;
}

void DoseAccumulator::AddTrapezoid(const DoseRates& a, const DoseRates& b, double dt_min) {
  gas_.Add(0.5 * (a.gas + b.gas) * dt_min);
  co2_.Add(0.5 * (a.co2 + b.co2) * dt_min);
  heat_.Add(0.5 * (a.heat + b.heat) * dt_min);
}

void DoseAccumulator::AddConstant(const DoseRates& r, double dt_min) {
  gas_.Add(r.gas * dt_min);
  co2_.Add(r.co2 * dt_min);
  heat_.Add(r.heat * dt_min);
}

DoseTotals DoseAccumulator::totals() const { return {gas_.value(), co2_.value(), heat_.value()}; }

}  // namespace ts::core
