// The fields of an experiment at any time and place: temperature interpolated from the sensors by a
// chosen method, and the quantities derived from it (physics.md 3), replaced near measuring sensors
// by what they measured. Every entry point takes the fields and the points (or grid) it must
// produce and computes nothing else.
//
// Measured and derived values are combined per field: where live sensors of that quantity exist at
// the instant, their values are spread by inverse distance weighting (the classic global form:
// power 2, every sensor, Euclidean distance, whatever the temperature's method), and the result is
//   w * measured + (1 - w) * derived,  w = max(0, 1 - d / R),
// d the distance to the nearest live sensor of that quantity and R the measured radius (by default
// the tunnel height: one cross-section's reach). Smoke sensors (optical density or extinction) set
// optical_density, extinction and visibility together (blended on the extinction coefficient).
//
// A FieldModel borrows its experiment, which must outlive it. Const methods are thread-safe. It keeps
// what the method can reuse while the live sensors stay the same (Delaunay's triangulation) in an
// InterpolationCache that its copies share, and what it read at data knots in a bounded cache
// (FieldModelOptions::knot_cache_bytes), also shared.
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "ts/core/derivation.h"
#include "ts/core/experiment.h"
#include "ts/core/grid.h"
#include "ts/core/interpolation.h"
#include "ts/core/route_dose.h"
#include "ts/status.h"

namespace ts::core {
namespace internal {
class KnotInstantCache;
struct KnotInstant;
}  // namespace internal

enum class Field { kTemperature, kOpticalDensity, kExtinction, kVisibility, kO2, kCo, kCo2 };

// "temperature", "optical_density", "extinction", "visibility", "o2", "co", "co2".
std::string_view FieldName(Field field);
// "C", "1/m", "1/m", "m", "%", "ppm", "%".
std::string_view FieldUnit(Field field);
// kInvalidArgument naming the known fields otherwise.
Result<Field> ParseField(std::string_view name);

struct FieldModelOptions {
  InterpolationMethod method = InterpolationMethod::kPile;
  InterpolationOptions interpolation;
  double measured_radius_m = 0;  // R above; 0 means the tunnel height
  // What the samples and interpolators prepared at data knots may take, kept for the next query at
  // the same knots (walks and sweeps meet them again and again); 0 prepares every knot afresh.
  // The answers are the same either way.
  std::size_t knot_cache_bytes = std::size_t{32} << 20;
};

// One vector per requested field, in request order, one value per point.
using PointValues = std::vector<std::vector<double>>;

struct GridValues {
  std::vector<ScalarField> fields;  // in request order
  ScalarField nearest_sensor_m;     // distance to the nearest live temperature sensor, when asked for
};

class FieldModel {
 public:
  // kInvalidArgument for a bad [derivation] table or options.
  static Result<FieldModel> Create(const Experiment& experiment, const FieldModelOptions& options = {});

  // `fields` at `points` at time `t_s`. kInvalidArgument when no temperature sensor is live at t.
  Result<PointValues> At(double t_s, std::span<const Field> fields, std::span<const Vec3> points) const;
  // `fields` on `grid` at time `t_s`; the distance to the nearest temperature sensor only when
  // `with_nearest_sensor` (GridValues::nearest_sensor_m is empty otherwise).
  Result<GridValues> OnGrid(double t_s, std::span<const Field> fields, const GridSpec& grid,
                            bool with_nearest_sensor = false) const;
  // As OnGrid, into `out`, whose buffers are reused: a frame loop that keeps its GridValues neither
  // allocates nor touches fresh pages once the sizes settle.
  Status OnGridInto(double t_s, std::span<const Field> fields, const GridSpec& grid, bool with_nearest_sensor,
                    GridValues& out) const;
  // `fields` at each (times[i], points[i]) pair, e.g. along a walk. Between two sample times of the
  // data every sensor's value is linear in time and every method is linear in the sensor values, so
  // the interpolant is evaluated once at each end of every data interval the pairs fall in and
  // blended: far faster than one At() per pair, and the same numbers.
  // REQUIRES: times.size() == points.size().
  Result<PointValues> AtEach(std::span<const double> times, std::span<const Field> fields,
                             std::span<const Vec3> points) const;
  // Everything a dose needs at one place and time (clean ambient air when nothing is known).
  Conditions ConditionsAt(double t_s, const Vec3& position) const;
  // ConditionsAt at every point of a walk, through AtEach.
  std::vector<Conditions> ConditionsAlong(std::span<const TimedPoint> walk) const;

  const Experiment& experiment() const { return *experiment_; }
  const DerivationParams& derivation() const { return derivation_; }

 private:
  FieldModel(const Experiment& e, FieldModelOptions o, DerivationParams d);
  // A measured quantity spread over query points: IDW values and the distance to its nearest sensor.
  struct Spread {
    bool present = false;
    std::vector<float> value, nearest_m;
  };
  using Spreads = std::array<Spread, 4>;
  // Calls `spread` once per measured group that `fields` need and that has samples at t; a group
  // whose `spread` returns false (no finite sample) is left out, so derived values stand there.
  Spreads CollectSpreads(double t_s, std::span<const Field> fields,
                         const std::function<bool(const std::vector<PointSample>&, Spread&)>& spread) const;
  Spreads MeasuredSpreads(double t_s, std::span<const Field> fields, std::span<const Vec3> points) const;
  // The same on a grid, through the interpolation's own (bucketed) nearest-sensor search.
  Spreads MeasuredSpreads(double t_s, std::span<const Field> fields, const GridSpec& grid) const;
  // Fills out[f][p] for every requested field from temperature[p] and the measured spreads.
  void DeriveWith(std::span<const Field> fields, std::span<const float> temperature, const Spreads& spreads,
                  std::vector<std::span<float>> out) const;
  void Derive(double t_s, std::span<const Field> fields, std::span<const Vec3> points,
              std::span<const float> temperature, std::vector<std::span<float>> out) const {
    DeriveWith(fields, temperature, MeasuredSpreads(t_s, fields, points), std::move(out));
  }
  double radius_m() const;
  // Interpolated temperature and measured spreads at `points` at one instant; AtEach evaluates
  // each data knot once for the points of both intervals it bounds.
  struct Instant {
    std::vector<double> temperature;
    Spreads spreads;
  };
  Result<Instant> InstantAt(double t_s, std::span<const Field> fields, std::span<const Vec3> points) const;
  // The same from a knot the knot cache prepared.
  Result<Instant> InstantAt(const internal::KnotInstant& knot, std::span<const Field> fields,
                            std::span<const Vec3> points) const;
  // Moves the values of points [n, end) out of `whole` into the returned Instant.
  static Instant SplitOff(Instant& whole, std::size_t n);

  const Experiment* experiment_;
  FieldModelOptions options_;
  DerivationParams derivation_;
  std::vector<double> knots_s_;  // the sorted union of every sensor's sample times
  std::shared_ptr<InterpolationCache> cache_;
  std::shared_ptr<const internal::KnotInstantCache> knot_cache_;  // shared by copies, like cache_
};

}  // namespace ts::core
