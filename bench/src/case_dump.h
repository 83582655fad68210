// The interpolation cases handed to the SciPy peer (bench/griddata_peer.py), so that griddata sees
// exactly the sensors and points the C++ methods saw: per case a sensors CSV (x_m,y_m,z_m,value)
// and a targets file of little-endian float64 quadruples (x, y, z, truth; truth NaN where the case
// is timed only), listed in manifest.csv. Not thread-safe; errors are Status values naming the file.
#pragma once

#include <filesystem>
#include <fstream>
#include <span>
#include <string>

#include "ts/core/experiment.h"
#include "ts/core/pile_interpolation.h"
#include "ts/status.h"

namespace ts::bench {

struct CaseInfo {
  std::string dataset;     // analytic, fds, lopo
  std::string name;        // the case column of the C++ tables, [a-z0-9_.-]
  std::string grid_label;  // e.g. 100k, lattice750, pile; (dataset, name, grid_label) is unique
  double time_s = 0;       // the experiment time of the samples
  bool scored = true;      // whether the truth column holds values
};

class CaseDump {
 public:
  // Creates `dir` and its manifest.
  static Result<CaseDump> Create(const std::filesystem::path& dir);

  // REQUIRES: truth is empty or as long as targets.
  Status Add(const CaseInfo& info, std::span<const core::PointSample> sensors, std::span<const core::Vec3> targets,
             std::span<const double> truth);

 private:
  explicit CaseDump(std::filesystem::path dir);
  std::filesystem::path dir_;
  std::ofstream manifest_;
};

}  // namespace ts::bench
