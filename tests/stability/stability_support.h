// Small builders shared by the stability tests: a test tunnel, experiments with given sensors.
#pragma once

#include <cmath>
#include <vector>

#include "ts/core/experiment.h"

namespace ts::core::stability {

inline Sensor Thermocouple(Vec3 at, std::vector<double> times, std::vector<float> values) {
  return {"TC", SensorKind::kThermocouple, Quantity::kTemperature, at, {std::move(times), std::move(values)}};
}

// 200 x 8 x 6 m with piles every 50 m reading `hot` degC under the ceiling and ambient at the road.
inline Experiment Tunnel(float hot = 300.0f) {
  Experiment e;
  e.info.name = "stability";
  e.info.tunnel = {200, 8, 6, "rectangular"};
  for (double x = 0; x <= 200; x += 50)
    for (double z : {0.5, 3.0, 5.5}) {
      const float v = z > 5 ? hot : (z > 2 ? (hot + 20) / 2 : 20.0f);
      e.sensors.push_back(Thermocouple({x, 0, z}, {0, 600}, {v, v}));
    }
  return e;
}

inline bool Finite(double v) { return std::isfinite(v); }

}  // namespace ts::core::stability
