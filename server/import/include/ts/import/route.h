// Reading an escape route for the dose and departure-sweep commands: the waypoints of a polyline,
// each with an optional experiment time.
//
// Two formats, told apart by the first character that is not whitespace (after an optional UTF-8
// byte-order mark): '[' or '{' is JSON, anything else CSV.
//   CSV:  a header of exactly `x_m,y_m,z_m` or `x_m,y_m,z_m,t_s` (cells may carry blanks around
//         them), then one row of finite numbers per waypoint; LF or CRLF, blank lines skipped.
//         With a t_s column every row needs a time.
//   JSON: an array of objects {"x_m": .., "y_m": .., "z_m": .., "t_s": ..} (t_s optional, no other
//         keys), or an array of [x, y, z] or [x, y, z, t] arrays, or an object whose "waypoints"
//         member is either array (its other members, such as "name", are ignored). Waypoints all
//         take the same form, and either all have a time or none does.
// Times, where given, never decrease (equal times are a pause). At least one waypoint, at most
// kMaxRouteWaypoints (kResourceExhausted, as is a file over kMaxRouteBytes). Positions are not
// checked against the tunnel: the caller knows the tunnel.
//
// Every error is one line naming the file, the line (and for JSON the column), the waypoint (for
// JSON, counted from 1) and the field, e.g. "route.csv:4: field z_m: 'abc' is not a number" or
// "route.json:3:5: waypoint 2: missing key y_m". kNotFound when the file does not exist, kIoError
// when it cannot be read, kInvalidArgument otherwise. Pure functions, thread-safe.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string_view>
#include <vector>

#include "ts/core/route_dose.h"
#include "ts/status.h"

namespace ts::import {

inline constexpr std::size_t kMaxRouteWaypoints = 100'000;
inline constexpr std::size_t kMaxRouteBytes = std::size_t{32} << 20;

// The route in `file`; messages name the file as given.
Result<std::vector<core::Waypoint>> ReadRoute(const std::filesystem::path& file);

// The route spelled by `text`; messages start with `file_name_for_errors`.
Result<std::vector<core::Waypoint>> ParseRoute(std::string_view text, std::string_view file_name_for_errors);

}  // namespace ts::import
