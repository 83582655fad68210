// The fields of an experiment at any time and place: temperature interpolated from the sensors by a
// chosen method, and the measured quantities (O2, CO, CO2, smoke) defined by their own sensors where
// the experiment has them (docs/science.md, "Measured quantities"). Every entry point takes the
// fields and the points (or grid) it must produce and computes nothing else.
//
// A measured quantity with live sensors at the instant is its calibrated correlation on the local
// temperature plus the sensors' residuals spread between them (measured_field.h): equal to each
// measurement at its sensor, exact on uniform, linear-along-x and proportional-to-the-rise fields.
// With no live sensor of it at the instant it is the correlation alone: calibrated on the
// experiment's sensors at other times where it has any, else the [derivation] defaults
// (DeriveFromTemperature). Smoke sensors (optical density or extinction) set optical_density,
// extinction and visibility together, on the extinction coefficient. SourceAt() says which.
//
// Between two data knots, AtEach blends each quantity's values at the two knots linearly in time;
// At and OnGrid fit at the instant itself. They agree at the knots and wherever the fit is linear in
// the samples (the contract's cases); elsewhere they differ by the fit's curvature in time.
//
// A FieldModel borrows its experiment, which must outlive it. Const methods are thread-safe. It keeps
// what the method can reuse while the live sensors stay the same (Delaunay's triangulation) in an
// InterpolationCache that its copies share, and what it read at data knots in a bounded cache
// (FieldModelOptions::knot_cache_bytes), also shared. Create() calibrates the correlations once.
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "ts/core/derivation.h"
#include "ts/core/experiment.h"
#include "ts/core/gas_calibration.h"
#include "ts/core/grid.h"
#include "ts/core/interpolation.h"
#include "ts/core/route_dose.h"
#include "ts/status.h"

namespace ts::core {
namespace internal {
class KnotInstantCache;
class MeasuredField;
struct KnotInstant;
}  // namespace internal

enum class Field {
  kTemperature, kOpticalDensity, kExtinction, kVisibility, kO2, kCo, kCo2,
  // The error estimate of each of the above, in its unit (docs/science.md, "Error estimates").
  kTemperatureError, kOpticalDensityError, kExtinctionError, kVisibilityError, kO2Error, kCoError, kCo2Error,
};

// "temperature", "optical_density", "extinction", "visibility", "o2", "co", "co2", and each with
// "_error" appended for its error estimate.
std::string_view FieldName(Field field);
// "C", "1/m", "1/m", "m", "%", "ppm", "%"; an error estimate has its field's unit.
std::string_view FieldUnit(Field field);
// Whether the field is an error estimate; the field it estimates (itself otherwise); its estimate.
bool IsErrorField(Field field);
Field EstimatedField(Field field);
Field ErrorFieldOf(Field field);
// kInvalidArgument naming the known fields otherwise.
Result<Field> ParseField(std::string_view name);

// Where a field's values come from at an instant.
enum class FieldSource {
  kInterpolated,           // temperature: its sensors, by the chosen method
  kMeasured,               // live sensors of the quantity at the instant, on the calibrated trend
  kCalibratedCorrelation,  // no live sensor now: the correlation fitted to this experiment's sensors
  kDefaultCorrelation,     // no sensor of the quantity: the [derivation] constants
};
// "interpolated", "measured", "derived-calibrated", "derived-default".
std::string_view FieldSourceName(FieldSource source);
// The measured quantity a field (or the field an estimate is of) belongs to (none for temperature).
std::optional<MeasuredQuantity> QuantityOf(Field field);

struct FieldModelOptions {
  InterpolationMethod method = kDefaultInterpolationMethod;
  InterpolationOptions interpolation;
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
  // data every sensor's value is linear in time, so the fields are evaluated once at each end of
  // every data interval the pairs fall in and blended linearly in time: far faster than one At()
  // per pair. The same numbers as At() at the knots, and between them for the methods linear in
  // the sensor values (pile, idw, rbf, delaunay); trend's flame amplitude and the measured
  // quantities' fits are not linear in the samples, so there At() fits at the instant and AtEach
  // blends the two knots' fields (the header says why).
  // REQUIRES: times.size() == points.size().
  Result<PointValues> AtEach(std::span<const double> times, std::span<const Field> fields,
                             std::span<const Vec3> points) const;
  // Everything a dose needs at one place and time (clean ambient air when nothing is known).
  Conditions ConditionsAt(double t_s, const Vec3& position) const;
  // ConditionsAt at every point of a walk, through AtEach.
  std::vector<Conditions> ConditionsAlong(std::span<const TimedPoint> walk) const;
  // The conditions along a walk with each input moved by `sigmas` times its error estimate towards
  // the unsafe side (high: hotter, more CO and CO2, less O2, denser smoke) and the safe side (low),
  // within the physical range; `expected` is ConditionsAlong.
  struct ConditionsBand {
    std::vector<Conditions> low, expected, high;
  };
  ConditionsBand BandAlong(std::span<const TimedPoint> walk, double sigmas = 1.0) const;

