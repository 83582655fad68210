// Experiments built in code for the service tests, with fields known in closed form.
#pragma once

#include <string>

#include "ts/core/experiment.h"

namespace ts::service::testing {

// The temperature every sensor of LinearExperiment reads: linear in x, z and t, so the pile method
// (linear in z, then x, then t between samples) reproduces it exactly inside the sensors' hull.
inline double LinearTemperature(double x, double z, double t) { return 20.0 + 0.5 * x + 10.0 * z + 0.1 * t; }

// A 100 x 8 x 6 m tunnel with thermocouple piles at x = 10, 40, 70 (z = 1, 3, 5; samples at
// t = 0, 10, 20, 30), a plate thermometer at (40, 2, 2) sampled at t = 0, 15, 30, and a CO gas
// analyser sampled at t = 0, 7, 30 that must not feed temperature.
inline core::Experiment LinearExperiment(const std::string& name = "linear-tunnel") {
  core::Experiment e;
  e.info.name = name;
  e.info.title = "Linear test tunnel";
  e.info.description = "fields known in closed form";
  e.info.source = "built in service_test";
  e.info.tunnel = {100.0, 8.0, 6.0, "rectangular"};
  e.info.fire = {{50.0, 0.0, 0.0}, {2.0, 1.0, 0.5}, 5000.0};
  e.info.ventilation = {"longitudinal", 1.5, "+x"};
  e.info.thresholds = {350.0, 3.0, 25.0};
  e.info.ranges["temperature_c"] = {0.0, 800.0};
  e.info.derivation["ambient_temperature_c"] = 14.5;
  for (double x : {10.0, 40.0, 70.0}) {
    for (double z : {1.0, 3.0, 5.0}) {
      core::Sensor s;
      s.id = "TC_" + std::to_string(static_cast<int>(x)) + "_" + std::to_string(static_cast<int>(z));
      s.kind = core::SensorKind::kThermocouple;
      s.quantity = core::Quantity::kTemperature;
      s.position = {x, 0.0, z};
      for (double t : {0.0, 10.0, 20.0, 30.0}) {
        s.series.times_s.push_back(t);
        s.series.values.push_back(static_cast<float>(LinearTemperature(x, z, t)));
      }
      e.sensors.push_back(std::move(s));
    }
  }
  core::Sensor plate;
  plate.id = "PT_40_2";
  plate.kind = core::SensorKind::kPlateThermometer;
  plate.quantity = core::Quantity::kTemperature;
  plate.position = {40.0, 2.0, 2.0};
  for (double t : {0.0, 15.0, 30.0}) {
    plate.series.times_s.push_back(t);
    plate.series.values.push_back(static_cast<float>(LinearTemperature(40.0, 2.0, t)));
  }
  e.sensors.push_back(std::move(plate));
  core::Sensor gas;
  gas.id = "CO_40";
  gas.kind = core::SensorKind::kGasAnalyser;
  gas.quantity = core::Quantity::kCo;
  gas.position = {40.0, 0.0, 4.0};
  gas.series = {{0.0, 7.0, 30.0}, {0.0f, 500.0f, 900.0f}};
  e.sensors.push_back(std::move(gas));
  return e;
}

}  // namespace ts::service::testing
