// The data the benchmarks run on: the repository's Memorial Tunnel bundle, the FDS model-tunnel run
// (the full lattice from ../shared/data when given, else the trimmed copy in tests/data), and a
// synthetic experiment sampling the analytic field of physics.md 4.7 (ts/core/correlations.h) at a
// Memorial-like layout.
// Loading reports errors as Status values naming the file; the builders are pure.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "ts/core/correlations.h"
#include "ts/core/experiment.h"
#include "ts/status.h"

namespace ts::bench {

Result<core::Experiment> LoadMemorial(const std::filesystem::path& bundle_dir);

struct FdsData {
  core::Experiment experiment;     // the THERMOCOUPLE devices only: what is interpolated
  std::vector<core::Sensor> truth;  // the lattice devices (temperature, gases, extinction) as truth
  bool full_lattice = false;        // the 750-point lattice of the full run, not the trimmed copy
  std::string source;               // the files read
};

// Sensors with ids "TC_*" become the interpolation's input; every other imported device the truth.
Result<FdsData> LoadFds(const std::filesystem::path& fds_file, const std::filesystem::path& devc_csv,
                        bool full_lattice);

// The analytic field in the Memorial tunnel's box: its fire position and pool (b_fo from 15.3 m x
// 3.6 m), 2.2 m/s towards +x, a 100 MW design fire (n = 3) of 100 GJ.
core::SyntheticFire MemorialLikeFire();

// The 200 thermocouples of the synthetic layout: 20 stations at the Memorial loops' x (plus five
// more), each a centreline pile at the Memorial heights and two sensors off-centre near the ceiling.
std::vector<core::Vec3> SyntheticLayout();

// An experiment whose thermocouples sample `fire` at t - 1, t and t + 1 s with Gaussian noise of
// `noise_k` (physics.md 4.7 step 7), reproducibly from `seed`; its metadata states the fire (position,
// a square of area pi b_fo^2, peak HRR) and the longitudinal ventilation.
core::Experiment SyntheticExperiment(const core::SyntheticFire& fire, double t_s, double noise_k, unsigned seed);

// The temperature sensors grouped into piles (indices into experiment.sensors), by x within tol_m.
std::vector<std::vector<std::size_t>> TemperaturePiles(const core::Experiment& experiment, double tol_m);

}  // namespace ts::bench