  // Where `field`'s values come from at t.
  FieldSource SourceAt(double t_s, Field field) const;
  // The correlations calibrated to the experiment's sensors (Create computed them).
  const Calibration& calibration() const { return *calibration_; }

  const Experiment& experiment() const { return *experiment_; }
  const DerivationParams& derivation() const { return derivation_; }

 private:
  FieldModel(const Experiment& e, FieldModelOptions o, DerivationParams d);
  using MeasuredFields = std::array<std::shared_ptr<const internal::MeasuredField>, kMeasuredQuantities>;
  // Each measured quantity's values at the points of one instant, for the quantities `fields` need
  // that the experiment has sensors of (empty otherwise: those are derived from the temperature
  // with the default constants, point by point, in DeriveWith).
  using QuantityValues = std::array<std::vector<float>, kMeasuredQuantities>;
  // The measured fields at t that `fields` need (from the knot cache at a knot).
  MeasuredFields MeasuredAt(double t_s, std::span<const Field> fields) const;
  // Whether the quantity's sensors gave the calibration any sample (else it is derived by default).
  bool Calibrated(MeasuredQuantity q) const;
  // Which quantities need values of their own: needed by `fields` and calibrated in this experiment.
  std::array<bool, kMeasuredQuantities> OwnValues(std::span<const Field> fields) const;
  // The quantity values at `points` (or on `grid`) whose temperatures are `temperature`.
  Status QuantitiesAt(double t_s, std::span<const Field> fields, const MeasuredFields& measured,
                      std::span<const Vec3> points, std::span<const float> temperature, QuantityValues& out) const;
  Status QuantitiesOnGrid(double t_s, std::span<const Field> fields, const MeasuredFields& measured,
                          const GridSpec& grid, std::span<const float> temperature, QuantityValues& out) const;
  // The error estimates at the points of one instant, when an error field is asked for: the
  // temperature's, and each own quantity's (empty for the others, estimated in DeriveWith).
  struct ErrorValues {
    std::vector<float> temperature;
    QuantityValues quantities;
  };
  // The temperature's live sensors at t, its error rate, and each measured field's (error_estimate.h),
  // taken at the data knot at or before t.
  struct ErrorBasis {
    std::vector<PointSample> temperature_sites;
    double temperature_rate = 0;
    std::array<double, kMeasuredQuantities> quantity_rates{};  // where `measured` has a field
  };
  ErrorBasis ErrorBasisAt(double t_s, const MeasuredFields& measured) const;
  // The error estimates at `points` (or on `grid`) of an instant whose temperatures are `temperature`.
  void ErrorsAt(double t_s, std::span<const Field> fields, const MeasuredFields& measured,
                std::span<const Vec3> points, std::span<const float> temperature, ErrorValues& out) const;
  void ErrorsOnGrid(double t_s, std::span<const Field> fields, const MeasuredFields& measured, const GridSpec& grid,
                    std::span<const float> temperature, ErrorValues& out) const;
  // Fills out[f][p] for every requested field from temperature[p], the quantity values and, for
  // error fields, the error estimates (`errors` may be null when none is asked for).
  void DeriveWith(std::span<const Field> fields, std::span<const float> temperature, const QuantityValues& quantities,
                  const ErrorValues* errors, std::vector<std::span<float>> out) const;
  // Clean ambient air: what a walk meets where nothing is known.
  Conditions Ambient() const;
  // `fields` at each point of a walk, through AtEach.
  Result<PointValues> AlongWalk(std::span<const TimedPoint> walk, std::span<const Field> fields) const;
  // Interpolated temperature, quantity values and error estimates at `points` at one instant;
  // AtEach evaluates each data knot once for the points of both intervals it bounds.
  struct Instant {
    std::vector<double> temperature;
    QuantityValues quantities;
    ErrorValues errors;
  };
  // (From the knot cache's preparation when t_s is a data knot.)
  Result<Instant> InstantAt(double t_s, std::span<const Field> fields, std::span<const Vec3> points) const;
  // Moves the values of points [n, end) out of `whole` into the returned Instant.
  static Instant SplitOff(Instant& whole, std::size_t n);

  const Experiment* experiment_;
  FieldModelOptions options_;
  DerivationParams derivation_;
  std::vector<double> knots_s_;  // the sorted union of every sensor's sample times
  std::shared_ptr<InterpolationCache> cache_;
  std::shared_ptr<const Calibration> calibration_;
  std::shared_ptr<const internal::KnotInstantCache> knot_cache_;  // shared by copies, like cache_
};

}  // namespace ts::core
