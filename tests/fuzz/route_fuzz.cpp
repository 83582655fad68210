// Fuzzes the route parser (import::ParseRoute, ts/import/route.h), CSV and JSON (the format is
// chosen by the first non-blank character, so one target reaches both). Input: the file's text.
// A refusal must be one line starting with the file name. An accepted route must keep the
// header's promises: 1 to kMaxRouteWaypoints waypoints, finite positions, times on all or none,
// finite and never decreasing.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_support.h"
#include "ts/import/route.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using ts::fuzz::Require;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto route = ts::import::ParseRoute(text, "route.txt");
  if (!route.ok()) {
    const std::string m = route.status().message();
    Require(m.find('\n') == std::string::npos, "a route error is more than one line: " + m);
    Require(m.rfind("route.txt", 0) == 0, "a route error does not start with the file name: " + m);
    return 0;
  }
  Require(!route->empty() && route->size() <= ts::import::kMaxRouteWaypoints, "a route of a bad waypoint count");
  const bool timed = route->front().time_s.has_value();
  for (std::size_t i = 0; i < route->size(); ++i) {
    const auto& w = (*route)[i];
    Require(std::isfinite(w.position.x) && std::isfinite(w.position.y) && std::isfinite(w.position.z),
            "a waypoint position is not finite");
    Require(w.time_s.has_value() == timed, "some waypoints have a time and some do not");
    if (!timed) continue;
    Require(std::isfinite(*w.time_s), "a waypoint time is not finite");
    Require(i == 0 || *w.time_s >= *(*route)[i - 1].time_s, "waypoint times decrease");
  }
  return 0;
}
