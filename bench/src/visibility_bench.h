// Visibility speed against error: the exact integrator against fixed steps of 1 to 0.05 m on the
// Memorial extinction field at t = 1200 s (time per ray, error in distance against exact), the ray
// through ~200 cells, and the whole QueryVisibility (field around the ray plus the trace).
// Single-threaded; errors are Status values.
#pragma once

#include "table.h"
#include "timing.h"
#include "ts/core/experiment.h"
#include "ts/status.h"

namespace ts::bench {

struct VisibilityTables {
  // integrator, step_m, rays, us_per_ray_median, us_per_ray_min, repeats, rms_m, max_m, reasons,
  // worst_ray, worst_exact_m, worst_fixed_m, worst_on_step_boundary
  Table* rays;
  // what, integrator, step_m, cells, us_median, us_min, repeats
  Table* single;
};

Status RunVisibility(const core::Experiment& memorial, const TimingBudget& budget, const VisibilityTables& tables);

}  // namespace ts::bench
