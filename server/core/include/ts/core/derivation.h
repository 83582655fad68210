// Gas concentrations and smoke derived from temperature (physics.md section 3): the energy and
// oxygen balance of a well-mixed tunnel section. O2, CO2 and CO are linear in the temperature rise;
// optical density goes as dT / T. Every constant is a parameter with the defaults of physics.md 3.3
// (engineering choices: Ingason's fitted constants could not be found), settable per experiment in
// experiment.toml's [derivation]. Pure and thread-safe; finite output for any input.
#pragma once

#include <map>
#include <string>

#include "ts/status.h"

namespace ts::core {

struct DerivationParams {
  double ambient_temperature_c = 20.0;
  double specific_heat_kj_kg_k = 1.0;       // c_p
  double oxygen_energy_kj_kg = 13100.0;     // E, heat released per kg O2 consumed
  double heat_fraction = 1.0;               // chi, share of the HRR still in the gas
  double co2_per_o2 = 1.0;                  // r_C, mol CO2 per mol O2 (1 wood, 7/11 heptane)
  double co_co2_ratio = 0.02;               // f_CO, molar CO/CO2
  double mass_extinction_m2_kg = 8700.0;    // K_m
  double soot_yield = 0.015;                // y_s, kg soot per kg fuel
  double heat_of_combustion_kj_kg = 12400.0;// dH_c
  double ambient_density_kg_m3 = 1.2;       // rho_0
  double ambient_o2_pct = 20.95;
  double ambient_co2_pct = 0.04;

  // The defaults overridden by an experiment's [derivation] table. kInvalidArgument naming an
  // unknown key or a value out of range (non-positive where a positive is needed).
  static Result<DerivationParams> FromTable(const std::map<std::string, double>& table);
};

struct DerivedAir {
  double o2_pct = 20.95;
  double co2_pct = 0.04;
  double co_ppm = 0;
  double extinction_per_m = 0;       // K, natural base
  double optical_density_per_m = 0;  // D = K / ln 10
};

// The air at gas temperature `temperature_c`. A temperature at or below ambient (or NaN) gives
// ambient air; O2 never goes below 0.
DerivedAir DeriveFromTemperature(double temperature_c, const DerivationParams& params);

// Local visibility C / max(K, C / max_visibility_m) in metres (physics.md decision 4).
double LocalVisibility(double extinction_per_m, double visibility_factor, double max_visibility_m);

}  // namespace ts::core
