// The questions of the science commands (probe, visibility, dose, sweep, series), read from the
// command line into the core's own terms. Both data sources (local and remote) answer exactly these,
// so the same command line asks the same question in either mode. Pure; errors are user errors
// (exit status 1) naming the option.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "arguments.h"
#include "ts/core/dose.h"
#include "ts/core/field_model.h"
#include "ts/core/interpolation.h"
#include "ts/core/queries.h"
#include "ts/core/query_names.h"
#include "ts/core/route_dose.h"
#include "ts/status.h"

namespace ts::cli {

struct ProbeQuestion {
  std::string experiment;
  double t_s = 0;
  std::vector<core::Field> fields;  // --fields, default temperature
  std::vector<core::Vec3> points;   // --at
  core::InterpolationMethod method = core::kDefaultInterpolationMethod;
};

struct VisibilityQuestion {
  std::string experiment;
  double t_s = 0;
  core::Vec3 from, direction;
  core::VisibilityOptions options;  // --step sets fixed_step_m
  core::InterpolationMethod method = core::kDefaultInterpolationMethod;
};

struct DoseQuestion {
  std::string experiment;
  std::vector<core::Waypoint> route;  // --route FILE, or --at for two timed waypoints
  std::optional<double> speed_m_s;
  std::optional<double> start_time_s;  // absent: the start of the record
  core::DoseOptions dose;              // --mode, --activity
  core::DoseRule rule = core::DoseRule::kTrapezoid;
  core::InterpolationMethod method = core::kDefaultInterpolationMethod;
  // --band S (default 1): the FED band with every input moved by S error estimates; --no-band: none.
  std::optional<double> band_sigmas = 1.0;
};

struct SweepQuestion {
  DoseQuestion walk;  // with a speed
  double from_s = 0, to_s = 0, every_s = 0;
};

struct SeriesQuestion {
  std::string experiment;
  std::string sensor_id;
};

// The option readers the analysis commands share (analysis_commands.cpp): "x,y,z"; "x,y,z;x,y,z...".
Result<core::Vec3> PointArgument(const std::string& flag, std::string_view text);
Result<std::vector<core::Vec3>> PointsArgument(const std::string& flag, const std::string& text);

Result<ProbeQuestion> ProbeQuestionFrom(const Arguments& args);
Result<VisibilityQuestion> VisibilityQuestionFrom(const Arguments& args);
// Reads the route file (CSV or JSON, import/route.h).
Result<DoseQuestion> DoseQuestionFrom(const Arguments& args);
Result<SweepQuestion> SweepQuestionFrom(const Arguments& args);
SeriesQuestion SeriesQuestionFrom(const Arguments& args);

}  // namespace ts::cli
