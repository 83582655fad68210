// The command line of the split view of two experiments (issue 18): --compare OTHER, and what only
// counts beside it (--split, --froude, --time-shift, --difference, --compare-sensor); and
// --since-ignition, which
// makes every time option count from the experiment's ignition. Declared into the viewer's one
// command line (options.cpp calls DeclareCompare); checked with CheckCompareCombinations. Parsing
// only, thread-safe (no state).
#pragma once

#include <optional>
#include <string>

#include "ts/status.h"

namespace CLI {
class App;
}

namespace ts::viewer {

// How the two halves share the picture: A left and B right, or A on top and B under it (key G).
enum class CompareSplit { kSide, kStacked };

struct CompareOptions {
  std::optional<std::string> other;  // --compare OTHER: experiment B (absent: no split view)
  CompareSplit split = CompareSplit::kSide;
  bool froude = false;                // B's times x sqrt(N_A / N_B), its lengths x N_A / N_B
  double time_shift_s = 0;            // --time-shift S: B later by S seconds of A's clock
  bool difference = false;            // --difference: the A − B section from the start (Ctrl+D)
  std::optional<std::string> sensor;  // --compare-sensor ID: A's sensor compared from the start
  bool split_given = false, froude_given = false, shift_given = false;  // for the combination checks
};

// Declares --compare, --split, --froude, --time-shift, --difference into `compare` and
// --since-ignition into `since_ignition`.
void DeclareCompare(CLI::App& app, CompareOptions& compare, bool& since_ignition);

// What else the command line asked that --compare cares about.
struct CompareContext {
  bool section = false;  // --section
  bool movie = false;    // --tour or --benchmark: one experiment each
  bool click = false;    // --click: not in the split view yet
};

// kInvalidArgument for --split, --froude, --time-shift, --difference or --compare-sensor without
// --compare, for --difference without --section (the difference is taken on the section's plane),
// and for --compare with --tour, --benchmark or --click.
Status CheckCompareCombinations(const CompareOptions& compare, const CompareContext& context);

}  // namespace ts::viewer
