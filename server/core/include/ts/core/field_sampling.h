// Sampling a ScalarField between its grid points: trilinear interpolation, clamped to the grid's
// extent (beyond the outer points the field keeps its edge value). A NaN grid value counts as 0 in
// the weights, so a hole never spreads NaN. Pure and thread-safe.
#pragma once

#include "ts/core/grid.h"

namespace ts::core {

double SampleTrilinear(const ScalarField& field, const Vec3& p);

// The grid cell holding one point, with its eight corner values read once, for evaluating several
// points of the same cell (e.g. the quadrature points of a ray piece). At() clamps to the cell, so
// it equals SampleTrilinear for any point inside it.
class TrilinearCell {
 public:
  TrilinearCell(const ScalarField& field, const Vec3& p);
  double At(const Vec3& p) const;

 private:
  Vec3 lo_, inv_spacing_;
  double c_[8] = {};  // corner (a, b, c) at index a*4 + b*2 + c
};

}  // namespace ts::core
