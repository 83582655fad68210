// Tunnel-fire correlations (physics.md section 4) and the synthetic field built from them (4.7):
// maximum ceiling excess temperature, critical velocity and back-layering, longitudinal decay,
// vertical profile, design-fire HRR curve, Froude scaling. Used as analytic ground truth in tests
// and benchmarks. Units: Q in kW, u in m/s, lengths in m, temperatures in K (differences) or degC.
// Pure and thread-safe.
#pragma once

#include "ts/core/experiment.h"

namespace ts::core {

struct AmbientAir {
  double density_kg_m3 = 1.2;
  double specific_heat_kj_kg_k = 1.0;
  double temperature_k = 293.15;
  double gravity_m_s2 = 9.81;
};

// Li, Lei & Ingason (2011): w* from the convective HRR (0.7 Q), the regime by V' = u / w*, and the
// 1350 K cap of Li & Ingason (2012).
struct CeilingMax {
  double w_star_m_s = 0;
  double v_prime = 0;
  double raw_excess_k = 0;
  double excess_k = 0;  // capped
};
CeilingMax MaxCeilingExcess(double q_kw, double u_m_s, double b_fo_m, double h_ef_m, const AmbientAir& air = {});

// Kurioka et al. (2003); u > 0.
double KuriokaMaxCeilingExcess(double q_kw, double u_m_s, double h_ef_m, const AmbientAir& air = {});

// Li, Lei & Ingason (2010), total HRR: the dimensionless HRR and the critical velocity.
double DimensionlessHrr(double q_kw, double h_m, const AmbientAir& air = {});
double CriticalVelocity(double q_kw, double h_m, const AmbientAir& air = {});
// Back-layering length upstream of the fire; 0 at or above the critical velocity.
double BacklayeringLength(double q_kw, double h_m, double u_m_s, const AmbientAir& air = {});

// Ingason & Li (2010): dT(x)/dT_max at distance x downstream of the maximum, a1 = 0.55.
double CeilingDecay(double x_m, double h_m);

// Smooth monotone vertical profile: floor value below the interface z_i, ceiling value above.
double VerticalProfile(double z_m, double floor_value, double ceiling_value, double interface_m, double thickness_m);

// Ingason (2009) design fire: Q(t) with peak q_max_kw, total energy e_total_kj and shape n > 1.
double DesignFireHrr(double t_s, double q_max_kw, double e_total_kj, double n);

// The analytic field of physics.md 4.7 for a tunnel with a fire at x_fire, longitudinal flow u > 0
// towards +x: temperature in degC at any point and time. Uniform across the width.
struct SyntheticFire {
  Tunnel tunnel{400, 9, 6, "rectangular"};
  double x_fire_m = 100;
  double b_fo_m = 1.5;        // equivalent fire radius
  double velocity_m_s = 1.5;  // towards +x
  double q_max_kw = 30000;
  double e_total_kj = 30000 * 600.0;
  double n = 3;
  double ambient_c = 20;
  AmbientAir air;

  double TemperatureC(const Vec3& p, double t_s) const;
};

}  // namespace ts::core
