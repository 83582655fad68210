// Sampling a ScalarField between its grid points: trilinear interpolation, clamped to the grid's
// extent (beyond the outer points the field keeps its edge value). A NaN grid value counts as 0 in
// the weights, so a hole never spreads NaN. Pure and thread-safe.
#pragma once

#include "ts/core/grid.h"

namespace ts::core {

double SampleTrilinear(const ScalarField& field, const Vec3& p);

// A field prepared for many samples (e.g. along a ray): inverse spacings and strides computed once.
// CellAt() reads the eight corners of the cell holding a point, for evaluating several points of
// that cell; Cell::At() clamps to the cell, so it equals SampleTrilinear for any point inside it.
// Borrows the field, which must outlive the sampler.
class TrilinearSampler {
 public:
  explicit TrilinearSampler(const ScalarField& field);

  struct Cell {
    Vec3 lo, inv_spacing;
    double c[8] = {};  // corner (a, b, c) at index a*4 + b*2 + c
    double At(const Vec3& p) const;
  };
  Cell CellAt(const Vec3& p) const;
  double At(const Vec3& p) const { return CellAt(p).At(p); }

 private:
  const ScalarField* field_;
  Vec3 inv_spacing_;  // 0 on axes with a single point
  bool valid_;
};

}  // namespace ts::core
