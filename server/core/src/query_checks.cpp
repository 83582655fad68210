#include "ts/core/query_checks.h"

#include <charconv>
#include <cmath>

namespace ts::core {
namespace {

bool Finite(const Vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// As printf's "%g" writes it (std::to_chars with a precision is specified to match).
std::string G(double v) {
  char buf[32];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 6).ptr);
}

std::string Show(const Vec3& p) { return "(" + G(p.x) + ", " + G(p.y) + ", " + G(p.z) + ")"; }

Status Invalid(std::string message, std::string_view field) {
  return Status::InvalidArgument(std::move(message), std::string(field));
}

}  // namespace

Status CheckTime(double t_s, std::string_view field) {
  if (!std::isfinite(t_s)) return Invalid(std::string(field) + " must be a finite number of seconds", field);
  return Status::Ok();
}

Status CheckInside(const Tunnel& tunnel, const Vec3& p, double tolerance, std::string_view what,
                   std::string_view field) {
  if (!Finite(p)) return Invalid(std::string(what) + " is not a finite position", field);
  if (!tunnel.Contains(p, tolerance))
    return Invalid(std::string(what) + " " + Show(p) + " is outside the tunnel", field);
  return Status::Ok();
}

Status CheckDirection(const Vec3& d) {
  // Its length too: finite components can overflow it, and a tracer divides by it.
  const double length = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
  if (!Finite(d) || !std::isfinite(length) || length == 0)
    return Invalid("direction must be a finite, non-zero vector", "direction");
  return Status::Ok();
}

Status CheckSpeed(std::optional<double> speed_m_s) {
  if (speed_m_s && !(*speed_m_s > 0 && std::isfinite(*speed_m_s)))
    return Invalid("speed_m_s must be a positive number of m/s", "speed_m_s");
  return Status::Ok();
}

Status CheckWaypoints(std::span<const Waypoint> route, std::optional<double> speed_m_s) {
  if (route.empty()) return Invalid("the route has no waypoints", "waypoints");
  for (std::size_t i = 0; i < route.size(); ++i) {
    const std::string what = "waypoint " + std::to_string(i + 1);
    if (!Finite(route[i].position)) return Invalid(what + " is not a finite position", "waypoints");
    if (route[i].time_s && !std::isfinite(*route[i].time_s))
      return Invalid(what + " has a time that is not finite", "waypoints");
    if (!speed_m_s && !route[i].time_s)
      return Invalid(what + " has no time_s and the request no speed_m_s", "waypoints");
  }
  return Status::Ok();
}

Status CheckRouteInside(const Tunnel& tunnel, std::span<const Waypoint> route) {
  for (std::size_t i = 0; i < route.size(); ++i)
    TS_RETURN_IF_ERROR(
        CheckInside(tunnel, route[i].position, kPointToleranceM, "waypoint " + std::to_string(i + 1), "waypoints"));
  return Status::Ok();
}

Status CheckRoute(const Tunnel& tunnel, std::span<const Waypoint> route, std::optional<double> speed_m_s) {
  TS_RETURN_IF_ERROR(CheckSpeed(speed_m_s));
  TS_RETURN_IF_ERROR(CheckWaypoints(route, speed_m_s));
  return CheckRouteInside(tunnel, route);
}

Status CheckBandSigmas(double sigmas) {
  if (!(sigmas >= 0) || !std::isfinite(sigmas))
    return Invalid("band_sigmas must be a finite number >= 0", "band_sigmas");
  return Status::Ok();
}

double SweepDepartures(double from_s, double to_s, double every_s) {
  // The relative slack keeps to_s a departure when (to - from) / every is a whole number that
  // rounding put just below it (0 to 0.3 every 0.1); it is relative, so that no tiny every_s can
  // make it count for more than that one.
  return std::floor((to_s - from_s) / every_s * (1 + 1e-12)) + 1;
}

Status CheckSweepTimes(double from_s, double to_s, double every_s) {
  TS_RETURN_IF_ERROR(CheckTime(from_s, "from_s"));
  TS_RETURN_IF_ERROR(CheckTime(to_s, "to_s"));
  if (to_s < from_s) return Invalid("to_s must not be before from_s", "to_s");
  if (!(every_s > 0) || !std::isfinite(every_s))
    return Invalid("every_s must be a positive number of seconds", "every_s");
  if (SweepDepartures(from_s, to_s, every_s) > static_cast<double>(kMaxSweepDepartures)) {
    return Status::ResourceExhausted("sweep: more than " + std::to_string(kMaxSweepDepartures) + " departures",
                                     "every_s");
  }
  return Status::Ok();
}

}  // namespace ts::core
