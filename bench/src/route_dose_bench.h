// Route-dose speed against error: time per QueryRouteDose and the FED's error against sub-step
// length (4 to 0.25 s) for both rules (trapezoid, the seed's right-endpoint samples), against a
// trapezoid reference at 0.05 s; the 1 km route at 1 s steps; and where its time goes (the walk
// plan, the conditions along it, the accumulation). Memorial 615B, pile method. Single-threaded.
#pragma once

#include "table.h"
#include "timing.h"
#include "ts/core/experiment.h"
#include "ts/status.h"

namespace ts::bench {

struct RouteDoseTables {
  // rule, max_step_s, steps, ms_median, ms_min, repeats, fed, fed_rel_error, t03_s, t03_error_s, t1_s, t1_error_s
  Table* steps;
  // what, steps, ms_median, ms_min, wall_ms, repeats
  Table* route_1km;
};

Status RunRouteDose(const core::Experiment& memorial, const TimingBudget& budget, const RouteDoseTables& tables);

}  // namespace ts::bench
