#include "ts/core/derivation.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ts::core {
namespace {

constexpr double kMolarMassAir = 28.95;  // g/mol
constexpr double kMolarMassO2 = 32.0;
constexpr double kCelsiusToKelvin = 273.15;

}  // namespace

Result<DerivationParams> DerivationParams::FromTable(const std::map<std::string, double>& table) {
  DerivationParams p;
  struct Field {
    const char* key;
    double* value;
    bool positive;  // must be > 0; otherwise >= 0 (or any, for the ambient temperature)
  };
  const Field fields[] = {
      {"ambient_temperature_c", &p.ambient_temperature_c, false},
      {"specific_heat_kj_kg_k", &p.specific_heat_kj_kg_k, true},
      {"oxygen_energy_kj_kg", &p.oxygen_energy_kj_kg, true},
      {"heat_fraction", &p.heat_fraction, true},
      {"co2_per_o2", &p.co2_per_o2, false},
      {"co_co2_ratio", &p.co_co2_ratio, false},
      {"mass_extinction_m2_kg", &p.mass_extinction_m2_kg, false},
      {"soot_yield", &p.soot_yield, false},
      {"heat_of_combustion_kj_kg", &p.heat_of_combustion_kj_kg, true},
      {"ambient_density_kg_m3", &p.ambient_density_kg_m3, true},
      {"ambient_o2_pct", &p.ambient_o2_pct, false},
      {"ambient_co2_pct", &p.ambient_co2_pct, false},
  };
  for (const auto& [key, value] : table) {
    // Captured through a named reference: clang before 16 cannot capture a structured binding.
    const Field* f =
        std::find_if(std::begin(fields), std::end(fields), [&k = key](const Field& x) { return k == x.key; });
    if (f == std::end(fields)) return Status::InvalidArgument("[derivation] " + key + ": unknown parameter");
    if (!std::isfinite(value)) return Status::InvalidArgument("[derivation] " + key + ": must be a finite number");
    const bool is_temperature = f->value == &p.ambient_temperature_c;
    if (f->positive ? value <= 0 : (!is_temperature && value < 0))
      return Status::InvalidArgument("[derivation] " + key + ": must be " + (f->positive ? "positive" : ">= 0"));
    *f->value = value;
  }
  return p;
}

DerivedAir DeriveFromTemperature(double temperature_c, const DerivationParams& p) {
  DerivedAir air{p.ambient_o2_pct, p.ambient_co2_pct, 0, 0, 0};
  if (!std::isfinite(temperature_c)) return air;
  const double rise = std::max(0.0, temperature_c - p.ambient_temperature_c);  // cold-side noise clamps to 0
  if (rise == 0) return air;
  // Oxygen consumed per unit mass of gas, as a volume fraction: (M_air/M_O2) c_p dT / (chi E).
  const double o2_drop_pct =
      100.0 * (kMolarMassAir / kMolarMassO2) * p.specific_heat_kj_kg_k * rise / (p.heat_fraction * p.oxygen_energy_kj_kg);
  const double consumed = std::min(o2_drop_pct, p.ambient_o2_pct);  // O2 never below 0
  air.o2_pct = p.ambient_o2_pct - consumed;
  const double co2_rise_pct = p.co2_per_o2 * consumed;
  air.co2_pct = p.ambient_co2_pct + co2_rise_pct;
  air.co_ppm = p.co_co2_ratio * co2_rise_pct * 1e4;
  // Soot per unit volume: the gas density rho0 T0 / T brings the 1/T factor.
  const double t0_k = p.ambient_temperature_c + kCelsiusToKelvin;
  const double t_k = temperature_c + kCelsiusToKelvin;
  air.extinction_per_m = p.mass_extinction_m2_kg * p.soot_yield * p.ambient_density_kg_m3 * t0_k *
                         p.specific_heat_kj_kg_k * rise / (p.heat_fraction * p.heat_of_combustion_kj_kg * t_k);
  air.optical_density_per_m = air.extinction_per_m / std::numbers::ln10;
  return air;
}

double LocalVisibility(double k, double c, double max_visibility_m) {
  const double floor_k = c / max_visibility_m;
  const double kk = std::isfinite(k) ? std::max(k, floor_k) : floor_k;
  return c / kk;
}

}  // namespace ts::core
