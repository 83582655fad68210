// Sampling a ScalarField between its grid points: trilinear interpolation, clamped to the grid's
// extent (beyond the outer points the field keeps its edge value). A NaN grid value counts as 0 in
// the weights, so a hole never spreads NaN. Pure and thread-safe.
#pragma once

#include "ts/core/grid.h"

namespace ts::core {

double SampleTrilinear(const ScalarField& field, const Vec3& p);

}  // namespace ts::core
