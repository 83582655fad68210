// The analyses' speed against error (issue 18): the smoke front against the points along its line
// (nx, the crossing interpolated between them), against a reference of 4,000 points; and a point's
// history at 1 s steps through AtEach (each field blended linearly between the data's knots)
// against At at every instant (fitted there). Memorial 615B, the default method. Single-threaded.
#pragma once

#include "table.h"
#include "timing.h"
#include "ts/core/experiment.h"
#include "ts/status.h"

namespace ts::bench {

struct AnalysisTables {
  // nx, times, ms_median, ms_min, repeats, rms_error_m, max_error_m, compared, downstream_speed_m_s, upstream_speed_m_s
  Table* front;
  // how, times, ms_median, ms_min, repeats, rms_c, max_c
  Table* history;
};

Status RunAnalysis(const core::Experiment& memorial, const TimingBudget& budget, const AnalysisTables& tables);

}  // namespace ts::bench
