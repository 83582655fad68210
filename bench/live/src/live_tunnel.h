// The benchmark's live experiment: a 1 km tunnel with `channels` thermocouples (stations every few
// metres, ten heights each) whose readings follow a growing fire plume, T = 20 + A(t) e^{-|x - 300|/60}
// (z / H)^{1/2} with A(t) = min(900, 3 t) degC: the texts of its experiment.toml and sensors.csv, its
// column names and one row of readings at a time. Pure functions, thread-safe.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace ts::bench {

struct LiveTunnel {
  std::string name;
  std::string experiment_toml, sensors_csv;
  std::vector<std::string> columns;              // sensor ids, in sensors.csv order
  std::vector<std::array<double, 3>> positions;  // m, per column
};

// REQUIRES: channels >= 10 and a multiple of 10.
LiveTunnel MakeLiveTunnel(const std::string& name, int channels);

// The readings at `t_s`, one per column.
std::vector<float> ReadingsAt(const LiveTunnel& tunnel, double t_s);

}  // namespace ts::bench
