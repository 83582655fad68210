// The printers of the science commands: a readable table, or with `json` the machine-readable
// contract of docs/cli.md. Each takes the question and the core's answer, whichever source
// computed it, so local and remote mode print byte-identical output. Pure functions of their
// arguments (they only write to `out`). On a live experiment (`live` set) the answer is on the data
// so far: JSON gains "live": {"until_s", "rows"}, the readable output a last line "live: on the data
// up to t = ... s".
#pragma once

#include <optional>
#include <ostream>

#include "data_source.h"
#include "questions.h"
#include "ts/core/experiment.h"
#include "ts/core/field_model.h"
#include "ts/core/queries.h"

namespace ts::cli {

void PrintProbe(const ProbeQuestion& question, const ProbeAnswer& answer, bool json, std::ostream& out);
void PrintVisibility(const VisibilityQuestion& question, const core::VisibilityAnswer& answer,
                     const std::optional<LiveExtent>& live, bool json, std::ostream& out);
void PrintDose(const DoseQuestion& question, const core::DoseAnswer& answer, const std::optional<LiveExtent>& live,
               bool json, std::ostream& out);
void PrintSweep(const SweepQuestion& question, const core::SweepAnswer& answer, const std::optional<LiveExtent>& live,
                bool json, std::ostream& out);
void PrintSeries(const SeriesQuestion& question, const core::Sensor& sensor, bool json, std::ostream& out);

}  // namespace ts::cli
