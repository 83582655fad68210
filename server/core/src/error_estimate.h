// How far to trust a field (private to ts::core; docs/science.md, "Error estimates"): the error
// at a point is rate * d, d the distance to the nearest live sensor of the quantity and the rate
// (field units per metre) what leaving sensors out shows at the instant:
//   rate = sqrt(sum e_i^2 / sum d_i^2),
// e_i the error predicting sensor i from the rest, d_i its distance to the nearest remaining one.
// What is left out is a whole station at a time (the sensors sharing an x within 1 mm: a pile), as
// the field between stations is what is guessed; with fewer than three stations, one sensor at a
// time. At most kLeftOut stations (or sensors), evenly strided. With fewer than two usable
// predictions the rate is the fallback: the largest |value| per `fallback_length_m` (100 % of the
// value one tunnel height away). Pure and thread-safe.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <vector>

#include "ts/core/grid.h"
#include "ts/core/interpolation.h"
#include "ts/core/pile_interpolation.h"

namespace ts::core::internal {

inline constexpr std::size_t kLeftOut = 24;

// predict(left_out, kept) returns the values at live[left_out[j]] predicted from live[kept[...]]
// (NaN where it cannot), one per left-out index.
using LeftOutPredictor =
    std::function<std::vector<double>(std::span<const std::size_t> left_out, std::span<const std::size_t> kept)>;
// The rate from the predictions of what is left out, as described above.
double LeaveOneOutRate(std::span<const PointSample> live, const LeftOutPredictor& predict, double fallback_length_m);

// The temperature's rate at an instant, with the field's own method.
double TemperatureErrorRate(InterpolationMethod method, std::span<const PointSample> live,
                            const InterpolationOptions& options, double fallback_length_m);

// Euclidean distance from each point to the nearest of `live` (infinity when `live` is empty).
void NearestDistances(std::span<const PointSample> live, std::span<const Vec3> points, std::span<float> out);
// The same on every grid point (grid index order).
void NearestDistances(std::span<const PointSample> live, const GridSpec& grid, std::span<float> out);

// A value computed at most once, on first use, by whichever thread asks first (prepared instants
// are shared and immutable; the rates are only needed when an error field is asked for).
class LazyRate {
 public:
  explicit LazyRate(std::function<double()> compute) : compute_(std::move(compute)) {}
  double Get() const {
    std::call_once(once_, [this] { value_ = compute_(); });
    return value_;
  }

 private:
  std::function<double()> compute_;
  mutable std::once_flag once_;
  mutable double value_ = 0;
};

}  // namespace ts::core::internal
