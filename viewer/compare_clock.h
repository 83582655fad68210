// The split view's one clock (issue 18): both experiments on time since ignition. A's playback
// drives; B is kept at
//   t_B = ign_B + (t_A - ign_A - time_shift_s) * time_scale
// time_scale = sqrt(N_A / N_B) with --froude (N: the metadata's scale_factor, a model at 1:N
// stores N; Froude scaling runs a model's clock sqrt(N) faster), else 1; --time-shift S moves B
// later by S seconds of the common clock (A's). The same mapping the server's Compare and
// Difference use (tunnelsight.proto CompareRequest: "B is moved later by this after aligning
// ignitions"; its DifferenceResult.time_b_s is this t_B).
// Pure, thread-safe.
#pragma once

#include <string>

#include "compare_options.h"
#include "ts/client/client.h"

namespace ts::viewer {

struct CompareClock {
  double ignition_a_s = 0, ignition_b_s = 0;
  double time_scale = 1;              // B seconds per A second
  double time_shift_s = 0;            // B later by this, on A's clock
  double start_b_s = 0, end_b_s = 0;  // B's record

  // A's time since its ignition at experiment time t_a.
  double SinceIgnitionA(double t_a) const { return t_a - ignition_a_s; }
  // B's experiment time kept with A at t_a (not clamped into B's record).
  double TimeB(double t_a) const { return ignition_b_s + (SinceIgnitionA(t_a) - time_shift_s) * time_scale; }
  double SinceIgnitionB(double t_b) const { return t_b - ignition_b_s; }
  // TimeB clamped into B's record: what B's half shows.
  double ShownTimeB(double t_a) const;
  // "" while TimeB(t_a) lies in B's record, else "B's record starts 12.0 s later" or "B's record
  // ended 30.5 s ago" (in B's seconds): said over B's half, which holds its first or last frame.
  std::string OutsideNote(double t_a) const;
};

// The clock of A against B as the options ask (time_scale from the scale factors with froude).
CompareClock MakeCompareClock(const client::ExperimentMetadata& a, const client::ExperimentMetadata& b,
                              const CompareOptions& options);

// "t since ignition 300.0 s (t = 320.0 s)": what each half's label says of its time.
std::string SinceIgnitionLine(double t_s, double ignition_s);

}  // namespace ts::viewer
