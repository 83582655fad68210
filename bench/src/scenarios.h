// The scenes the benchmarks share, so that the Google Benchmark targets and the speed-against-error
// tables measure the same thing: grids over a tunnel, the six frame fields, the Memorial extinction
// field and sight lines at t = 1200 s, the ray through ~200 cells, and the 1 km escape route.
// Pure builders (the field is computed through FieldModel); errors are Status values.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "ts/core/field_model.h"
#include "ts/core/grid.h"
#include "ts/core/queries.h"
#include "ts/core/visibility_ray.h"
#include "ts/status.h"

namespace ts::bench {

struct GridSize {
  std::string label;
  int nx, ny, nz;
};
// 10k (100 x 10 x 10), 100k (250 x 20 x 20) and 1M (625 x 40 x 40) points.
std::vector<GridSize> GridSizes();
// The grid of `size` spanning the whole tunnel box.
core::GridSpec TunnelGrid(const core::Tunnel& tunnel, const GridSize& size);

// temperature, optical_density, o2, co, co2, visibility: what a frame carries.
inline constexpr std::array kSixFields{core::Field::kTemperature, core::Field::kOpticalDensity, core::Field::kO2,
                                       core::Field::kCo,          core::Field::kCo2,           core::Field::kVisibility};

inline constexpr double kVisibilityTime = 1200;  // Memorial 615B, forward fans, smoke south of the fire

// The extinction coefficient around and downstream of the Memorial fire (x 560 m to the south
// portal, the whole section) at the spacing QueryVisibility uses, min(width, height) / 32.
Result<core::ScalarField> MemorialExtinction(const core::FieldModel& memorial, double t_s);

// Sight lines at head height and above, from positions in and around the smoke, in several
// directions (along, against, across and oblique to the tunnel), capped as the experiment says.
std::vector<core::RayQuery> MemorialRays(const core::Experiment& memorial);

// An oblique ray through `cells` grid cells of `field` (it counts cell pieces: plane crossings
// plus one) that never reaches the threshold, so it walks them all. `crossed` gets the count.
core::RayQuery RayThroughCells(const core::ScalarField& field, int cells, int* crossed);

// 1 km walked at 1 m/s from t = 300 s: x 100 -> 850 m and back to 600 m at head height, in
// sub-steps of 1 s (no length limit).
core::DoseQuery Route1km();

}  // namespace ts::bench
