// The seed's spatial interpolation (SP Report 2007:07, section 5.2): sensors stand in vertical piles
// at a few stations along the tunnel. A value at (x, y, z) is found linearly in height within each
// pile, then linearly along x between the two piles around x; both steps are clamped at the ends
// (below the lowest sensor a pile reads its lowest sensor, upstream of the first pile the field
// reads the first pile). y is not used: the method is the seed's x-z section.
//
// Pure and thread-safe once constructed.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "ts/core/experiment.h"
#include "ts/core/grid.h"

namespace ts::core {

struct PointSample {
  Vec3 position;
  double value = 0;
};

// The live samples, at time `t_s`, of every sensor measuring `quantity`. A sensor with no finite
// sample is left out, never read as zero.
std::vector<PointSample> SamplesAt(std::span<const Sensor> sensors, Quantity quantity, double t_s);

class PileInterpolator {
 public:
  // Sensors whose x differ by less than `x_tolerance_m` form one pile. Sensors of one pile at the
  // same height (within 1 mm) are averaged. Non-finite samples are ignored.
  explicit PileInterpolator(std::span<const PointSample> samples, double x_tolerance_m = 1e-3);

  // nullopt when there are no samples at all.
  std::optional<double> At(const Vec3& p) const;
  // At() at every grid point (NaN where there are no samples).
  ScalarField Evaluate(const GridSpec& grid) const;

  std::size_t pile_count() const { return piles_.size(); }

 private:
  struct Pile {
    double x = 0;
    std::vector<double> z;       // increasing
    std::vector<double> values;  // one per z
    double ValueAt(double z) const;
  };
  std::vector<Pile> piles_;  // ordered by x
};

}  // namespace ts::core
