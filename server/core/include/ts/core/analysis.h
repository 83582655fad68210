// The analyses over time and across experiments (issue 18; docs/cli.md, "Analysis"): a point's
// history, the front where a field passes a level along a line, and experiment A against B at A's
// sensors or given points and on a plane. Times are given explicitly (the service turns a request's
// span into them); everything is answered from FieldModels, so the CLI and the server agree.
// Pure and thread-safe (the models are only read).
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "ts/core/dose.h"
#include "ts/core/field_model.h"
#include "ts/status.h"

namespace ts::core {

// A field an analysis follows: one of the FieldModel's, or "fed", the accumulated dose of a person
// standing at the point from the first time asked (docs/science.md, "Dose").
struct AnalysisField {
  std::optional<Field> field;  // none: fed
  bool fed() const { return !field; }
  std::string_view name() const;  // "temperature", ..., "fed"
  std::string_view unit() const;  // "C", ..., "" for fed
  // Where the front is "reached": above the level, or for visibility and O2 below it.
  bool falls() const;
};
// kInvalidArgument naming the known names (error fields are not analysed), field `request_field`.
Result<AnalysisField> ParseAnalysisField(std::string_view name, std::string_view request_field);

// values[f][p * times.size() + t] for every field, point and time. Fed integrates the standing
// dose over `times` with `dose` (model-scale time scaled as QueryRouteDose does).
// REQUIRES: times increasing, points inside the tunnel.
Result<std::vector<std::vector<float>>> PointHistories(const FieldModel& model, std::span<const AnalysisField> fields,
                                                       std::span<const Vec3> points, std::span<const double> times,
                                                       const DoseOptions& dose = {});

// ---- The front.
struct FrontAtTime {
  double time_s = 0;
  std::optional<double> upstream_x_m, downstream_x_m;
};
struct FrontArrival {
  double x_m = 0;
  std::optional<double> time_s;
};
struct FrontLine {
  std::vector<double> x_m;      // increasing, >= 2 points
  std::vector<double> times_s;  // increasing
  std::vector<float> values;    // time-major: t * x_m.size() + i
};
struct FrontAnswer {
  std::vector<FrontAtTime> fronts;                                 // one per time
  std::vector<FrontArrival> arrivals;                              // one per x
  std::optional<double> upstream_speed_m_s, downstream_speed_m_s;  // + away from the fire
};
// Per time, the farthest point reached on either side of fire_x (downstream towards +x when
// downstream_positive), the crossing interpolated linearly between it and its unreached neighbour
// outwards (the line's end when that is reached); per x, the first time reached, linear between
// times; the speeds, each side's mean advance: the distance gained from the front's first
// appearance to the first time it is farthest from the fire, over that time (a later retreat does
// not count). Reached: value >= level, or <= level when `falls`.
FrontAnswer FindFront(const FrontLine& line, double level, bool falls, double fire_x_m, bool downstream_positive);

struct FrontQuery {
  AnalysisField field;
  double level = 0;
  double y_m = 0, z_m = 0;
  std::vector<double> x_m;
  std::vector<double> times_s;
  DoseOptions dose;
};
struct FrontResult {
  FrontLine line;
  FrontAnswer front;
};
Result<FrontResult> QueryFront(const FieldModel& model, const FrontQuery& query);

// ---- A against B.
// How A's positions and times map into B's: on time since ignition, B moved later by shift_s, B's
// seconds per A second time_scale, positions per axis scaled.
struct ExperimentMapping {
  double ignition_a_s = 0, ignition_b_s = 0;
  double shift_s = 0;
  double time_scale = 1;
  Vec3 length_scale{1, 1, 1};
  double TimeInB(double since_ignition_a_s) const { return ignition_b_s + (since_ignition_a_s - shift_s) * time_scale; }
  double SinceIgnitionInA(double time_b_s) const { return (time_b_s - ignition_b_s) / time_scale + shift_s; }
  Vec3 PositionInB(const Vec3& a) const { return {a.x * length_scale.x, a.y * length_scale.y, a.z * length_scale.z}; }
};
// froude: both scaled by the scale factors (x N_A / N_B, t sqrt(N_A / N_B)); otherwise positions by
// their fraction of each tunnel and times 1:1.
ExperimentMapping MappingBetween(const Experiment& a, const Experiment& b, bool froude, double shift_s);

// The FDS Validation Guide's comparison of one measured curve with one predicted, on A's
// since-ignition times.
struct CurveComparison {
  double baseline_a = 0, baseline_b = 0;  // the first finite samples
  double peak_a = 0, peak_b = 0;          // farthest from the baseline in the quantity's direction
  double peak_a_time_s = 0, peak_b_time_s = 0;
  // (dB - dA) / dA, d = |peak - baseline|; none when A does not rise (dA at most 1e-6 of
  // max(1, |baseline|, |peak|) in the unit: a numerical zero).
  std::optional<double> relative_difference;
  double rms_difference = 0;                  // of B - A over the samples where both are finite
  int samples = 0;
};
// `falls`: the peak is the minimum (O2). The RMS is over `times_s`, where `a` and `b` are given;
// B's baseline and peak come from `b_own` at `b_own_times_s` (on A's clock) when given: B's own
// samples, so that a peak of B between A's samples is not missed. REQUIRES: one value per time.
// kInvalidArgument "no sample" when no time has both values finite.
Result<CurveComparison> CompareCurves(std::span<const double> times_s, std::span<const float> a,
                                      std::span<const float> b, bool falls, std::span<const double> b_own_times_s = {},
                                      std::span<const float> b_own = {});

// The peaks' statistics leave out the places the fire hardly reached: a relative difference of a
// rise of 1e-4 ppm is noise, and one such place swamps the mean. Counted are the places whose rise
// in A is at least this fraction of the largest rise of the quantity in A.
inline constexpr double kSummaryRiseFraction = 0.05;

struct ComparisonSummary {
  int comparisons = 0;
  int with_rise = 0;  // in the relative-difference statistics (kSummaryRiseFraction)
  double mean_relative_difference = 0, rms_relative_difference = 0;  // over those with_rise
  double mean_time_shift_s = 0, mean_rms_difference = 0;             // over all
};
ComparisonSummary Summarize(std::span<const CurveComparison> comparisons);

}  // namespace ts::core
