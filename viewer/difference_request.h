// What the split view asks the server for its difference section (client::DifferenceRequest), and
// when it asks again: when the plane or field changed, or A's time since ignition moved by more
// than a step, at most every kDifferenceEvery of wall time. Pure, thread-safe.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "compare_options.h"
#include "options.h"
#include "ts/client/client.h"

namespace ts::viewer {

inline constexpr double kDifferenceEvery = 0.5;  // s of wall time between two asks

// The request for `section` (in A) at A's `since_ignition_s`: nu x nv points on the plane, about
// as many per metre along both of its free axes (x plane: 64 across; y or z plane: 32 up or
// across and up to 400 along), B mapped as `compare` says.
client::DifferenceRequest MakeDifferenceRequest(const std::string& a, const std::string& b,
                                                const SectionOption& section, double since_ignition_s,
                                                const CompareOptions& compare, const std::array<double, 3>& size_a);

// Whether `now` should be asked, `last` having been asked `wall_s` ago (nullopt: nothing yet):
// a new plane, field or mapping at once; a time moved by more than `time_step_s` after
// kDifferenceEvery.
bool DifferenceDue(const std::optional<client::DifferenceRequest>& last, const client::DifferenceRequest& now,
                   double wall_s, double time_step_s);

}  // namespace ts::viewer
