// Measured gases and smoke, speed against error (issue 14, item 3): how the analysers' values are
// spread between them. Four methods, each at any point and time:
//   blend       the previous default (before bdae0b4): classic Shepard IDW of the live analysers,
//               blended with DeriveFromTemperature(T) by w = max(0, 1 - d / H), d the distance to the
//               nearest live analyser, H the tunnel height; rebuilt here from the public pieces
//   calibrated  the FieldModel's default since bdae0b4 (FieldModel::At)
//   idw-only    the tunnel IDW (default IdwOptions) of the live analysers, no temperature trend
//   trend-only  the instant's correlation fit (gas_calibration.h, prior: the model's calibration
//               window) on the interpolated temperature, without the residuals
// Temperature by pile in every model and method. Studies: (1) Memorial 615B leave-one-CO-analyser-out; (2) the FDS model tunnel with its lattice
// thinned to analyser stations (the rest of the lattice is the truth), and leave-one-station-out;
// (3) FED (DoseMode::kFds) along routes on the FDS tunnel against a FieldModel that has every
// lattice point as a sensor, and FDS's own FED devices. Single-threaded; errors are Status values.
#pragma once

#include <filesystem>

#include "datasets.h"
#include "timing.h"
#include "ts/core/experiment.h"
#include "ts/status.h"

namespace ts::bench {

// Writes into `out`: gas_meta.csv (key, value: layout, scale, checks), gas_memorial_loo.csv (one row
// per prediction), gas_fds.csv (per time, method, quantity: errors on the truth lattice),
// gas_fds_loso.csv (one row per held-out analyser and time), gas_dose.csv (per route, scale and
// method: FED and its error) and gas_timing.csv (per dataset and method: time per prediction).
// Prints a short summary of each table to stdout. `fds_devc` is read again for FDS's FED devices.
Status RunGases(const core::Experiment& memorial, const FdsData& fds, const std::filesystem::path& fds_devc,
                const std::filesystem::path& out, const TimingBudget& budget);

}  // namespace ts::bench
