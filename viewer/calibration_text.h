// The info panel's calibration lines (issue 14): per measured quantity of the experiment's metadata
// (ExperimentMetadata::calibration: O2, CO, CO2, extinction) one short line saying whether its
// correlation with the temperature was calibrated to the experiment's sensors, e.g.
//   "CO: calibrated 12.3 ppm/K (default 1.38), RMS residual 85 ppm"
//   "CO: calibrated 0 ppm/K (default 1.38), clamped, RMS residual 85 ppm"
//   "CO2: default slope 0.0025 %/K kept (too few samples: 3), RMS residual 0.1 %"
//   "O2: default constants (no analyser)"
// The numbers are the metadata's, as the server sent them. Pure functions, thread-safe.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "ts/client/client.h"

namespace ts::viewer {

// "O2", "CO", "CO2", "extinction", or the name as given.
std::string QuantityLabel(std::string_view quantity);

std::string CalibrationLine(const client::QuantityCalibration& calibration);

// One line per entry of metadata.calibration, in its order; empty when the server sent none.
std::vector<std::string> CalibrationLines(const client::ExperimentMetadata& metadata);

// A number with about three significant figures and no exponent for everyday sizes:
// 12.3, 1.38, 0.0025, 85, 1250.
std::string ShortNumber(double value);

}  // namespace ts::viewer
