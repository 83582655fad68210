// Interpolation speed against error (issue 3, bench): each method variant on each grid size, timed
// per frame through FieldModel::OnGrid (temperature alone and the six frame fields) and scored
// against ground truth: (a) the analytic field of physics.md 4.7 at a Memorial-like layout,
// (b) the FDS lattice (sensors = its thermocouples), (c) leave-one-pile-out on Memorial 615B.
// Every case is also dumped for the SciPy peer. Single-threaded; errors are Status values.
#pragma once

#include <string>
#include <vector>

#include "case_dump.h"
#include "datasets.h"
#include "table.h"
#include "timing.h"
#include "ts/core/interpolation.h"

namespace ts::bench {

struct Variant {
  std::string name;  // pile, idw, rbf, delaunay, trend, and variants: idw-classic, rbf-cubic, delaunay-nearest, trend-rbf
  core::InterpolationMethod method;
  core::InterpolationOptions options;
};
std::vector<Variant> InterpolationVariants();

struct InterpolationTables {
  // dataset, case, method, grid_label, cells, fields, sensors, median_ms, min_ms, wall_ms, repeats, rms, max,
  // n_scored, worst_at (times: thread CPU, see timing.h)
  Table* frames;
  // pile_x_m, time_s, method, n, sum_sq, max_abs
  Table* lopo;
  // method, cases, ms_median, ms_min, wall_ms, repeats: the whole leave-one-pile-out sweep
  Table* lopo_time;
  // dataset, time_s, method, field, n, rms, max, truth_mean
  Table* derived;
  // dataset, sensors, dimension, ms_median, ms_min, repeats: one Delaunay triangulation, built anew
  // (frames reuse it while the live sensors stay the same)
  Table* triangulation;
};

struct InterpolationBench {
  CaseDump* dump;
  TimingBudget budget;
  InterpolationTables tables;
};

Status RunAnalytic(const InterpolationBench& bench);
Status RunFds(const InterpolationBench& bench, const FdsData& fds);
Status RunLeaveOnePileOut(const InterpolationBench& bench, const core::Experiment& memorial);
// Memorial frames, timed only (no ground truth): its CO analysers add the measured CO field.
Status RunMemorialFrames(const InterpolationBench& bench, const core::Experiment& memorial);

}  // namespace ts::bench
