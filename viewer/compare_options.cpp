#include "compare_options.h"

#include <CLI/CLI.hpp>

#include "ts/cmdline/parse.h"
#include "ts/cmdline/values.h"

namespace ts::viewer {

void DeclareCompare(CLI::App& app, CompareOptions& compare, bool& since_ignition) {
  using cmdline::AddOption;
  const char* group = "Comparing two experiments";
  app.add_flag("--since-ignition", since_ignition,
               "time options count from the experiment's ignition (--time 300\n"
               "--since-ignition: 300 s after it; alone: start at the ignition)")
      ->group("What is shown");
  AddOption(app, "--compare", "OTHER", compare.other, cmdline::Text("an experiment name"),
            "split view: this experiment (A, its clock and camera drive) beside\n"
            "OTHER (B), both on one clock since ignition and one camera")
      ->group(group);
  AddOption(
      app, "--split", "S",
      [&compare](std::string_view text) {
        auto split = cmdline::OneOf<CompareSplit>({{"side", CompareSplit::kSide}, {"stacked", CompareSplit::kStacked}},
                                                  "side or stacked")(text);
        if (!split.ok()) return split.status();
        compare.split = *split;
        compare.split_given = true;
        return Status::Ok();
      },
      "with --compare: side by side (default) or stacked, A on top (key G)")
      ->group(group);
  app.add_flag_callback(
         "--froude", [&compare] { compare.froude = compare.froude_given = true; },
         "with --compare: Froude scaling between the two scales: B's times\n"
         "x sqrt(N_A/N_B), its lengths x N_A/N_B (N: the metadata's scale factor)")
      ->group(group);
  AddOption(
      app, "--time-shift", "S",
      [&compare](std::string_view text) {
        auto shift = cmdline::Number("a number of seconds")(text);
        if (!shift.ok()) return shift.status();
        compare.time_shift_s = *shift;
        compare.shift_given = true;
        return Status::Ok();
      },
      "with --compare: B later by S seconds (of A's clock, before any\n"
      "Froude scaling)")
      ->group(group);
  app.add_flag("--difference", compare.difference,
               "with --compare and --section: the A - B difference on the section's\n"
               "plane, computed by the server, on a diverging scale (Ctrl+D)")
      ->group(group);
  AddOption(app, "--compare-sensor", "ID", compare.sensor, cmdline::Text("a sensor id"),
            "with --compare: compare A and B at A's sensor ID from the start (the\n"
            "server's peaks, their difference, the peak's time shift, the RMS\n"
            "difference, both curves); offscreen with the report and the panel")
      ->group(group);
}

Status CheckCompareCombinations(const CompareOptions& compare, const CompareContext& context) {
  if (compare.other && context.movie) {
    return Status::InvalidArgument("--compare: not with --tour or --benchmark (one experiment each)");
  }
  if (compare.other && context.click)
    return Status::InvalidArgument("--compare: not with --click (not in the split view yet)");
  if (!compare.other) {
    if (compare.split_given) return Status::InvalidArgument("--split needs --compare OTHER");
    if (compare.froude_given) return Status::InvalidArgument("--froude needs --compare OTHER");
    if (compare.shift_given) return Status::InvalidArgument("--time-shift needs --compare OTHER");
    if (compare.difference) return Status::InvalidArgument("--difference needs --compare OTHER");
    if (compare.sensor) return Status::InvalidArgument("--compare-sensor needs --compare OTHER");
  }
  if (compare.difference && !context.section) {
    return Status::InvalidArgument("--difference needs --section (the difference is taken on its plane)");
  }
  return Status::Ok();
}

}  // namespace ts::viewer
