// The one entry point for spatial interpolation: the samples of one quantity at one instant, onto a
// regular grid or a list of points, by a method chosen by name. Each method and what it promises:
//
//   pile  The seed's method (pile_interpolation.h): linear in height within each vertical pile of
//         sensors, then linear along x between piles; y is not used. Exact on fields linear in x
//         and z sampled by piles. Outside: clamped (below the lowest sensor of a pile its lowest
//         value, beyond the outer piles the outer pile). Per point O(log piles + log sensors).
//   idw   Inverse distance weighting (idw_interpolation.h). Exact at the sensors and on constant
//         fields, never outside the samples' range. Outside: tends to the mean of the sensors used.
//         Per point O(n), or O(k) with k_nearest.
//   rbf   Polyharmonic spline r^3 with a linear term (rbf_interpolation.h). Exact at the sensors
//         and on linear fields. Outside: the linear trend plus a kernel part growing at most
//         linearly; not bounded by the samples' range. O(n^3) once, then per point O(n).
//
// Common to all: samples with a non-finite value or position are the instant's dropouts and are
// left out; with none left the call fails with kInvalidArgument "no live sensors at this instant".
// Sensor values are used as they are (a negative reading stays negative). Finite input never gives
// NaN or infinity. Pure functions: no I/O, no shared state, safe from any number of threads.
#pragma once

#include <array>
#include <span>
#include <string_view>
#include <vector>

#include "ts/core/grid.h"
#include "ts/core/idw_interpolation.h"
#include "ts/core/pile_interpolation.h"
#include "ts/core/rbf_interpolation.h"
#include "ts/status.h"

namespace ts::core {

enum class InterpolationMethod { kPile, kIdw, kRbf };

inline constexpr std::array kInterpolationMethods{InterpolationMethod::kPile, InterpolationMethod::kIdw,
                                                  InterpolationMethod::kRbf};

// "pile", "idw", "rbf": the names used by the CLI, the wire and the docs.
std::string_view InterpolationMethodName(InterpolationMethod method);
// The method of that exact name; kInvalidArgument naming the known methods otherwise.
Result<InterpolationMethod> ParseInterpolationMethod(std::string_view name);

struct InterpolationOptions {
  double pile_x_tolerance_m = 1e-3;  // sensors closer than this in x form one pile (> 0)
  IdwOptions idw;
  RbfOptions rbf;
};

struct InterpolatedField {
  ScalarField values;
  // Per grid point, the Euclidean distance in metres (unscaled, whatever the method's metric) to
  // the nearest live sensor: small where the field is measured, large where it is guessed.
  ScalarField nearest_sensor_m;
};

// `samples` interpolated onto every point of `grid` (values and distances in the grid's index
// order, clamped to the float range). Errors: kInvalidArgument for no live sample, bad options or a
// malformed grid; kResourceExhausted for a grid above 2^26 points (or too many sensors for rbf).
Result<InterpolatedField> Interpolate(InterpolationMethod method, std::span<const PointSample> samples,
                                      const GridSpec& grid, const InterpolationOptions& options = {});

// As Interpolate, into caller-owned storage, e.g. frame buffers reused across frames (the values
// are written in the grid's index order): `values` must hold grid.size() floats, and
// `nearest_sensor_m` either grid.size() floats or none, to skip that field when nobody asked for it.
// kInvalidArgument for other sizes. Allocates only per sensor, never per grid point.
Status InterpolateInto(InterpolationMethod method, std::span<const PointSample> samples, const GridSpec& grid,
                       const InterpolationOptions& options, std::span<float> values,
                       std::span<float> nearest_sensor_m);

// `samples` interpolated at each of `points`, in order. Errors as Interpolate, and kInvalidArgument
// for a non-finite point or one beyond 1e9 m.
Result<std::vector<double>> InterpolateAt(InterpolationMethod method, std::span<const PointSample> samples,
                                          std::span<const Vec3> points, const InterpolationOptions& options = {});

}  // namespace ts::core
