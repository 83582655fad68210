// The two formats behind ReadRoute and ParseRoute (ts/import/route.h), and what they share. Each
// parser is given the text with any byte-order mark already removed. Thread-safe (no state).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "ts/core/route_dose.h"
#include "ts/status.h"

namespace ts::import {

Result<std::vector<core::Waypoint>> ParseRouteCsv(std::string_view text, std::string_view name);
Result<std::vector<core::Waypoint>> ParseRouteJson(std::string_view text, std::string_view name);

// "time 10 is before the previous waypoint's 12".
std::string TimeBeforePrevious(double time_s, double previous_s);

}  // namespace ts::import
