// The checks a question about an experiment passes before it is answered, written once: the
// server's request conversion (service/convert_queries.cpp) and the core's own queries (queries.cpp,
// route_dose.cpp) both call them, so that every path (the server, the CLI in either mode, a test
// calling the core) refuses a question alike, in the same words. Each error names the request field
// it concerns (Status::field(): the wire's name, "time_s", "waypoints", ...). Pure, thread-safe.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "ts/core/experiment.h"
#include "ts/core/route_dose.h"
#include "ts/status.h"

namespace ts::core {

// Probe points and waypoints may sit on the tunnel's faces up to rounding.
inline constexpr double kPointToleranceM = 1e-6;
// A sight line's eye: the tracer's own tolerance, so that every eye accepted here can be traced.
inline constexpr double kEyeToleranceM = 1e-9;
// The most start times one sweep has.
inline constexpr std::size_t kMaxSweepDepartures = 10'000;

// "<field> must be a finite number of seconds" unless t_s is finite.
Status CheckTime(double t_s, std::string_view field);
// `p` finite and inside `tunnel` within `tolerance`; `what` names it in the message ("point 2",
// "from point"): "point 2 (1, 2, 99) is outside the tunnel".
Status CheckInside(const Tunnel& tunnel, const Vec3& p, double tolerance, std::string_view what,
                   std::string_view field);
// A sight line's direction: finite, not zero, and of a finite length (field "direction").
Status CheckDirection(const Vec3& direction);
// A walking speed when given: positive and finite (field "speed_m_s").
Status CheckSpeed(std::optional<double> speed_m_s);
// A route without a tunnel to check against: at least one waypoint, finite positions and times,
// and a time on every waypoint when there is no speed (field "waypoints").
Status CheckWaypoints(std::span<const Waypoint> route, std::optional<double> speed_m_s);
// Every waypoint finite and inside `tunnel` (kPointToleranceM), naming the first that is not.
Status CheckRouteInside(const Tunnel& tunnel, std::span<const Waypoint> route);
// CheckSpeed, CheckWaypoints and CheckRouteInside: the whole route of a request.
Status CheckRoute(const Tunnel& tunnel, std::span<const Waypoint> route, std::optional<double> speed_m_s);
// A FED band's width in error estimates: finite, >= 0 (field "band_sigmas").
Status CheckBandSigmas(double sigmas);
// A sweep's departures: finite from_s <= to_s, positive every_s, at most kMaxSweepDepartures starts
// (kResourceExhausted, field "every_s").
Status CheckSweepTimes(double from_s, double to_s, double every_s);

// How many departures a sweep from from_s to to_s every every_s has (finite times, from <= to,
// every > 0): to_s is one when it lies a whole number of every_s after from_s.
double SweepDepartures(double from_s, double to_s, double every_s);

}  // namespace ts::core
